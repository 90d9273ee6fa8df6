// `advat eval`, `advat trace`, `advat render`: play scenarios and write results.
#include <fmt/format.h>

#include <filesystem>
#include <iostream>
#include <map>

#include "advat/config.h"
#include "advat/csv.h"
#include "advat/error.h"
#include "advat/evaluate.h"
#include "advat/lab/episode_video.h"
#include "advat/lab/frames.h"
#include "advat/metrics.h"
#include "advat/picture.h"
#include "commands.h"

namespace advat::cli {
namespace fs = std::filesystem;

Inputs Inputs::split(const std::vector<std::string>& words) {
  Inputs in;
  for (const auto& w : words)
    (w.find('=') != std::string::npos ? in.overrides : in.files).push_back(w);
  if (in.files.empty()) throw Error("no scenario file given (overrides look like key.path=value)");
  in.overrides = with_checkpoint_policies(std::move(in.overrides));
  return in;
}

namespace {

std::vector<Scenario> load_all(const Inputs& in) {
  std::vector<Scenario> out;
  for (const auto& f : in.files) out.push_back(load_scenario(f, in.overrides));
  return out;
}

}  // namespace

int run_eval(const EvalOptions& o) {
  const std::vector<Scenario> scenarios = load_all(o.inputs);
  if (o.videos > 0 && !lab::video_support("." + o.video_format))
    throw Error(fmt::format("--videos: built without video support for .{}", o.video_format));
  // Build every match once first, so a bad checkpoint or policy fails before anything is
  // written into the output directory.
  for (const auto& s : scenarios) make_match(s);
  make_dirs(o.out);
  for (const auto& s : scenarios) {
    const std::string name =
        scenarios.size() == 1 ? "resolved.yaml" : "resolved-" + scenario_label(s) + ".yaml";
    write_resolved(s, (fs::path(o.out) / name).string());
  }
  auto results = evaluate(scenarios, o.episodes, o.seed, o.out, {.jobs = o.jobs});
  print_summary(results);
  fmt::print("\n{} episodes per setting, seed {}; results in {}/eval.csv and {}/summary.csv\n",
             o.episodes, o.seed, o.out, o.out);
  if (o.videos > 0)
    lab::write_eval_videos(
        scenarios, o.seed, o.out,
        {.best_worst = o.videos, .fps = o.fps, .extension = "." + o.video_format}, std::cout);
  return 0;
}

namespace {

// Records every step of one episode.
class StepRecorder : public StepObserver {
 public:
  void on_reset(const World& w) override {
    start_ = {w.pose(Role::kTracker), w.pose(Role::kTarget)};
    steps_.clear();
  }
  void on_step(const World&, const Transition& tr) override { steps_.push_back(tr); }
  PerRole<Pose> start_;
  std::vector<Transition> steps_;
};

const Scenario& single(const std::vector<Scenario>& v, const char* cmd) {
  if (v.size() != 1) throw Error(fmt::format("advat {} takes exactly one scenario file", cmd));
  return v[0];
}

// The episode's map with both tracks (picture.h's draw_tracks). Resets the match with the
// episode's seed to draw on that episode's map.
Image draw_episode(Match& match, uint64_t episode_seed, const StepRecorder& rec) {
  PerRole<std::vector<Pose>> tracks;
  for (Role r : kRoles) {
    tracks[r].push_back(rec.start_[r]);
    for (const auto& tr : rec.steps_) tracks[r].push_back(tr.pose[r]);
  }
  match.reset(episode_seed);
  TopDown td = match.world().top_down();
  draw_tracks(td, match.world().spec(), tracks);
  return std::move(td.image);
}

}  // namespace

int run_trace(const EpisodeOptions& o) {
  const auto scenarios = load_all(o.inputs);
  const Scenario& s = single(scenarios, "trace");
  make_dirs(o.out);
  write_resolved(s, (fs::path(o.out) / "resolved.yaml").string());
  auto match = make_match(s);
  StepRecorder rec;
  EpisodeStats e = match->play_episode(derive_seed(o.seed, o.episode), &rec);
  CsvWriter csv((fs::path(o.out) / "steps.csv").string(),
                {"t", "tracker_x", "tracker_y", "target_x", "target_y", "tracker_action",
                 "target_action", "rho", "theta", "in_view", "r_tracker", "r_target", "lost_steps",
                 "terminated", "truncated", "tracker_yaw", "target_yaw"});
  for (const auto& tr : rec.steps_)
    csv.row() << tr.t << tr.pose.tracker.x << tr.pose.tracker.y << tr.pose.target.x
              << tr.pose.target.y << tr.action.tracker << tr.action.target << tr.relation.rho
              << tr.relation.theta << tr.relation.in_view << tr.reward.tracker << tr.reward.target
              << tr.lost_steps << tr.terminated << tr.truncated << tr.pose.tracker.yaw_deg
              << tr.pose.target.yaw_deg;
  const std::string map = (fs::path(o.out) / "map.png").string();
  write_png(map, draw_episode(*match, derive_seed(o.seed, o.episode), rec));
  fmt::print("{} steps, AR {:.1f}, {}; wrote {} and {}\n", e.length, e.tracker_return,
             e.terminated ? "terminated (target lost)" : "truncated (max length)", csv.path(), map);
  return 0;
}

int run_render(const EpisodeOptions& o, const RenderOptions& r) {
  const auto scenarios = load_all(o.inputs);
  const Scenario& s = single(scenarios, "render");
  if (!r.video.empty()) {
    lab::check_video_path(r.video);  // before playing
    if (fs::path(r.video).has_parent_path()) make_dirs(fs::path(r.video).parent_path().string());
  }
  auto match = make_match(s);
  StepRecorder rec;
  lab::FrameRecorder frames(r.frames, match->world().spec(), &rec);  // passes steps to rec
  lab::EpisodeVideo video(r.video, r.fps, match->rules(), &frames);  // passes them to frames
  StepObserver* first = r.video.empty() ? static_cast<StepObserver*>(&frames) : &video;
  EpisodeStats e = match->play_episode(derive_seed(o.seed, o.episode), first);
  if (int n = frames.write(match->world()))  // before the reset below: the final state
    fmt::print("wrote {} tracker/target frame pairs, top_down.png and contact_sheet.png in {}\n", n,
               r.frames.dir);
  if (!r.video.empty()) fmt::print("wrote {} frames to {}\n", video.close(), r.video);
  const fs::path out(o.out);
  if (out.has_parent_path()) make_dirs(out.parent_path().string());
  write_png(o.out, draw_episode(*match, derive_seed(o.seed, o.episode), rec));
  fmt::print(
      "{} steps, AR {:.1f}; tracker blue, target red (filled circle: start, dark dot: "
      "end); wrote {}\n",
      e.length, e.tracker_return, o.out);
  return 0;
}

}  // namespace advat::cli

#include "advat/lab/episode_video.h"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <map>

#include "advat/csv.h"
#include "advat/error.h"
#include "advat/evaluate.h"
#include "advat/lab/frames.h"
#include "advat/picture.h"
#include "advat/rng.h"

namespace advat::lab {
namespace {
namespace fs = std::filesystem;

constexpr int kPad = 8, kText = 2;   // kText: font scale of the labels and the strip
constexpr int kPanelMinWidth = 150;  // small views and maps are enlarged to this
constexpr int kStripChars = 44;      // the longest strip line, so every frame has one size
constexpr Rgb kBackground{24, 24, 24}, kLabel{200, 200, 200}, kInView{60, 200, 80},
    kLost{230, 70, 60};

// What `r` sees: the world's drawing of it, else the observation when it is a picture, else
// nothing (the panel is left out).
Image role_panel(const World& w, Role r) {
  if (w.has_view(r)) return enlarged(view_image(w, r), kPanelMinWidth);
  const Shape& s = w.spec().observation[r];
  if (!is_image_shape(s)) return {};
  std::vector<float> obs(size_t(s.size()));
  w.observe(r, obs.data());
  auto [lo, hi] = std::minmax_element(obs.begin(), obs.end());
  // Pictures scaled to [-1, 1] keep that scale, so frames compare over time.
  const bool unit = *lo >= -1 && *hi <= 1;
  return observation_image(obs.data(), s, unit ? -1 : *lo, unit ? 1 : *hi, kPanelMinWidth);
}

int even(int v) { return v + (v & 1); }

}  // namespace

EpisodeVideo::EpisodeVideo(std::string path, double fps, const EpisodeRules& rules,
                           StepObserver* next)
    : path_(std::move(path)), fps_(fps), rules_(rules), next_(next) {}

Image EpisodeVideo::frame(const World& w, const Transition* tr) const {
  const WorldSpec& spec = w.spec();
  TopDown td = w.top_down();
  draw_tracks(td, spec, tracks_);
  draw_agents(td, spec, {w.pose(Role::kTracker), w.pose(Role::kTarget)});
  struct Panel {
    const char* label;
    Rgb color;
    Image image;  // empty: left out
  };
  const Panel panels[] = {{"tracker", kAgentColor.tracker, role_panel(w, Role::kTracker)},
                          {"target", kAgentColor.target, role_panel(w, Role::kTarget)},
                          {"map", kLabel, enlarged(td.image, kPanelMinWidth)}};
  int width = kPad, panel_h = 0;
  for (const Panel& p : panels) {
    if (p.image.width == 0) continue;
    width += p.image.width + kPad;
    panel_h = std::max(panel_h, p.image.height);
  }
  const int line = text_height(kText) + kPad;
  width = even(std::max(width, 2 * kPad + kStripChars * text_width(" ", kText)));
  const int top = kPad + line, strip = top + panel_h + kPad;
  Image img(width, even(strip + 2 * line), kBackground);
  int x = kPad;
  for (const Panel& p : panels) {
    if (p.image.width == 0) continue;
    draw_text(img, x, kPad, p.label, p.color, kText);
    blit(img, p.image, x, top);
    x += p.image.width + kPad;
  }
  const Relation rel = tr ? tr->relation : w.relation();
  draw_text(img, kPad, strip,
            fmt::format("step {}/{}  reward {:+.2f}  return {:.1f}", tr ? tr->t + 1 : 0,
                        rules_.max_steps, tr ? tr->reward.tracker : 0.0, tracker_return_),
            kLabel, kText);
  std::string where = fmt::format("distance {:.1f} {}  ", rel.rho, spec.distance_unit);
  draw_text(img, kPad, strip + line, where, kLabel, kText);
  const int x1 = kPad + text_width(where, kText);
  std::string seen = rel.in_view ? "in view" : "not in view";
  if (tr && tr->lost_steps > 0)
    seen += fmt::format("  lost {}/{}", tr->lost_steps, rules_.lost_steps);
  draw_text(img, x1, strip + line, seen, rel.in_view ? kInView : kLost, kText);
  return img;
}

void EpisodeVideo::on_reset(const World& w) {
  for (Role r : kRoles) tracks_[r] = {w.pose(r)};
  tracker_return_ = 0;
  if (writer_.is_open()) writer_.close();
  const Image first = frame(w, nullptr);
  writer_.open(path_, first.width, first.height, fps_);
  writer_.add(first);
  if (next_) next_->on_reset(w);
}

void EpisodeVideo::on_step(const World& w, const Transition& tr) {
  for (Role r : kRoles) tracks_[r].push_back(tr.pose[r]);
  tracker_return_ += tr.reward.tracker;
  writer_.add(frame(w, &tr));
  if (next_) next_->on_step(w, tr);
}

EpisodeVideoResult write_episode_video(const Scenario& s, uint64_t seed, uint64_t episode,
                                       const std::string& path, double fps) {
  auto match = make_match(s);
  EpisodeVideo video(path, fps, match->rules());
  EpisodeVideoResult r;
  r.stats = match->play_episode(derive_seed(seed, episode), &video);
  r.frames = video.close();
  return r;
}

namespace {

struct Pick {
  long long episode;
  std::string rank;  // first, best<k>, worst<k>
  size_t row;        // in eval.csv
};

// The first episode, then the K best and K worst by AR (ties: the earlier episode), each
// episode once under its first rank.
std::vector<Pick> picks(const CsvTable& t, const std::vector<size_t>& rows, int k) {
  const size_t ep = t.column("episode", "the episode index"), ar = t.column("ar", "the AR");
  std::vector<size_t> by_ar = rows;
  std::stable_sort(by_ar.begin(), by_ar.end(),
                   [&](size_t a, size_t b) { return t.number(a, ar) > t.number(b, ar); });
  std::vector<Pick> out = {{t.integer(rows[0], ep), "first", rows[0]}};
  auto add = [&](size_t row, std::string rank) {
    for (const Pick& p : out)
      if (p.row == row) return;
    out.push_back({t.integer(row, ep), std::move(rank), row});
  };
  const int n = std::min<int>(k, int(by_ar.size()));
  for (int i = 0; i < n; ++i) add(by_ar[i], fmt::format("best{}", i + 1));
  std::vector<size_t> worst = rows;  // ties: the earlier episode here too
  std::stable_sort(worst.begin(), worst.end(),
                   [&](size_t a, size_t b) { return t.number(a, ar) < t.number(b, ar); });
  for (int i = 0; i < n; ++i) add(worst[i], fmt::format("worst{}", i + 1));
  return out;
}

std::string file_name(std::string setting) {
  for (char& c : setting)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_' && c != '.') c = '_';
  return setting;
}

}  // namespace

int write_eval_videos(const std::vector<Scenario>& scenarios, uint64_t seed,
                      const std::string& out_dir, const EvalVideoOptions& o, std::ostream& log) {
  if (o.best_worst < 0)
    throw Error(fmt::format("videos: {}: expected 0 or more episodes", o.best_worst));
  check_video_path("videos/*" + o.extension);
  const CsvTable t((fs::path(out_dir) / "eval.csv").string());
  const size_t scen = t.column("scenario", "the setting"),
               map = t.column("map_kind", "the setting");
  const size_t ar = t.column("ar", "the AR"), el = t.column("el", "the episode length");
  // Settings in the order of eval.csv, each with its rows.
  std::vector<std::pair<std::string, std::string>> settings;
  std::map<std::pair<std::string, std::string>, std::vector<size_t>> rows;
  for (size_t r = 1; r < t.size(); ++r) {
    const auto key = std::make_pair(t.field(r, scen), t.field(r, map));
    if (!rows.count(key)) settings.push_back(key);
    rows[key].push_back(r);
  }
  const fs::path dir = fs::path(out_dir) / "videos";
  make_dirs(dir.string());
  CsvWriter csv((fs::path(out_dir) / "videos.csv").string(),
                {"scenario", "map_kind", "tracker", "target", "rank", "seed", "episode",
                 "episode_seed", "ar", "el", "file"});
  int written = 0;
  for (const auto& key : settings) {
    const auto s = std::find_if(scenarios.begin(), scenarios.end(),
                                [&](const Scenario& x) { return scenario_label(x) == key.first; });
    if (s == scenarios.end())
      throw Error(fmt::format("{}: no scenario '{}' to replay", t.where(rows[key][0]), key.first));
    for (const Pick& p : picks(t, rows[key], o.best_worst)) {
      const std::string name = fmt::format("{}_{}_ep{}{}", file_name(key.first),
                                           file_name(key.second), p.episode, o.extension);
      const EpisodeVideoResult v =
          write_episode_video(*s, seed, uint64_t(p.episode), (dir / name).string(), o.fps);
      // The same seeds make the same episode; a difference means a policy or world that
      // does not follow its seed, and a video that shows another episode than the table.
      if (format_number(v.stats.tracker_return) != t.field(p.row, ar) ||
          v.stats.length != t.integer(p.row, el))
        throw Error(fmt::format(
            "{}: replaying episode {} of {} gave AR {} in {} steps, eval.csv has {} in {}",
            t.where(p.row), p.episode, key.first, format_number(v.stats.tracker_return),
            v.stats.length, t.field(p.row, ar), t.field(p.row, el)));
      csv.row() << key.first << key.second << agent_label(s->agent.tracker)
                << agent_label(s->agent.target) << p.rank << std::to_string(seed) << p.episode
                << std::to_string(derive_seed(seed, uint64_t(p.episode))) << v.stats.tracker_return
                << v.stats.length << ("videos/" + name);
      ++written;
    }
  }
  fmt::print(log, "wrote {} videos in {}, listed in {}\n", written, dir.string(), csv.path());
  return written;
}

}  // namespace advat::lab

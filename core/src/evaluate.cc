#include "advat/evaluate.h"

#include <fmt/format.h>
#include <fmt/ostream.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <map>
#include <mutex>

#include "advat/build.h"
#include "advat/csv.h"
#include "advat/error.h"
#include "advat/learner.h"
#include "advat/parallel.h"
#include "advat/rng.h"
#include "advat/text_table.h"

namespace advat {
namespace fs = std::filesystem;

std::string agent_label(const Component& c) {
  if (c.params.has("label") && !c.params.get_string("label").empty())
    return c.params.get_string("label");
  return c.name;
}

std::string scenario_label(const Scenario& s) {
  // A file's name without folder and extension; a name given by a command
  // ("Block_Nav_PZR/seed1", "lr0.001") stays whole.
  const fs::path p(s.source);
  return p.extension() == ".yaml" || p.extension() == ".yml" ? p.stem().string() : s.source;
}

void make_dirs(const std::string& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw Error(fmt::format("{}: cannot create directory: {}", dir, ec.message()));
}

bool play_episodes(const Scenario& s, int episodes, uint64_t seed,
                   const EpisodeCallback& on_episode, const std::function<bool()>& stop) {
  auto match = make_match(s);
  for (int ep = 0; ep < episodes; ++ep) {
    if (stop && stop()) return false;
    on_episode(ep, *match, match->play_episode(derive_seed(seed, uint64_t(ep))));
  }
  return true;
}

namespace {

const std::vector<std::string> kEvalColumns = {
    "scenario", "world", "map_kind", "tracker", "target", "seed", "episode", "ar", "el",
    "terminated", "truncated", "success", "target_return", "penalty",
    // What played the episode for a mixture agent (Policy::played), else empty.
    "tracker_member", "target_member"};

// FNV-1a over the file's bytes, in hex.
std::string file_digest(const std::string& path) {
  uint64_t h = 14695981039346656037ull;
  for (unsigned char c : read_file(path)) h = (h ^ c) * 1099511628211ull;
  return fmt::format("{:016x}", h);
}

// Everything a scenario's episodes depend on besides the code, which the build names: a
// finished scenario is reused only when this text is the same. Files the scenario names
// (checkpoints, maps) enter by content, so a retrained checkpoint is played again.
std::string setting_inputs(const Scenario& s, int episodes, uint64_t seed) {
  const BuildInfo build = build_info();
  YAML::Node files(YAML::NodeType::Map);
  std::vector<const Component*> parts = {&s.world, &s.reward, &s.agent.tracker, &s.agent.target,
                                         &s.episode};
  for (size_t i = 0; i < parts.size(); ++i) {  // a mixture's members' files too
    for (const Component& m : parts[i]->members) parts.push_back(&m);
    for (const auto& [name, value] : parts[i]->params.values())
      if (const auto* path = std::get_if<std::string>(&value);
          path && !path->empty() && fs::is_regular_file(*path))
        files[*path] = file_digest(*path);
  }
  YAML::Emitter y;
  y << YAML::BeginMap << YAML::Key << "episodes" << YAML::Value << episodes << YAML::Key << "seed"
    << YAML::Value << seed << YAML::Key << "build" << YAML::Value
    << fmt::format("{} {}", build.commit, build.isa) << YAML::Key << "files" << YAML::Value << files
    << YAML::Key << "scenario" << YAML::Value << to_yaml(s) << YAML::EndMap;
  return std::string(y.c_str()) + "\n";
}

struct SettingDir {
  fs::path dir;
  std::string rows() const { return (dir / "episodes.csv").string(); }
  std::string done() const { return (dir / "done").string(); }
  std::string inputs() const { return (dir / "inputs.yaml").string(); }
};

// Plays scenario s into d, or returns false at a stop request (only when `stoppable`).
bool play_setting(const Scenario& s, int episodes, uint64_t seed, const SettingDir& d,
                  const std::string& inputs, bool stoppable) {
  std::error_code ec;
  fs::remove(d.done(), ec);
  make_dirs(d.dir.string());
  write_file_atomic(d.inputs(), inputs);
  const std::string label = scenario_label(s), tracker = agent_label(s.agent.tracker),
                    target = agent_label(s.agent.target);
  CsvWriter rows(d.rows(), kEvalColumns);
  const bool all = play_episodes(
      s, episodes, seed,
      [&](int ep, const Match& match, const EpisodeStats& e) {
        rows.row() << label << s.world.name << match.world().map_kind() << tracker << target
                   << static_cast<long long>(seed) << ep << e.tracker_return << e.length
                   << e.terminated << e.truncated << e.success << e.target_return << e.penalty
                   << match.policy(Role::kTracker).played() << match.policy(Role::kTarget).played();
      },
      [stoppable] { return stoppable && training_stop_requested(); });
  if (all) write_file_atomic(d.done(), "done\n");
  return all;
}

// A finished scenario's rows, checked; throws advat::Error if they are not all there.
CsvTable read_setting(const SettingDir& d, int episodes) {
  CsvTable t(d.rows());
  if (t.header() != kEvalColumns || int(t.size()) != episodes + 1)
    throw Error(d.rows() + ": not a finished evaluation; delete its directory to play it again");
  return t;
}

std::vector<std::string> fields(const CsvTable& t, size_t r) {
  std::vector<std::string> out;
  for (size_t c = 0; c < t.header().size(); ++c) out.push_back(t.field(r, c));
  return out;
}

EpisodeStats episode_from_row(const CsvTable& t, size_t r) {
  const auto flag = [&](const char* name) { return t.field(r, t.column(name, "a flag")) == "1"; };
  EpisodeStats e;
  e.tracker_return = t.number(r, t.column("ar", "the tracker's return"));
  e.length = int(t.integer(r, t.column("el", "the episode length")));
  e.terminated = flag("terminated");
  e.truncated = flag("truncated");
  e.success = flag("success");
  e.target_return = t.number(r, t.column("target_return", "the target's return"));
  e.penalty = t.number(r, t.column("penalty", "the summed penalty"));
  return e;
}

}  // namespace

std::vector<SettingResult> evaluate(const std::vector<Scenario>& scenarios, int episodes,
                                    uint64_t seed, const std::string& out_dir,
                                    const EvaluateOptions& options) {
  using Clock = std::chrono::steady_clock;
  const fs::path settings = fs::path(out_dir) / "settings";
  if (std::error_code ec; !options.resume && (fs::remove_all(settings, ec), ec))
    throw Error(fmt::format("{}: cannot remove: {}", settings.string(), ec.message()));
  make_dirs(settings.string());
  const size_t n = scenarios.size();
  std::vector<SettingDir> dirs;
  for (size_t k = 0; k < n; ++k) dirs.push_back({settings / std::to_string(k)});

  std::atomic<size_t> finished{0};
  std::mutex print_mu;
  for_each_index(n, options.jobs, [&](size_t k) {
    const Scenario& s = scenarios[k];
    const SettingDir& d = dirs[k];
    const auto start = Clock::now();
    const std::string inputs = setting_inputs(s, episodes, seed);
    const bool reuse = options.resume && fs::exists(d.done()) && fs::exists(d.inputs()) &&
                       read_file(d.inputs()) == inputs;
    if (!reuse && !play_setting(s, episodes, seed, d, inputs, options.resume)) return;
    const size_t count = ++finished;
    if (!options.progress) return;
    EvalSummary sum;
    const CsvTable rows = read_setting(d, episodes);
    for (size_t r = 1; r < rows.size(); ++r) sum.add(episode_from_row(rows, r));
    std::lock_guard<std::mutex> lock(print_mu);
    const std::string when =
        reuse
            ? "done before"
            : fmt::format("{:.0f} s", std::chrono::duration<double>(Clock::now() - start).count());
    std::ostream& log = options.log ? *options.log : std::cout;
    fmt::print(log, "evaluated {}/{}: {} ({} vs {}): AR {:.0f} ± {:.0f}, EL {:.0f} ± {:.0f}, {}\n",
               count, n, scenario_label(s), agent_label(s.agent.tracker),
               agent_label(s.agent.target), sum.ar.mean(), sum.ar.std(), sum.el.mean(),
               sum.el.std(), when);
    log.flush();
  });
  if (finished.load() < n)
    throw TrainingStopped(
        fmt::format("evaluation stopped with {} of {} settings done (kept in {}); rerun the same "
                    "command to continue",
                    finished.load(), n, settings.string()),
        0);

  // Every scenario's rows, in scenario order.
  CsvWriter eval((fs::path(out_dir) / "eval.csv").string(), kEvalColumns);
  std::vector<SettingResult> results;
  std::map<std::pair<size_t, std::string>, size_t> index;
  for (size_t k = 0; k < n; ++k) {
    const Scenario& s = scenarios[k];
    const CsvTable rows = read_setting(dirs[k], episodes);
    const size_t kind = rows.column("map_kind", "the map kind of a result");
    for (size_t r = 1; r < rows.size(); ++r) {
      eval.write(fields(rows, r));
      const std::string& map_kind = rows.field(r, kind);
      auto key = std::make_pair(k, map_kind);
      if (!index.count(key)) {
        index[key] = results.size();
        results.push_back({scenario_label(s),
                           s.world.name,
                           map_kind,
                           agent_label(s.agent.tracker),
                           agent_label(s.agent.target),
                           {},
                           {}});
      }
      const EpisodeStats e = episode_from_row(rows, r);
      results[index[key]].stats.add(e);
      results[index[key]].episodes.push_back(e);
    }
  }
  CsvWriter summary((fs::path(out_dir) / "summary.csv").string(),
                    {"scenario", "world", "map_kind", "tracker", "target", "episodes", "ar_mean",
                     "ar_std", "el_mean", "el_std", "success_rate", "target_return_mean",
                     "target_return_std", "penalty_mean", "penalty_std"});
  for (const auto& r : results)
    summary.row() << r.scenario << r.world << r.map_kind << r.tracker << r.target
                  << static_cast<long long>(r.stats.ar.count()) << r.stats.ar.mean()
                  << r.stats.ar.std() << r.stats.el.mean() << r.stats.el.std()
                  << r.stats.success.mean() << r.stats.target_return.mean()
                  << r.stats.target_return.std() << r.stats.penalty.mean() << r.stats.penalty.std();
  return results;
}

std::vector<SettingResult> read_eval_results(const std::string& eval_csv) {
  const CsvTable t(eval_csv);
  const size_t scenario = t.column("scenario", "the scenario label"),
               world = t.column("world", "the world"), map = t.column("map_kind", "the map kind"),
               tracker = t.column("tracker", "the tracker"),
               target = t.column("target", "the target");
  std::vector<SettingResult> results;
  for (size_t r = 1; r < t.size(); ++r) {
    SettingResult key{t.field(r, scenario), t.field(r, world), t.field(r, map), t.field(r, tracker),
                      t.field(r, target)};
    auto it = std::find_if(results.begin(), results.end(), [&](const SettingResult& x) {
      return x.scenario == key.scenario && x.map_kind == key.map_kind;
    });
    if (it == results.end()) it = results.insert(results.end(), std::move(key));
    const EpisodeStats e = episode_from_row(t, r);
    it->stats.add(e);
    it->episodes.push_back(e);
  }
  return results;
}

void print_summary(const std::vector<SettingResult>& results, std::ostream& out) {
  auto pm = [](const RunningStat& s) { return fmt::format("{:.0f} ± {:.0f}", s.mean(), s.std()); };
  TextTable t;
  t.header = {"scenario", "map", "target", "tracker", "AR", "EL", "success"};
  t.right = {false, false, false, false, true, true, true};
  for (const auto& r : results)
    t.rows.push_back({r.scenario, r.map_kind, r.target, r.tracker, pm(r.stats.ar), pm(r.stats.el),
                      fmt::format("{:.2f}", r.stats.success.mean())});
  fmt::print(out, "{}", t.str());
}

}  // namespace advat

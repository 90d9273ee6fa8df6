#include "advat/evaluate.h"

#include <fmt/format.h>

#include <filesystem>
#include <map>

#include "advat/csv.h"
#include "advat/error.h"

namespace advat {
namespace fs = std::filesystem;

std::string agent_label(const Component& c) {
  if (c.params.has("label") && !c.params.get_string("label").empty())
    return c.params.get_string("label");
  return c.name;
}

std::string scenario_label(const Scenario& s) { return fs::path(s.source).stem().string(); }

void make_dirs(const std::string& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw Error(fmt::format("{}: cannot create directory: {}", dir, ec.message()));
}

void play_episodes(const Scenario& s, int episodes, uint64_t seed,
                   const EpisodeCallback& on_episode) {
  auto match = make_match(s);
  for (int ep = 0; ep < episodes; ++ep)
    on_episode(ep, *match, match->play_episode(derive_seed(seed, uint64_t(ep))));
}

std::vector<SettingResult> evaluate(const std::vector<Scenario>& scenarios, int episodes,
                                    uint64_t seed, const std::string& out_dir) {
  make_dirs(out_dir);
  CsvWriter eval((fs::path(out_dir) / "eval.csv").string(),
                 {"scenario", "world", "map_kind", "tracker", "target", "seed", "episode", "ar",
                  "el", "terminated", "truncated", "success", "target_return", "penalty"});
  std::vector<SettingResult> results;
  std::map<std::pair<size_t, std::string>, size_t> index;
  for (size_t si = 0; si < scenarios.size(); ++si) {
    const Scenario& s = scenarios[si];
    const std::string tracker = agent_label(s.agent.tracker), target = agent_label(s.agent.target);
    play_episodes(s, episodes, seed, [&](int ep, const Match& match, const EpisodeStats& e) {
      const std::string kind = match.world().map_kind();
      auto key = std::make_pair(si, kind);
      if (!index.count(key)) {
        index[key] = results.size();
        results.push_back({scenario_label(s), s.world.name, kind, tracker, target, {}});
      }
      results[index[key]].stats.add(e);
      eval.row() << scenario_label(s) << s.world.name << kind << tracker << target
                 << static_cast<long long>(seed) << ep << e.tracker_return << e.length
                 << e.terminated << e.truncated << e.success << e.target_return << e.penalty;
    });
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

void print_summary(const std::vector<SettingResult>& results) {
  auto pm = [](const RunningStat& s) { return fmt::format("{:.0f} ± {:.0f}", s.mean(), s.std()); };
  fmt::print("{:<24} {:<7} {:<14} {:<14} {:>12} {:>12} {:>8}\n", "scenario", "map", "target",
             "tracker", "AR", "EL", "success");
  for (const auto& r : results)
    fmt::print("{:<24} {:<7} {:<14} {:<14} {:>12} {:>12} {:>8.2f}\n", r.scenario, r.map_kind,
               r.target, r.tracker, pm(r.stats.ar), pm(r.stats.el), r.stats.success.mean());
}

}  // namespace advat

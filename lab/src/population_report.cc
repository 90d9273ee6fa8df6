#include "advat/lab/population_report.h"

#include <fmt/format.h>
#include <fmt/ostream.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>

#include "advat/csv.h"
#include "advat/error.h"
#include "advat/evaluate.h"
#include "advat/lab/crossplay.h"
#include "advat/lab/meta_game.h"
#include "advat/lab/population.h"

namespace advat::lab {
namespace fs = std::filesystem;
namespace {

// RUN/snapshots/u*.ckpt in training order (the names are zero-padded update numbers), every
// `every`-th kept.
std::vector<fs::path> list_snapshots(const fs::path& run, int every) {
  const fs::path dir = run / "snapshots";
  if (!fs::is_directory(dir))
    throw Error(
        fmt::format("{}: no snapshots/ folder; train the run with "
                    "learner.snapshot_every=N to keep them",
                    run.string()));
  std::vector<fs::path> all;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".ckpt" && e.path().filename().string().rfind('u', 0) == 0)
      all.push_back(e.path());
  std::sort(all.begin(), all.end());
  std::vector<fs::path> kept;
  for (size_t i = 0; i < all.size(); i += size_t(every)) kept.push_back(all[i]);
  if (kept.size() < 2)
    throw Error(fmt::format(
        "{}: {} snapshot(s){}, the population needs at least 2", dir.string(), all.size(),
        every > 1 ? fmt::format(", {} with --every {}", kept.size(), every) : ""));
  return kept;
}

// The run's training scenario, from its resolved.yaml, as a scenario file in `out`.
std::string training_scenario(const fs::path& run, const fs::path& out) {
  const fs::path resolved = run / "resolved.yaml";
  if (!fs::exists(resolved))
    throw Error(
        fmt::format("{}: no resolved.yaml (not a training run directory); give "
                    "--scenario FILE",
                    run.string()));
  YAML::Node scenario;
  try {
    scenario = YAML::LoadFile(resolved.string())["scenario"];
  } catch (const YAML::Exception& e) {
    throw Error(fmt::format("{}: {}", resolved.string(), e.what()));
  }
  if (!scenario.IsMap())
    throw Error(resolved.string() + ": no 'scenario' map (not a training run's resolved.yaml)");
  YAML::Emitter y;
  y << scenario;
  const std::string path = (out / "scenario.yaml").string();
  write_file_atomic(path, "# The training scenario of " + run.string() + "\n" + y.c_str() + "\n");
  return path;
}

// The crossplay config: the scenario, and each snapshot once as tracker and once as target.
std::string write_crossplay_config(const PopulationOptions& o, const fs::path& out,
                                   const std::string& scenario, const std::string& label,
                                   const std::vector<fs::path>& snapshots) {
  YAML::Emitter y;
  y << YAML::BeginMap;
  y << YAML::Key << "description" << YAML::Value
    << "advat population " + o.run_dir + ": every tracker snapshot x every target snapshot";
  y << YAML::Key << "episodes" << YAML::Value << o.episodes;
  y << YAML::Key << "seed" << YAML::Value << o.seed;
  y << YAML::Key << "scenarios" << YAML::Value << YAML::BeginSeq << YAML::Flow << YAML::BeginMap
    << YAML::Key << "label" << YAML::Value << label << YAML::Key << "scenario" << YAML::Value
    << fs::absolute(scenario).string();
  if (!o.overrides.empty()) y << YAML::Key << "overrides" << YAML::Value << o.overrides;
  y << YAML::EndMap << YAML::EndSeq;
  for (const char* role : {"trackers", "targets"}) {
    y << YAML::Key << role << YAML::Value << YAML::BeginSeq;
    for (const auto& s : snapshots)
      y << YAML::Flow << YAML::BeginMap << YAML::Key << "label" << YAML::Value << s.stem().string()
        << YAML::Key << "checkpoint" << YAML::Value << fs::absolute(s).string() << YAML::EndMap;
    y << YAML::EndSeq;
  }
  y << YAML::EndMap;
  const std::string path = (out / "population.yaml").string();
  write_file_atomic(path, std::string(y.c_str()) + "\n");
  return path;
}

// nash_over_time.csv, and one line per k on `log`.
void write_nash_over_time(const MetaGame& g, const fs::path& out, std::ostream& log) {
  const auto solutions = nash_of_prefixes(g.tracker_payoff);
  CsvWriter w((out / "nash_over_time.csv").string(),
              {"k", "role", "strategy", "probability", "value", "gap"});
  fmt::print(log, "\nzero-sum meta-Nash (AR) of the first k snapshots of each side:\n");
  fmt::print(log, "{:>3} {:>12} {:>10}  {}\n", "k", "value", "gap", "support (tracker | target)");
  for (size_t k = 1; k <= solutions.size(); ++k) {
    const auto& s = solutions[k - 1];
    std::vector<std::string> support[2];
    for (int side = 0; side < 2; ++side) {
      const Eigen::VectorXd& p = side == 0 ? s.x : s.y;
      const auto& names = side == 0 ? g.trackers : g.targets;
      for (Eigen::Index i = 0; i < p.size(); ++i) {
        w.row() << int(k) << (side == 0 ? "tracker" : "target") << names[size_t(i)] << p(i)
                << s.value << s.gap;
        if (p(i) > 1e-6) support[side].push_back(fmt::format("{} {:.2f}", names[size_t(i)], p(i)));
      }
    }
    fmt::print(log, "{:>3} {:>12.4g} {:>10.2g}  {} | {}{}\n", k, s.value, s.gap,
               join_names(support[0]), join_names(support[1]),
               s.certified ? "" : "  (not certified: " + s.status + ")");
  }
}

// cycling.csv; returns the verdict line.
std::string write_cycling(const EpisodeGame& g, double z, const fs::path& out) {
  const CyclingTest t = cycling_test(g, z);
  CsvWriter w((out / "cycling.csv").string(),
              {"tracker", "target", "tracker_ar", "contemporary_ar", "difference", "se", "cycles"});
  for (const auto& p : t.pairs)
    w.row() << g.trackers[size_t(p.later)] << g.targets[size_t(p.earlier)] << p.later_ar
            << p.earlier_ar << p.difference << p.se << p.cycles;
  return t.verdict(g.trackers, g.targets);
}

}  // namespace

void run_population(const PopulationOptions& o, std::ostream& log) {
  for (const auto& w : o.overrides)
    if (w.find('=') == std::string::npos)
      throw Error(
          fmt::format("'{}' is not a key.path=value override; advat population takes one "
                      "run directory (see advat population --help)",
                      w));
  const fs::path run(o.run_dir);
  const fs::path out = o.out.empty() ? run / "population" : fs::path(o.out);
  const auto snapshots = list_snapshots(run, o.every);
  make_dirs(out.string());
  const std::string scenario = o.scenario.empty() ? training_scenario(run, out) : o.scenario;
  const std::string label = o.scenario.empty() ? "train" : fs::path(o.scenario).stem().string();
  fmt::print(log, "population of {}: {} snapshots ({} .. {}) a side, {} episodes per cell in {}\n",
             run.string(), snapshots.size(), snapshots.front().stem().string(),
             snapshots.back().stem().string(), o.episodes, scenario);
  CrossplayOptions cp;
  cp.config = write_crossplay_config(o, out, scenario, label, snapshots);
  cp.out = out.string();
  cp.jobs = o.jobs;
  run_crossplay(cp, log);

  const TableQuery ar;  // the tracker's AR; the target's payoff is its negative
  const MetaGame g = load_payoff_table((out / "payoff.csv").string(), ar);
  write_nash_over_time(g, out, log);
  const std::string verdict =
      write_cycling(load_episode_table((out / "crossplay.csv").string(), ar), o.z, out);
  const fs::path png = out / "population.png";
  if (std::error_code ec; fs::remove(png, ec), ec)  // so that a stale plot is not reported as drawn
    throw Error(fmt::format("{}: cannot remove: {}", png.string(), ec.message()));
  if (o.draw_plots)
    o.draw_plots(out.string(), png.string(), (out / "population.ipynb").string(),
                 "population plots");
  fmt::print(
      log,
      "\nresults in {}: payoff.csv, crossplay.csv (snapshot x snapshot), nash_over_time.csv, "
      "cycling.csv{}\n{}\n",
      out.string(), fs::exists(png) ? ", population.png, population.ipynb" : "", verdict);
}

}  // namespace advat::lab

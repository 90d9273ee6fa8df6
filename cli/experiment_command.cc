// `advat experiment`: several trainings, then every trained tracker evaluated in every
// setting, written as a Table-1-shaped summary (paper 4.4). The paper's Table 1 and its
// ablation (fig. 3 right) are configs of this command.
#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <filesystem>
#include <map>

#include "advat/config.h"
#include "advat/csv.h"
#include "advat/error.h"
#include "advat/evaluate.h"
#include "commands.h"

namespace advat::cli {
namespace fs = std::filesystem;
namespace {

struct RunSpec {
  std::string name, config;
  std::vector<std::string> overrides;
};

struct SettingSpec {
  std::string map, target, scenario, target_from;
  std::vector<std::string> overrides;
};

std::vector<std::string> string_list(const ConfigDoc& doc, const YAML::Node& n,
                                     const std::string& path) {
  std::vector<std::string> out;
  if (!n.IsDefined()) return out;
  if (!n.IsSequence()) throw Error(doc.where(n, path) + path + " must be a list of key=value");
  for (const auto& x : n) out.push_back(x.Scalar());
  return out;
}

std::string required(const ConfigDoc& doc, const YAML::Node& n, const std::string& key,
                     const std::string& path) {
  if (!n[key].IsDefined() || !n[key].IsScalar())
    throw Error(doc.where(n, path) + path + "." + key + " is required");
  return n[key].Scalar();
}

// The experiment's `profile:` as the override that hands it to every run and every evaluation
// setting (a run's or setting's own overrides, applied after it, may still change it).
std::vector<std::string> profile_override(const ConfigDoc& doc, const YAML::Node& n) {
  if (!n.IsDefined() || n.IsNull()) return {};
  const std::vector<std::string> known = known_profiles();
  if (!n.IsScalar() || std::find(known.begin(), known.end(), n.Scalar()) == known.end())
    throw Error(fmt::format("{}'profile' must be one of {}, got {}{}", doc.where(n, "profile"),
                            fmt::join(known, ", "),
                            n.IsScalar() ? "'" + n.Scalar() + "'" : "a map or list",
                            n.IsScalar() ? did_you_mean(n.Scalar(), known) : ""));
  return {"profile=" + n.Scalar()};
}

}  // namespace

int run_experiment(const ExperimentOptions& o) {
  ConfigDoc doc = ConfigDoc::load_file(o.config);
  doc.apply_overrides(o.overrides);
  const YAML::Node& root = doc.root();
  check_keys(doc, root, "", "an experiment config", {"description", "profile", "runs", "evaluate"});
  const std::vector<std::string> profile = profile_override(doc, root["profile"]);

  std::vector<RunSpec> runs;
  const YAML::Node rn = root["runs"];
  if (!rn.IsMap() || rn.size() == 0)
    throw Error(doc.where(rn.IsDefined() ? rn : root, "runs") +
                "'runs' must map run names to training configs");
  for (const auto& kv : rn) {
    RunSpec r;
    r.name = kv.first.Scalar();
    const std::string path = "runs." + r.name;
    if (kv.second.IsScalar()) {
      r.config = resolve_relative(o.config, kv.second.Scalar());
    } else {
      check_keys(doc, kv.second, path, path, {"config", "overrides"});
      r.config = resolve_relative(o.config, required(doc, kv.second, "config", path));
      r.overrides = string_list(doc, kv.second["overrides"], path + ".overrides");
    }
    runs.push_back(r);
  }

  const YAML::Node ev = root["evaluate"];
  check_keys(doc, ev, "evaluate", "evaluate", {"episodes", "seed", "settings"});
  const Params ep = resolve_params(
      doc, ev, "evaluate",
      {ParamSpec::Int("episodes", 100, 1, 1000000, "episodes per tracker and setting"),
       ParamSpec::Int("seed", 1, 0, int64_t(1) << 62, "evaluation seed")},
      "evaluate", {"settings"});
  const int episodes = int(ep.get_int("episodes"));
  const uint64_t seed = uint64_t(ep.get_int("seed"));
  std::vector<SettingSpec> settings;
  const YAML::Node sn = ev["settings"];
  if (!sn.IsSequence() || sn.size() == 0)
    throw Error(doc.where(sn.IsDefined() ? sn : ev, "evaluate.settings") +
                "evaluate.settings must be a list of {map, target, scenario}");
  for (size_t i = 0; i < sn.size(); ++i) {
    const std::string path = fmt::format("evaluate.settings[{}]", i);
    check_keys(doc, sn[i], path, path, {"map", "target", "scenario", "target_from", "overrides"});
    SettingSpec s;
    s.map = required(doc, sn[i], "map", path);
    s.target = required(doc, sn[i], "target", path);
    s.scenario = resolve_relative(o.config, required(doc, sn[i], "scenario", path));
    if (sn[i]["target_from"].IsDefined()) {
      s.target_from = sn[i]["target_from"].Scalar();
      bool found = false;
      for (const auto& r : runs) found |= r.name == s.target_from;
      if (!found)
        throw Error(doc.where(sn[i]["target_from"], path + ".target_from") +
                    fmt::format("target_from '{}' is not one of the runs", s.target_from));
    }
    s.overrides = string_list(doc, sn[i]["overrides"], path + ".overrides");
    settings.push_back(s);
  }

  make_dirs(o.out);
  for (const auto& r : runs) {
    TrainOptions t;
    t.inputs.files = {r.config};
    t.inputs.overrides = profile;
    t.inputs.overrides.insert(t.inputs.overrides.end(), r.overrides.begin(), r.overrides.end());
    t.out = (fs::path(o.out) / r.name).string();
    t.workers = o.workers;
    t.budget = o.budget;
    if (fs::exists(fs::path(t.out) / "best.ckpt") && fs::exists(fs::path(t.out) / "done")) {
      fmt::print("run '{}': already trained in {}, reusing it\n", r.name, t.out);
      continue;
    }
    if (fs::exists(fs::path(t.out) / "last.ckpt")) t.resume = t.out;  // interrupted: continue
    fmt::print("\n=== run '{}': {} ===\n", r.name, r.config);
    std::fflush(stdout);
    run_train_only(t);
    write_file_atomic((fs::path(t.out) / "done").string(), "trained\n");
  }

  // Every run's best tracker in every setting.
  std::vector<Scenario> scenarios;
  std::vector<std::pair<size_t, size_t>> which;  // (setting, run)
  for (size_t si = 0; si < settings.size(); ++si) {
    const auto& st = settings[si];
    for (size_t ri = 0; ri < runs.size(); ++ri) {
      std::vector<std::string> ov = profile;
      ov.insert(ov.end(), st.overrides.begin(), st.overrides.end());
      const std::string ckpt = (fs::path(o.out) / runs[ri].name / "best.ckpt").string();
      // Each checkpoint is played by the policy that reads it, whatever learner wrote it.
      ov.insert(ov.end(), {"tracker.policy=" + checkpoint_policy(ckpt),
                           "tracker.checkpoint=" + ckpt, "tracker.label=" + runs[ri].name});
      if (!st.target_from.empty()) {
        const std::string target_ckpt =
            (fs::path(o.out) / st.target_from / "best.ckpt").string();
        ov.insert(ov.end(), {"target.policy=" + checkpoint_policy(target_ckpt),
                             "target.checkpoint=" + target_ckpt, "target.label=" + st.target});
      }
      Scenario s = load_scenario(st.scenario, ov);
      s.source = fmt::format("{}_{}_{}", st.map, st.target, runs[ri].name);
      write_resolved(s, (fs::path(o.out) / ("resolved-" + s.source + ".yaml")).string());
      scenarios.push_back(std::move(s));
      which.push_back({si, ri});
    }
  }
  fmt::print("\n=== evaluation: {} trackers x {} settings, {} episodes each ===\n", runs.size(),
             settings.size(), episodes);
  auto results = evaluate(scenarios, episodes, seed, o.out);
  if (results.size() != scenarios.size())
    throw Error("table.csv needs one map kind per setting; see summary.csv for the results");

  // Table 1's shape: one row per (map, target), AR and EL columns per trained tracker.
  std::vector<std::string> header = {"map", "target"};
  for (const char* m : {"ar", "el"})
    for (const auto& r : runs) {
      header.push_back(fmt::format("{}_mean_{}", m, r.name));
      header.push_back(fmt::format("{}_std_{}", m, r.name));
    }
  CsvWriter table((fs::path(o.out) / "table.csv").string(), header);
  fmt::print("\n{:<8} {:<8}", "Map", "Target");
  for (const char* m : {"AR", "EL"})
    for (const auto& r : runs) fmt::print(" {:>14}", fmt::format("{} {}", m, r.name));
  fmt::print("\n");
  for (size_t si = 0; si < settings.size(); ++si) {
    std::vector<std::string> row = {settings[si].map, settings[si].target};
    std::string line = fmt::format("{:<8} {:<8}", settings[si].map, settings[si].target);
    for (int metric = 0; metric < 2; ++metric)
      for (size_t ri = 0; ri < runs.size(); ++ri) {
        const RunningStat& st = metric == 0 ? results[si * runs.size() + ri].stats.ar
                                            : results[si * runs.size() + ri].stats.el;
        row.push_back(format_number(st.mean()));
        row.push_back(format_number(st.std()));
        line += fmt::format(" {:>14}", fmt::format("{:.0f}±{:.0f}", st.mean(), st.std()));
      }
    table.write(row);
    fmt::print("{}\n", line);
  }
  fmt::print(
      "\nresults: {0}/table.csv (Table 1 shape), {0}/summary.csv, {0}/eval.csv; "
      "training curves: {0}/<run>/metrics.csv\n",
      o.out);
  return 0;
}

}  // namespace advat::cli

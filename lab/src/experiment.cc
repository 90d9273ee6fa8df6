#include "advat/lab/experiment.h"

#include <fmt/format.h>
#include <fmt/ostream.h>
#include <fmt/ranges.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <thread>

#include "advat/config.h"
#include "advat/csv.h"
#include "advat/error.h"
#include "advat/evaluate.h"
#include "advat/lab/episode_video.h"
#include "advat/lab/claim.h"
#include "advat/lab/html_report.h"
#include "advat/lab/report.h"
#include "advat/lab/runner.h"
#include "advat/lab/trials.h"

namespace advat::lab {
namespace fs = std::filesystem;
namespace {

struct SettingSpec {
  std::string map, target, scenario, target_from;
  std::vector<std::string> overrides;
};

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

// `profile` followed by a run's or a setting's own overrides.
std::vector<std::string> with_profile(const std::vector<std::string>& profile,
                                      std::vector<std::string> own) {
  own.insert(own.begin(), profile.begin(), profile.end());
  return own;
}

// Every trial's best tracker in every setting; results in setting-major order.
std::vector<SettingResult> evaluate_trials(const std::vector<Trial>& trials,
                                           const std::vector<RunSpec>& runs,
                                           const std::vector<SettingSpec>& settings, int episodes,
                                           uint64_t seed, const std::string& out, int jobs,
                                           int videos, std::ostream& log) {
  std::vector<Scenario> scenarios;
  for (size_t si = 0; si < settings.size(); ++si) {
    const auto& st = settings[si];
    for (const auto& trial : trials) {
      std::vector<std::string> ov = st.overrides;
      const std::string ckpt = (fs::path(trial.dir) / "best.ckpt").string();
      // Each checkpoint is played by the policy that reads it, whatever learner wrote it.
      ov.insert(ov.end(), {"tracker.policy=" + checkpoint_policy(ckpt),
                           "tracker.checkpoint=" + ckpt, "tracker.label=" + trial.arm});
      if (!st.target_from.empty()) {
        size_t from = 0;
        while (runs[from].name != st.target_from) ++from;
        const Trial& target = sibling_trial(trials, trial, from);
        const std::string target_ckpt = (fs::path(target.dir) / "best.ckpt").string();
        ov.insert(ov.end(), {"target.policy=" + checkpoint_policy(target_ckpt),
                             "target.checkpoint=" + target_ckpt, "target.label=" + st.target});
      }
      Scenario s = load_scenario(st.scenario, ov);
      s.source = fmt::format("{}_{}_{}", st.map, st.target, trial.name);
      std::string file = "resolved-" + s.source + ".yaml";
      std::replace(file.begin(), file.end(), '/', '_');  // a seeded trial is "<arm>/seed<k>"
      write_resolved(s, (fs::path(out) / file).string());
      scenarios.push_back(std::move(s));
    }
  }
  fmt::print(log, "\n=== evaluation: {} trackers x {} settings, {} episodes each, {} at once ===\n",
             trials.size(), settings.size(), episodes, jobs);
  log.flush();
  // Rerunning the same command continues a stopped evaluation, as it continues the training.
  auto results = evaluate(scenarios, episodes, seed, out,
                          {.jobs = jobs, .resume = true, .progress = true, .log = &log});
  if (results.size() != scenarios.size())
    throw Error("table.csv needs one map kind per setting; see summary.csv for the results");
  if (videos > 0) write_eval_videos(scenarios, seed, out, {.best_worst = videos}, log);

  return results;
}

// The runs `--only` names, in config order. A setting whose target comes from a left-out run
// cannot be played, so that run must be named too.
std::vector<RunSpec> only_runs(const std::vector<RunSpec>& runs,
                               const std::vector<SettingSpec>& settings,
                               const std::vector<std::string>& only) {
  std::vector<std::string> names;
  for (const auto& r : runs) names.push_back(r.name);
  for (const auto& name : only)
    if (std::find(names.begin(), names.end(), name) == names.end())
      throw Error(fmt::format("--only: '{}' is not a run of the config (runs: {}){}", name,
                              fmt::join(names, ", "), did_you_mean(name, names)));
  auto named = [&](const std::string& name) {
    return std::find(only.begin(), only.end(), name) != only.end();
  };
  for (const auto& s : settings)
    if (!s.target_from.empty() && !named(s.target_from))
      throw Error(fmt::format("--only: setting {}/{} plays the target of run '{}'; name it too",
                              s.map, s.target, s.target_from));
  std::vector<RunSpec> kept;
  for (const auto& r : runs)
    if (named(r.name)) kept.push_back(r);
  return kept;
}

}  // namespace

void run_experiment(const ExperimentOptions& o, std::ostream& log) {
  const std::vector<std::string> config_keys = {"description", "profile", "runs",      "evaluate",
                                                "seeds",       "grid",    "statistics"};
  const CommandOverrides overrides = split_command_overrides(o.overrides, config_keys);
  ConfigDoc doc = ConfigDoc::load_file(o.config);
  doc.apply_overrides(overrides.config);
  const YAML::Node& root = doc.root();
  check_keys(doc, root, "", "an experiment config", config_keys);
  const std::vector<std::string> profile = profile_override(doc, root["profile"]);

  std::vector<RunSpec> runs;
  const YAML::Node rn = root["runs"];
  // A const node's missing key is invalid: IsMap() would throw yaml-cpp's own error.
  if (!rn.IsDefined() || !rn.IsMap() || rn.size() == 0)
    throw Error(doc.where(rn.IsDefined() ? rn : root, "runs") +
                "'runs' must map run names to training configs");
  check_unique_keys(doc, rn, "runs", "runs");
  for (const auto& kv : rn) {
    RunSpec r;
    r.name = kv.first.Scalar();
    const std::string path = "runs." + r.name;
    r.overrides = profile;
    if (kv.second.IsScalar()) {
      r.config = resolve_relative(o.config, kv.second.Scalar());
    } else {
      check_keys(doc, kv.second, path, path, {"config", "overrides"});
      r.config = resolve_relative(o.config, required(doc, kv.second, "config", path));
      r.overrides =
          with_profile(profile, string_list(doc, kv.second["overrides"], path + ".overrides"));
    }
    runs.push_back(r);
  }

  const YAML::Node ev = root["evaluate"];
  if (!ev.IsDefined())
    throw Error(doc.where(root, "evaluate") +
                "an experiment config needs an evaluate: block (episodes, seed, settings)");
  check_keys(doc, ev, "evaluate", "evaluate", {"episodes", "seed", "settings", "videos"});
  const Params ep = resolve_params(
      doc, ev, "evaluate",
      {ParamSpec::Int("episodes", 100, 1, 1000000, "episodes per tracker and setting"),
       ParamSpec::Int("seed", 1, 0, int64_t(1) << 62, "evaluation seed"),
       ParamSpec::Int("videos", 0, 0, 1000,
                      "MP4 videos of the first, the K best and the K worst episodes by AR of "
                      "each setting, listed in videos.csv")},
      "evaluate", {"settings"});
  const int episodes = int(ep.get_int("episodes"));
  const uint64_t seed = uint64_t(ep.get_int("seed"));
  if (ep.get_int("videos") > 0 && !video_support(".mp4"))
    throw Error(doc.where(ev["videos"], "evaluate.videos") +
                "built without video support for .mp4 (FFmpeg's libraries)");
  std::vector<SettingSpec> settings;
  const YAML::Node sn = ev["settings"];
  if (!sn.IsDefined() || !sn.IsSequence() || sn.size() == 0)  // IsDefined first: see load_train_config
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
    s.overrides = with_profile(profile, string_list(doc, sn[i]["overrides"], path + ".overrides"));
    settings.push_back(s);
  }

  if (!o.only.empty()) runs = only_runs(runs, settings, o.only);
  add_training_overrides(runs, overrides.training, log);
  // The trackers are evaluated on what they were trained to see.
  for (const auto& t : overrides.training)
    if (t.rfind("world.", 0) == 0)
      for (auto& s : settings) s.overrides.push_back(t);
  const std::vector<Trial> trials = expand_trials(runs, parse_sweep(doc, root), o.out);
  const StatsOptions stats = parse_statistics(doc, root);

  check_trials(trials);
  make_dirs(o.out);
  const std::string only_flag =
      o.only.empty() ? "" : fmt::format(" --only {}", fmt::join(o.only, ","));
  const auto runner = child_process_runner(o.pool);
  const bool write_tables = train_share(
      trials, o.pool,
      {.shard = o.shard,
       .merge = o.merge,
       .command = fmt::format("advat experiment {}{} --out {}", o.config, only_flag, o.out),
       .join_ranks = o.join_ranks},
      *runner, log);
  if (!write_tables) return;
  // One process evaluates and writes the tables: a second one (another --merge, the
  // unsharded command once every trial is done) refuses rather than write them alongside.
  const DirectoryClaim tables_claim = claim_directory(o.out);

  // As many evaluations at once as the training used cores.
  const int cores =
      o.pool.workers > 0 ? o.pool.workers : int(std::max(1u, std::thread::hardware_concurrency()));
  const auto results = evaluate_trials(trials, runs, settings, episodes, seed, o.out,
                                       o.pool.jobs * cores, int(ep.get_int("videos")), log);
  std::vector<SettingLabel> labels;
  std::vector<std::vector<SettingResult>> by_setting(settings.size());
  for (size_t si = 0; si < settings.size(); ++si) {
    labels.push_back({settings[si].map, settings[si].target});
    for (size_t t = 0; t < trials.size(); ++t)
      by_setting[si].push_back(results[si * trials.size() + t]);
  }
  write_sweep_report(trials, labels, by_setting, stats, o.out, log);
  if (o.draw_plots) o.draw_plots(o.out);
  fmt::print(
      log,
      "\nresults: {0}/table.csv (Table 1 shape), {0}/trials.csv, {0}/arms.csv, {0}/paired.csv, "
      "{0}/evaluation_paired.csv, {0}/learning_curves.png, {0}/evaluation.png, {0}/summary.csv, "
      "{0}/eval.csv; training curves: {0}/<trial>/metrics.csv\n",
      o.out);
  fmt::print(log, "report: {} (open it in a browser)\n", write_html_report(o.out));
}

}  // namespace advat::lab

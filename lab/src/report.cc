#include "advat/lab/report.h"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <limits>

#include "advat/csv.h"
#include "advat/error.h"
#include "advat/text_table.h"

namespace advat::lab {
namespace fs = std::filesystem;
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Per-trial values, one column per metric; NaN where a trial has none.
struct MetricTable {
  std::vector<std::string> names;
  std::vector<std::vector<double>> values;  // [metric][trial]
  void add(std::string name, std::vector<double> v) {
    names.push_back(std::move(name));
    values.push_back(std::move(v));
  }
  const std::vector<double>& get(const std::string& name) const {
    for (size_t i = 0; i < names.size(); ++i)
      if (names[i] == name) return values[i];
    throw Error("no metric " + name);
  }
};

std::string setting_metric(const char* m, const SettingLabel& s) {
  return fmt::format("{}[{}/{}]", m, s.map, s.target);
}

MetricTable trial_metrics(const std::vector<Trial>& trials,
                          const std::vector<SettingLabel>& settings,
                          const std::vector<std::vector<SettingResult>>& results,
                          const StatsOptions& st) {
  std::vector<CurveSummary> curves;
  for (const auto& t : trials)
    curves.push_back(summarize_curve(
        read_validation_curve((fs::path(t.dir) / "metrics.csv").string()), st.thresholds));
  MetricTable m;
  auto column = [&](std::string name, auto get) {
    std::vector<double> v;
    for (const auto& c : curves) v.push_back(get(c));
    m.add(std::move(name), std::move(v));
  };
  column("validations", [](const CurveSummary& c) { return double(c.validations); });
  column("global_updates", [](const CurveSummary& c) { return c.global_updates; });
  column("env_steps", [](const CurveSummary& c) { return c.env_steps; });
  column("wall_seconds", [](const CurveSummary& c) { return c.wall_seconds; });
  column("best_val_ar", [](const CurveSummary& c) { return c.best_ar; });
  column("best_val_el", [](const CurveSummary& c) { return c.best_el; });
  column("final_val_ar", [](const CurveSummary& c) { return c.final_ar; });
  column("final_val_el", [](const CurveSummary& c) { return c.final_el; });
  column("auc_val_ar", [](const CurveSummary& c) { return c.auc_ar; });
  for (size_t k = 0; k < st.thresholds.size(); ++k) {
    const std::string t = format_number(st.thresholds[k]);
    column("steps_to_" + t, [k](const CurveSummary& c) { return c.reach[k].env_steps; });
    column("seconds_to_" + t, [k](const CurveSummary& c) { return c.reach[k].wall_seconds; });
  }
  for (size_t s = 0; s < settings.size(); ++s)
    for (const char* metric : {"ar", "el"}) {
      std::vector<double> v;
      for (const auto& r : results[s])
        v.push_back(metric[0] == 'a' ? r.stats.ar.mean() : r.stats.el.mean());
      m.add(setting_metric(metric, settings[s]), std::move(v));
    }
  return m;
}

std::string seed_text(const Trial& t) { return t.seed ? std::to_string(*t.seed) : ""; }

void write_trials_csv(const std::vector<Trial>& trials, const MetricTable& m,
                      const std::string& path) {
  std::vector<std::string> header = {"trial", "arm", "run", "seed"};
  header.insert(header.end(), m.names.begin(), m.names.end());
  CsvWriter csv(path, header);
  for (size_t t = 0; t < trials.size(); ++t) {
    std::vector<std::string> row = {trials[t].name, trials[t].arm, trials[t].run,
                                    seed_text(trials[t])};
    for (const auto& col : m.values) row.push_back(format_number(col[t]));
    csv.write(row);
  }
}

struct ArmStats {
  std::vector<std::string> arms;
  std::vector<std::vector<size_t>> members;  // [arm] -> trial indices
};

ArmStats group_by_arm(const std::vector<Trial>& trials) {
  ArmStats a;
  a.arms = arm_names(trials);
  a.members.resize(a.arms.size());
  for (size_t t = 0; t < trials.size(); ++t)
    for (size_t i = 0; i < a.arms.size(); ++i)
      if (trials[t].arm == a.arms[i]) a.members[i].push_back(t);
  return a;
}

std::vector<double> pick(const std::vector<double>& v, const std::vector<size_t>& idx) {
  std::vector<double> out;
  for (size_t i : idx) out.push_back(v[i]);
  return out;
}

// Values of two arms lined up by seed (the trials of one seed share their maps and starts).
std::pair<std::vector<double>, std::vector<double>> paired_values(const std::vector<Trial>& trials,
                                                                  const std::vector<double>& v,
                                                                  const std::vector<size_t>& a,
                                                                  const std::vector<size_t>& b) {
  std::vector<double> x, y;
  for (size_t i : a)
    for (size_t j : b)
      if (trials[i].seed == trials[j].seed) x.push_back(v[i]), y.push_back(v[j]);
  return {x, y};
}

std::string interval_text(const Interval& iv, int decimals = 1) {
  if (iv.n == 0) return "-";
  if (iv.n < 2) return fmt::format("{:.{}f} (n=1)", iv.mean, decimals);
  return fmt::format("{:.{}f} [{:.{}f}, {:.{}f}]", iv.mean, decimals, iv.lo, decimals, iv.hi,
                     decimals);
}

void write_table1_csv(const std::vector<std::string>& arms, const ArmStats& g,
                      const std::vector<SettingLabel>& settings,
                      const std::vector<std::vector<SettingResult>>& results,
                      const std::string& path) {
  // Every episode of an arm's trials pooled: with one trial per arm, that trial's numbers.
  auto pooled = [&](size_t s, size_t arm, bool ar) {
    double n = 0, sum = 0, sq = 0;
    for (size_t t : g.members[arm]) {
      const RunningStat& st = ar ? results[s][t].stats.ar : results[s][t].stats.el;
      const double k = double(st.count());
      n += k;
      sum += k * st.mean();
      sq += k * (st.std() * st.std() + st.mean() * st.mean());
    }
    const double mean = n ? sum / n : 0;
    return std::pair{mean, n ? std::sqrt(std::max(0.0, sq / n - mean * mean)) : 0.0};
  };
  std::vector<std::string> header = {"map", "target"};
  for (const char* m : {"ar", "el"})
    for (const auto& a : arms) {
      header.push_back(fmt::format("{}_mean_{}", m, a));
      header.push_back(fmt::format("{}_std_{}", m, a));
    }
  CsvWriter table(path, header);
  for (size_t s = 0; s < settings.size(); ++s) {
    std::vector<std::string> row = {settings[s].map, settings[s].target};
    for (bool ar : {true, false})
      for (size_t a = 0; a < arms.size(); ++a) {
        auto [mean, sd] = pooled(s, a, ar);
        row.push_back(format_number(mean));
        row.push_back(format_number(sd));
      }
    table.write(row);
  }
}

// Every line of `text` after `indent`.
std::string indented(const std::string& text, const std::string& indent) {
  std::string out;
  size_t begin = 0;
  while (begin < text.size()) {
    const size_t end = text.find('\n', begin);
    out += indent + text.substr(begin, end == std::string::npos ? end : end + 1 - begin);
    if (end == std::string::npos) break;
    begin = end + 1;
  }
  return out;
}

void print_table1(const std::vector<std::string>& arms, const std::vector<SettingLabel>& settings,
                  const std::vector<std::vector<Interval>>& ar,
                  const std::vector<std::vector<Interval>>& el, std::ostream& out) {
  TextTable t;
  t.header = {"Map", "Target"};
  t.right = {false, false};
  for (const char* m : {"AR", "EL"})
    for (const auto& a : arms) {
      t.header.push_back(fmt::format("{} {}", m, a));
      t.right.push_back(true);
    }
  for (size_t s = 0; s < settings.size(); ++s) {
    std::vector<std::string> row = {settings[s].map, settings[s].target};
    for (const auto* m : {&ar, &el})
      for (size_t a = 0; a < arms.size(); ++a) row.push_back(interval_text((*m)[s][a], 0));
    t.rows.push_back(std::move(row));
  }
  fmt::print(out, "\n{}", t.str());
}

}  // namespace

void write_learning_curves(const std::vector<Trial>& trials,
                           const std::vector<std::vector<CurvePoint>>& curves,
                           const BootstrapOptions& bo, const std::string& path) {
  const ArmStats g = group_by_arm(trials);
  CsvWriter csv(path, {"arm", "global_updates", "env_steps", "n", "val_ar_mean", "ci_lo", "ci_hi",
                       "level", "bootstrap_samples", "bootstrap_seed"});
  for (size_t a = 0; a < g.arms.size(); ++a) {
    const std::vector<size_t>& members = g.members[a];
    // The updates of the arm's first trial that every other trial validated at too.
    for (const CurvePoint& first : curves[members[0]]) {
      std::vector<double> ar, steps;
      for (size_t t : members) {
        const auto& c = curves[t];
        const auto it = std::find_if(c.begin(), c.end(), [&](const CurvePoint& p) {
          return p.global_updates == first.global_updates;
        });
        if (it == c.end()) break;
        ar.push_back(it->ar);
        steps.push_back(it->env_steps);
      }
      if (ar.size() != members.size()) continue;
      double steps_sum = 0;
      for (double x : steps) steps_sum += x;
      const Interval iv = bootstrap_mean(ar, bo);
      csv.row() << g.arms[a] << first.global_updates << steps_sum / double(steps.size()) << iv.n
                << iv.mean << iv.lo << iv.hi << bo.level << bo.samples << bo.seed;
    }
  }
}

void write_evaluation_paired(const std::vector<ArmEpisodes>& arms,
                             const std::vector<SettingLabel>& settings, const BootstrapOptions& bo,
                             const std::string& path, std::ostream& out) {
  CsvWriter csv(path, {"map", "target", "arm_a", "arm_b", "metric", "n", "mean_diff", "ci_lo",
                       "ci_hi", "resolved", "level", "bootstrap_samples", "bootstrap_seed"});
  std::vector<std::string> resolved, unresolved;
  for (size_t s = 0; s < settings.size(); ++s)
    for (size_t a = 0; a < arms.size(); ++a)
      for (size_t b = a + 1; b < arms.size(); ++b)
        for (const bool is_ar : {true, false}) {
          const auto& x = (is_ar ? arms[a].ar : arms[a].el)[s];
          const auto& y = (is_ar ? arms[b].ar : arms[b].el)[s];
          if (x.size() != y.size())
            throw Error(
                fmt::format("{}: setting {}/{} has {} episodes of {} and {} of {}; "
                            "paired episodes need the same episodes",
                            path, settings[s].map, settings[s].target, x.size(), arms[a].arm,
                            y.size(), arms[b].arm));
          const Interval iv = bootstrap_paired_difference(x, y, bo);
          csv.write({settings[s].map, settings[s].target, arms[a].arm, arms[b].arm,
                     is_ar ? "ar" : "el", std::to_string(iv.n), format_number(iv.mean),
                     format_number(iv.lo), format_number(iv.hi), iv.resolved() ? "1" : "0",
                     format_number(bo.level), std::to_string(bo.samples), std::to_string(bo.seed)});
          if (is_ar && iv.n >= 2)
            (iv.resolved() ? resolved : unresolved)
                .push_back(fmt::format("  {} - {}  {}/{}: {:+.1f} [{:+.1f}, {:+.1f}], {} episodes",
                                       arms[a].arm, arms[b].arm, settings[s].map,
                                       settings[s].target, iv.mean, iv.lo, iv.hi, iv.n));
        }
  if (arms.size() < 2) return;
  fmt::print(
      out,
      "\npaired differences of test AR (the same episodes: maps and starts), resolved: the {}% "
      "interval excludes 0\n",
      int(std::lround(100 * bo.level)));
  if (resolved.empty()) fmt::print(out, "  none\n");
  for (const auto& l : resolved) fmt::print(out, "{}\n", l);
  fmt::print(out, "not resolved (the interval contains 0):\n");
  if (unresolved.empty()) fmt::print(out, "  none\n");
  for (const auto& l : unresolved) fmt::print(out, "{}\n", l);
}

StatsOptions parse_statistics(const ConfigDoc& doc, const YAML::Node& root) {
  StatsOptions o;
  if (!root.IsMap()) throw Error(doc.where(root, "") + "an experiment config must be a map");
  const YAML::Node n = root["statistics"];
  if (!n.IsDefined()) return o;
  if (!n.IsMap()) throw Error(doc.where(n, "statistics") + "statistics must be a map");
  const Params p = resolve_params(
      doc, n, "statistics",
      {ParamSpec::Int("bootstrap", 10000, 100, 10000000, "bootstrap resamples B"),
       ParamSpec::Int("seed", 1, 0, int64_t(1) << 62, "seed of the bootstrap resampling"),
       ParamSpec::Double("level", 0.95, 0.5, 0.999, "confidence level of the intervals")},
      "statistics", {"thresholds"});
  o.bootstrap.samples = int(p.get_int("bootstrap"));
  o.bootstrap.seed = uint64_t(p.get_int("seed"));
  o.bootstrap.level = p.get_double("level");
  if (const YAML::Node t = n["thresholds"]; t.IsDefined()) {
    if (!t.IsSequence())
      throw Error(doc.where(t, "statistics.thresholds") +
                  "statistics.thresholds must be a list of validation AR levels");
    o.thresholds.clear();
    for (size_t i = 0; i < t.size(); ++i) {
      const std::string path = fmt::format("statistics.thresholds[{}]", i);
      char* end = nullptr;
      const std::string text = t[i].IsScalar() ? t[i].Scalar() : "";
      const double v = std::strtod(text.c_str(), &end);
      if (text.empty() || *end || !std::isfinite(v))
        throw Error(doc.where(t[i], path) + path + " must be a number, got '" + text + "'");
      o.thresholds.push_back(v);
    }
  }
  return o;
}

void write_sweep_report(const std::vector<Trial>& trials, const std::vector<SettingLabel>& settings,
                        const std::vector<std::vector<SettingResult>>& results,
                        const StatsOptions& st, const std::string& out_dir, std::ostream& log) {
  const MetricTable m = trial_metrics(trials, settings, results, st);
  const ArmStats g = group_by_arm(trials);
  const auto& bo = st.bootstrap;
  const fs::path dir(out_dir);
  write_table1_csv(g.arms, g, settings, results, (dir / "table.csv").string());
  write_trials_csv(trials, m, (dir / "trials.csv").string());
  std::vector<std::vector<CurvePoint>> curves;
  for (const auto& t : trials)
    curves.push_back(read_validation_curve((fs::path(t.dir) / "metrics.csv").string()));
  write_learning_curves(trials, curves, bo, (dir / "curves.csv").string());

  const std::vector<std::string> tail = {format_number(bo.level), std::to_string(bo.samples),
                                         std::to_string(bo.seed)};
  CsvWriter arms_csv((dir / "arms.csv").string(), {"arm", "metric", "n", "mean", "ci_lo", "ci_hi",
                                                   "level", "bootstrap_samples", "bootstrap_seed"});
  for (size_t a = 0; a < g.arms.size(); ++a)
    for (size_t k = 0; k < m.names.size(); ++k) {
      const Interval iv = bootstrap_mean(pick(m.values[k], g.members[a]), bo);
      std::vector<std::string> row = {g.arms[a],
                                      m.names[k],
                                      std::to_string(iv.n),
                                      format_number(iv.mean),
                                      format_number(iv.lo),
                                      format_number(iv.hi)};
      row.insert(row.end(), tail.begin(), tail.end());
      arms_csv.write(row);
    }

  // The differences a reader asks about: learning speed and level, and Table 1's AR.
  std::vector<std::string> headline = {"auc_val_ar", "best_val_ar", "final_val_ar"};
  for (const auto& s : settings) headline.push_back(setting_metric("ar", s));
  std::vector<std::string> resolved, unresolved;
  int untested = 0;  // headline differences with fewer than 2 paired seeds: no interval
  CsvWriter paired_csv((dir / "paired.csv").string(),
                       {"arm_a", "arm_b", "metric", "n", "mean_diff", "ci_lo", "ci_hi", "resolved",
                        "level", "bootstrap_samples", "bootstrap_seed"});
  for (size_t a = 0; a < g.arms.size(); ++a)
    for (size_t b = a + 1; b < g.arms.size(); ++b)
      for (size_t k = 0; k < m.names.size(); ++k) {
        auto [x, y] = paired_values(trials, m.values[k], g.members[a], g.members[b]);
        const Interval iv = bootstrap_paired_difference(x, y, bo);
        std::vector<std::string> row = {g.arms[a],
                                        g.arms[b],
                                        m.names[k],
                                        std::to_string(iv.n),
                                        format_number(iv.mean),
                                        format_number(iv.lo),
                                        format_number(iv.hi),
                                        iv.resolved() ? "1" : "0"};
        row.insert(row.end(), tail.begin(), tail.end());
        paired_csv.write(row);
        if (std::find(headline.begin(), headline.end(), m.names[k]) == headline.end()) continue;
        // Two arms of one trial each: their test AR is compared over episodes below.
        const bool by_episodes =
            g.members[a].size() == 1 && g.members[b].size() == 1 && m.names[k].starts_with("ar[");
        if (iv.n < 2 && by_episodes) continue;
        if (iv.n < 2) {
          ++untested;
          continue;
        }
        (iv.resolved() ? resolved : unresolved)
            .push_back(fmt::format("  {} - {}  {}: {:+.1f} [{:+.1f}, {:+.1f}], {} seeds", g.arms[a],
                                   g.arms[b], m.names[k], iv.mean, iv.lo, iv.hi, iv.n));
      }

  // Table 1 (figure 4), mean and interval: over seeds, or over the episodes of an arm's one
  // trial.
  std::vector<std::vector<Interval>> ar(settings.size()), el(settings.size());
  CsvWriter evaluation_csv((dir / "evaluation.csv").string(),
                           {"map", "target", "arm", "metric", "n", "mean", "ci_lo", "ci_hi", "over",
                            "level", "bootstrap_samples", "bootstrap_seed"});
  for (size_t s = 0; s < settings.size(); ++s)
    for (size_t a = 0; a < g.arms.size(); ++a)
      for (const bool is_ar : {true, false}) {
        const char* metric = is_ar ? "ar" : "el";
        const bool seeds = g.members[a].size() > 1;
        std::vector<double> values;
        if (seeds)
          values = pick(m.get(setting_metric(metric, settings[s])), g.members[a]);
        else
          for (const EpisodeStats& e : results[s][g.members[a][0]].episodes)
            values.push_back(is_ar ? e.tracker_return : double(e.length));
        const Interval iv = bootstrap_mean(values, bo);
        (is_ar ? ar : el)[s].push_back(iv);
        std::vector<std::string> row = {settings[s].map,
                                        settings[s].target,
                                        g.arms[a],
                                        metric,
                                        std::to_string(iv.n),
                                        format_number(iv.mean),
                                        format_number(iv.lo),
                                        format_number(iv.hi),
                                        seeds ? "seeds" : "episodes"};
        row.insert(row.end(), tail.begin(), tail.end());
        evaluation_csv.write(row);
      }
  const int level = int(std::lround(100 * bo.level));
  fmt::print(log,
             "\nTable 1: mean over each arm's trials of their evaluation means [{}% percentile "
             "bootstrap interval over seeds, or over the episodes of an arm's one trial; B = {}, "
             "seed {}]\n",
             level, bo.samples, bo.seed);
  print_table1(g.arms, settings, ar, el, log);

  fmt::print(log, "\nper arm (validation curve; mean [{}% interval] over seeds):\n", level);
  TextTable per_arm{{"arm", "auc_val_ar", "best_val_ar", "final_val_ar"},
                    {false, true, true, true}, {}};
  for (size_t a = 0; a < g.arms.size(); ++a) {
    std::vector<std::string> row = {g.arms[a]};
    for (const char* k : {"auc_val_ar", "best_val_ar", "final_val_ar"})
      row.push_back(interval_text(bootstrap_mean(pick(m.get(k), g.members[a]), bo)));
    per_arm.rows.push_back(std::move(row));
  }
  fmt::print(log, "{}", indented(per_arm.str(), "  "));
  fmt::print(log, "\npaired differences (same seeds), resolved: the {}% interval excludes 0\n",
             level);
  if (resolved.empty()) fmt::print(log, "  none\n");
  for (const auto& l : resolved) fmt::print(log, "{}\n", l);
  fmt::print(log, "not resolved (the interval contains 0):\n");
  if (unresolved.empty()) fmt::print(log, "  none\n");
  for (const auto& l : unresolved) fmt::print(log, "{}\n", l);
  if (untested > 0)
    fmt::print(log,
               "not tested: {} differences with fewer than 2 paired seeds (give the config "
               "`seeds:` to compare arms over seeds; paired.csv has their means)\n",
               untested);

  // Arms of one trial are compared episode by episode (arms with seeds: over seeds, above).
  std::vector<ArmEpisodes> single;
  for (size_t a = 0; a < g.arms.size(); ++a) {
    if (g.members[a].size() != 1) continue;
    ArmEpisodes e{g.arms[a], std::vector<std::vector<double>>(settings.size()),
                  std::vector<std::vector<double>>(settings.size())};
    for (size_t s = 0; s < settings.size(); ++s)
      for (const EpisodeStats& ep : results[s][g.members[a][0]].episodes) {
        e.ar[s].push_back(ep.tracker_return);
        e.el[s].push_back(double(ep.length));
      }
    single.push_back(std::move(e));
  }
  write_evaluation_paired(single, settings, bo, (dir / "evaluation_paired.csv").string(), log);
}

}  // namespace advat::lab

#include "advat/lab/tune_search.h"

#include <fmt/format.h>
#include <fmt/ostream.h>
#include <fmt/ranges.h>
#include <yaml-cpp/yaml.h>

#include <chrono>
#include <cmath>
#include <filesystem>

#include "advat/config.h"
#include "advat/csv.h"
#include "advat/error.h"
#include "advat/evaluate.h"
#include "advat/lab/runner.h"
#include "advat/lab/stats.h"
#include "advat/lab/trials.h"
#include "advat/lab/tune.h"
#include "advat/learner.h"

namespace advat::lab {
namespace fs = std::filesystem;
namespace {

const std::vector<std::string> kObjectives = {"auc_val_ar", "best_val_ar", "final_val_ar",
                                              "best_val_el", "final_val_el"};

double objective_of(const CurveSummary& c, const std::string& metric) {
  if (metric == "auc_val_ar") return c.auc_ar;
  if (metric == "best_val_ar") return c.best_ar;
  if (metric == "final_val_ar") return c.final_ar;
  if (metric == "best_val_el") return c.best_el;
  return c.final_el;
}

struct TuneConfig {
  RunSpec run;
  SweepSpec sweep;
  std::vector<TuneField> fields;
  TuneOptions options;
  std::string objective;
  BootstrapOptions bootstrap;
};

const std::vector<std::string> kTuneBlocks = {"run", "seeds", "fields"};

ParamSpecs tune_params() {
  return {ParamSpec::String("description", "", "what is tuned"),
          ParamSpec::Choice("objective", "auc_val_ar", kObjectives,
                            "the trials.csv statistic whose mean over the seeds is optimised"),
          ParamSpec::Bool("maximize", true, "maximise the objective (false: minimise)"),
          ParamSpec::Choice("algorithm", "LN_BOBYQA", tune_algorithms(), "NLopt algorithm"),
          ParamSpec::Int("points", 20, 1, 100000, "point budget (objective evaluations)"),
          ParamSpec::Double("minutes", 0, 0, 1e9, "wall-time budget of the search (0: none)"),
          ParamSpec::Int("seed", 1, 0, int64_t(1) << 31, "nlopt::srand seed"),
          ParamSpec::Int("bootstrap", 10000, 100, 10000000, "bootstrap resamples of a point's CI")};
}

TuneConfig parse_tune_config(const ConfigDoc& doc, const std::string& path) {
  const YAML::Node& root = doc.root();
  const Params p = resolve_params(doc, root, "tune", tune_params(), "tune config", kTuneBlocks);
  TuneConfig c;
  c.objective = p.get_string("objective");
  c.options.maximize = p.get_bool("maximize");
  c.options.algorithm = p.get_string("algorithm");
  c.options.max_points = int(p.get_int("points"));
  c.options.max_seconds = 60 * p.get_double("minutes");
  c.options.seed = uint64_t(p.get_int("seed"));
  c.bootstrap.samples = int(p.get_int("bootstrap"));

  const YAML::Node rn = root["run"];
  auto rel = [&](const std::string& f) {
    return fs::path(f).is_absolute()
               ? f
               : (fs::path(path).parent_path() / f).lexically_normal().string();
  };
  if (!rn.IsDefined()) {
    throw Error(doc.where(root, "run") +
                "'run' must name a training config (run: x.yaml or run: {config, overrides})");
  } else if (rn.IsScalar()) {
    c.run.config = rel(rn.Scalar());
  } else if (rn.IsMap()) {
    check_keys(doc, rn, "run", "run", {"config", "overrides"});
    if (!rn["config"].IsScalar())
      throw Error(doc.where(rn, "run") + "run.config is required: the training config");
    c.run.config = rel(rn["config"].Scalar());
    c.run.overrides = string_list(doc, rn["overrides"], "run.overrides");
  } else {
    throw Error(doc.where(rn.IsDefined() ? rn : root, "run") +
                "'run' must name a training config (run: x.yaml or run: {config, overrides})");
  }
  c.sweep = parse_sweep(doc, root);
  if (c.sweep.seeds.empty()) c.sweep.seeds = {1};

  const YAML::Node fn = root["fields"];
  if (!fn.IsDefined() || !fn.IsMap() || fn.size() == 0)
    throw Error(doc.where(fn.IsDefined() ? fn : root, "fields") +
                "'fields' must map override keys to {min, max, start, log, integer}");
  check_unique_keys(doc, fn, "fields", "fields");
  for (const auto& kv : fn) {
    const std::string name = kv.first.Scalar(), fpath = "fields." + name;
    if (name.find('.') == std::string::npos)
      throw Error(doc.where(kv.first, fpath) + "field '" + name +
                  "' must be an override path like reward.mu");
    const Params fp =
        resolve_params(doc, kv.second, fpath,
                       {ParamSpec::Double("min", 0, -1e300, 1e300, "lower bound"),
                        ParamSpec::Double("max", 1, -1e300, 1e300, "upper bound"),
                        ParamSpec::Double("start", std::nan(""), -1e300, 1e300,
                                          "first point of local algorithms (default: the middle)"),
                        ParamSpec::Bool("log", false, "search in log10 space"),
                        ParamSpec::Bool("integer", false, "round to an integer")},
                       "field " + name, {});
    if (!kv.second["min"].IsDefined() || !kv.second["max"].IsDefined())
      throw Error(doc.where(kv.second, fpath) + fpath + " needs min and max");
    TuneField f{.name = name,
                .min = fp.get_double("min"),
                .max = fp.get_double("max"),
                .log = fp.get_bool("log"),
                .integer = fp.get_bool("integer")};
    const double start = fp.get_double("start");
    f.start = std::isnan(start)
                  ? (f.log && f.min > 0 ? std::sqrt(f.min * f.max) : 0.5 * (f.min + f.max))
                  : start;
    try {
      check_tune_field(f);
    } catch (const Error& e) {
      throw Error(doc.where(kv.second, fpath) + e.what());
    }
    c.fields.push_back(f);
  }
  return c;
}

std::string value_text(const TuneField& f, double v) {
  return f.integer ? fmt::format("{}", int64_t(v)) : format_number(v);
}

// The config with the command line's keys: the tune config's own applied to it, the others
// added to the run's training overrides. check_tune_config and run_tune share it.
TuneConfig read_tune_config(const TuneSearchOptions& o, std::ostream& log) {
  std::vector<std::string> config_keys = kTuneBlocks;
  for (const auto& spec : tune_params()) config_keys.push_back(spec.name);
  const CommandOverrides overrides = split_command_overrides(o.overrides, config_keys);
  ConfigDoc doc = ConfigDoc::load_file(o.config);
  doc.apply_overrides(overrides.config);
  TuneConfig c = parse_tune_config(doc, o.config);
  // Before the fields: a point's values win over an experiment-wide key.
  std::vector<RunSpec> runs = {c.run};
  add_training_overrides(runs, overrides.training, log);
  c.run = runs.front();
  return c;
}

}  // namespace

void check_tune_config(const TuneSearchOptions& o, std::ostream& log) { read_tune_config(o, log); }

void run_tune(const TuneSearchOptions& o, std::ostream& log) {
  const TuneConfig c = read_tune_config(o, log);
  make_dirs(o.out);
  const fs::path out(o.out);

  std::vector<std::string> header = {"point"};
  for (const auto& f : c.fields) header.push_back(f.name);
  header.insert(header.end(), {"objective", "ci_lo", "ci_hi", "n", "seconds", "best"});
  // Rewritten from the start on a rerun: finished points replay from their directories.
  CsvWriter csv((out / "trials.csv").string(), header);
  double best = std::nan("");
  const PoolOptions& pool = o.pool;
  const auto runner = child_process_runner(pool);

  auto objective = [&](const TunePoint& p) {
    const auto t0 = std::chrono::steady_clock::now();
    RunSpec run = c.run;
    run.name = fmt::format("p{:04}", p.index);
    for (size_t i = 0; i < c.fields.size(); ++i)
      run.overrides.push_back(c.fields[i].name + "=" + value_text(c.fields[i], p.values[i]));
    // Same seed, same objective values: NLopt proposes the same points in the same order, so
    // point k of a rerun must be point k of the first run.
    const fs::path dir = out / "points" / run.name;
    const std::string id = fmt::format("{}\n", fmt::join(run.overrides, "\n"));
    const std::string id_file = (dir / "point.txt").string();
    if (fs::exists(id_file)) {
      const std::string old = read_file(id_file);
      if (old != id)
        throw Error(
            fmt::format("{} holds another point ({}); tune into a new --out", dir.string(), old));
    } else {
      make_dirs(dir.string());
      write_file_atomic(id_file, id);
    }
    const auto trials = expand_trials({run}, c.sweep, (out / "points").string());
    check_trials(trials);
    std::vector<const Trial*> all;
    for (const auto& t : trials) all.push_back(&t);
    const PoolResult r = run_trials(all, pool, *runner, log);
    if (r.stopped) throw TuneStop("stopped");
    if (!r.failed.empty())
      throw Error(fmt::format("point {}: trial(s) {} failed (see their train.log)", run.name,
                              fmt::join(r.failed, ", ")));
    std::vector<double> values;
    for (const auto& t : trials)
      values.push_back(objective_of(
          summarize_curve(read_validation_curve((fs::path(t.dir) / "metrics.csv").string()), {}),
          c.objective));
    const Interval iv = bootstrap_mean(values, c.bootstrap);
    // A point with no finite value counts as the worst possible.
    const double v = iv.n ? iv.mean : (c.options.maximize ? -1e300 : 1e300);
    const bool is_best = std::isnan(best) || (c.options.maximize ? v > best : v < best);
    if (is_best) best = v;
    std::vector<std::string> row = {run.name};
    for (size_t i = 0; i < c.fields.size(); ++i)
      row.push_back(value_text(c.fields[i], p.values[i]));
    row.insert(row.end(),
               {format_number(v), format_number(iv.lo), format_number(iv.hi), std::to_string(iv.n),
                format_number(
                    std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()),
                is_best ? "1" : "0"});
    csv.write(row);
    fmt::print(log, "point {}: {} = {}  ({}{})\n", run.name, c.objective, format_number(v),
               fmt::join(run.overrides.end() - long(c.fields.size()), run.overrides.end(), " "),
               is_best ? ", best so far" : "");
    log.flush();
    return v;
  };

  fmt::print(log,
             "tuning {} field(s) with {}, {} point(s) at most, {} seed(s) per point, objective "
             "{} of {} (mean over seeds)\n",
             c.fields.size(), c.options.algorithm, c.options.max_points, c.sweep.seeds.size(),
             c.options.maximize ? "max" : "min", c.objective);
  const TuneResult r = tune(c.fields, c.options, objective);
  fmt::print(log, "\nNLopt ended: {}{}; {} point(s) in {}/trials.csv\n", r.status,
             r.status == "roundoff_limited" ? " (converged as far as rounding allows: usable)" : "",
             r.points.size(), o.out);
  if (r.best.index >= 0) {
    std::vector<std::string> kv;
    for (size_t i = 0; i < c.fields.size(); ++i)
      kv.push_back(c.fields[i].name + "=" + value_text(c.fields[i], r.best.values[i]));
    fmt::print(log, "best point p{:04}: {} = {}  {}\n", r.best.index, c.objective,
               format_number(r.best.objective), fmt::join(kv, " "));
  }
  if (r.status == "forced_stop")
    throw TrainingStopped(
        "tune stopped; every finished point is kept in trials.csv and its "
        "trials are resumable: rerun the same command to continue",
        0);
  if (!r.usable) throw Error(fmt::format("tune ended with {}", r.status));
}

}  // namespace advat::lab

#include "advat/lab/combine.h"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <tuple>

#include "advat/csv.h"
#include "advat/error.h"
#include "advat/evaluate.h"
#include "advat/lab/report.h"
#include "advat/lab/stats.h"
#include "advat/lab/trials.h"

namespace advat::lab {
namespace fs = std::filesystem;
namespace {

using Rows = std::vector<std::vector<std::string>>;  // row 0 is the header

const std::vector<std::string> kTrialFiles = {"metrics.csv", "command.yaml", "resolved.yaml",
                                              "train.log"};

// The fields as written, blank lines left out.
Rows read_table(const std::string& path) {
  if (!fs::is_regular_file(path))
    throw Error(fmt::format("cannot read {}: {}", path, std::strerror(ENOENT)));
  Rows rows;
  for (auto& r : read_csv(path))
    if (!(r.size() == 1 && r[0].empty())) rows.push_back(std::move(r));
  if (rows.empty()) throw Error(path + " line 1: empty file, expected a header line");
  return rows;
}

void write_table(const std::string& path, const Rows& rows) {
  std::string text;
  for (const auto& r : rows) {
    for (size_t i = 0; i < r.size(); ++i) text += (i ? "," : "") + csv_escape(r[i]);
    text += '\n';
  }
  write_file_atomic(path, text);  // checks the write and the close, keeps no half table
}

// A full disk or a read-only OUT is one line naming the file, as every other write.
void copy_into(const fs::path& from, const fs::path& to) {
  std::error_code ec;
  fs::copy_file(from, to, fs::copy_options::overwrite_existing, ec);
  if (ec)
    throw Error(
        fmt::format("{}: cannot copy {} there: {}", to.string(), from.string(), ec.message()));
}

size_t column(const Rows& t, const std::string& name, const std::string& path) {
  const auto it = std::find(t[0].begin(), t[0].end(), name);
  if (it == t[0].end()) throw Error(fmt::format("{} line 1: missing column {}", path, name));
  return size_t(it - t[0].begin());
}

std::vector<std::string> column_values(const Rows& t, const std::string& name,
                                       const std::string& path) {
  const size_t c = column(t, name, path);
  std::vector<std::string> v;
  for (size_t r = 1; r < t.size(); ++r) v.push_back(t[r].at(c));
  return v;
}

const Rows& table_of(const ExperimentPart& p, const std::string& name) {
  const auto& names = combined_tables();
  const size_t i = size_t(std::find(names.begin(), names.end(), name) - names.begin());
  return p.tables.at(i);
}
const Rows& settings_table(const ExperimentPart& p) { return p.tables.back(); }

std::string path_in(const ExperimentPart& p, const std::string& name) {
  return (fs::path(p.dir) / name).string();
}

// The distinct (level, samples, seed) of a table's rows.
std::set<std::vector<std::string>> bootstrap_options(const ExperimentPart& p,
                                                     const std::string& name) {
  const Rows& t = table_of(p, name);
  std::vector<size_t> cols;
  for (const char* c : {"level", "bootstrap_samples", "bootstrap_seed"})
    cols.push_back(column(t, c, path_in(p, name)));
  std::set<std::vector<std::string>> options;
  for (size_t r = 1; r < t.size(); ++r) {
    std::vector<std::string> o;
    for (size_t c : cols) o.push_back(t[r].at(c));
    options.insert(o);
  }
  return options;
}

// (episode, seed) of each evaluation episode of the part's first setting and trial.
Rows evaluation_episodes(const ExperimentPart& p) {
  const Rows& t = table_of(p, "eval.csv");
  const std::string path = path_in(p, "eval.csv");
  const size_t s = column(t, "scenario", path), e = column(t, "episode", path),
               k = column(t, "seed", path);
  Rows episodes;
  for (size_t r = 1; r < t.size(); ++r)
    if (t[r].at(s) == t[1].at(s)) episodes.push_back({t[r].at(e), t[r].at(k)});
  return episodes;
}

template <class Key>
void require_same(const std::vector<ExperimentPart>& parts, const std::string& what, Key key) {
  const auto first = key(parts[0]);
  for (size_t i = 1; i < parts.size(); ++i)
    if (key(parts[i]) != first)
      throw Error(fmt::format("{} and {} differ in {}: they are not parts of one experiment",
                              parts[i].dir, parts[0].dir, what));
}

std::vector<std::pair<std::string, std::string>> settings_of(const ExperimentPart& p) {
  std::vector<std::pair<std::string, std::string>> s;
  const Rows& t = settings_table(p);
  for (size_t r = 1; r < t.size(); ++r) s.emplace_back(t[r].at(0), t[r].at(1));
  return s;
}

// The statistics' thresholds, from trials.csv's steps_to_<t> columns.
std::vector<double> thresholds_of(const ExperimentPart& p) {
  std::vector<double> t;
  for (const auto& c : table_of(p, "trials.csv")[0]) {
    if (!c.starts_with("steps_to_")) continue;
    char* end = nullptr;
    t.push_back(std::strtod(c.c_str() + 9, &end));
    if (*end || c.size() == 9)
      throw Error(
          fmt::format("{} line 1: column {} names no threshold", path_in(p, "trials.csv"), c));
  }
  return t;
}

// The experiment's `statistics:` as its tables record them.
StatsOptions stats_of(const ExperimentPart& p) {
  StatsOptions o;
  o.thresholds = thresholds_of(p);
  const CsvTable arms(path_in(p, "arms.csv"));
  if (arms.size() < 2) throw Error(path_in(p, "arms.csv") + " line 2: no arm");
  o.bootstrap.level = arms.number(1, arms.column("level", "the confidence level"));
  o.bootstrap.samples = int(arms.integer(1, arms.column("bootstrap_samples", "the resamples")));
  o.bootstrap.seed = uint64_t(arms.integer(1, arms.column("bootstrap_seed", "the seed")));
  return o;
}

// A trial of the combined experiment: which part holds it, and its row in that part's
// trials.csv.
struct PartTrial {
  size_t part = 0, row = 0;
};

// The whole experiment's trial order: arms in the order they first appear, and an arm's trials
// part after part (its seeds, when parts hold seeds of one arm), each part's in its order.
std::vector<PartTrial> whole_order(const std::vector<ExperimentPart>& parts) {
  std::vector<std::string> arms;
  for (const auto& p : parts)
    for (const auto& a : p.arms)
      if (std::find(arms.begin(), arms.end(), a) == arms.end()) arms.push_back(a);
  std::vector<PartTrial> order;
  for (const auto& arm : arms)
    for (size_t i = 0; i < parts.size(); ++i) {
      const Rows& t = table_of(parts[i], "trials.csv");
      const size_t c = column(t, "arm", path_in(parts[i], "trials.csv"));
      for (size_t r = 1; r < t.size(); ++r)
        if (t[r].at(c) == arm) order.push_back({i, r});
    }
  return order;
}

// The rows of eval.csv or summary.csv in the whole's order: setting-major, then trial by
// trial (a row's scenario is "<map>_<target>_<trial>").
Rows rows_in_order(const std::vector<ExperimentPart>& parts, const std::string& name,
                   const std::vector<PartTrial>& order) {
  const auto settings = settings_of(parts[0]);
  Rows out = {table_of(parts[0], name)[0]};
  const size_t scenario = column(out, "scenario", path_in(parts[0], name));
  size_t rows = 0;
  for (const auto& p : parts) rows += table_of(p, name).size() - 1;
  for (const auto& [map, target] : settings)
    for (const auto& t : order) {
      const ExperimentPart& p = parts[t.part];
      const std::string label = fmt::format("{}_{}_{}", map, target, p.trials[t.row - 1]);
      const Rows& rows_of_part = table_of(p, name);
      for (size_t r = 1; r < rows_of_part.size(); ++r)
        if (rows_of_part[r].at(scenario) == label) out.push_back(rows_of_part[r]);
    }
  if (out.size() != rows + 1)
    throw Error(
        fmt::format("{}: {} of its rows are no setting of table.csv and trial of "
                    "trials.csv",
                    name, rows + 1 - out.size()));
  return out;
}

// A resolved YAML file without the keys that differ between seeds of one arm or between
// directories (`drop`: dotted paths); "" for a missing file.
std::string resolved_without(const fs::path& file, const std::vector<std::string>& drop) {
  if (!fs::is_regular_file(file)) return "";
  YAML::Node n;
  try {
    n = YAML::LoadFile(file.string());
  } catch (const YAML::Exception& e) {
    throw Error(fmt::format("{}: {}", file.string(), e.what()));
  }
  for (const auto& path : drop) {
    const size_t dot = path.find('.');
    if (dot == std::string::npos)
      n.remove(path);
    else if (YAML::Node block = n[path.substr(0, dot)]; block.IsMap())
      block.remove(path.substr(dot + 1));
  }
  YAML::Emitter y;
  y << n;
  return y.c_str();
}

// What must agree between the parts that hold seeds of one arm: the training config resolved
// (the learner's seed aside, and where its scenario files were and which build trained it:
// parts come from other checkouts and machines, figure 4's from two commits) and every
// evaluation setting of its trials resolved (the checkpoints, which live in each part,
// aside). Returns (what, text) pairs.
std::vector<std::pair<std::string, std::string>> arm_spec(const ExperimentPart& p,
                                                          const std::string& arm) {
  const Rows& t = table_of(p, "trials.csv");
  const size_t a = column(t, "arm", path_in(p, "trials.csv"));
  size_t r = 1;
  while (t[r].at(a) != arm) ++r;
  const std::string& trial = p.trials[r - 1];
  std::vector<std::pair<std::string, std::string>> spec = {
      {"its resolved training config (" + trial + "/resolved.yaml)",
       resolved_without(
           fs::path(p.dir) / trial / "resolved.yaml",
           {"learner.seed", "scenario_source", "validation.scenario_source", "build"})}};
  for (const auto& [map, target] : settings_of(p)) {
    std::string file = fmt::format("resolved-{}_{}_{}.yaml", map, target, trial);
    std::replace(file.begin(), file.end(), '/', '_');  // as the experiment names it
    spec.push_back(
        {fmt::format("its evaluation setting {}/{} ({})", map, target, file),
         resolved_without(fs::path(p.dir) / file, {"tracker.checkpoint", "target.checkpoint"})});
  }
  return spec;
}

// Parts may hold seeds of one arm (figure 4's seeds trained apart): then no seed may be in
// two of them, and the arm must be trained and evaluated alike in each.
void check_split_arms(const std::vector<ExperimentPart>& parts) {
  for (size_t i = 0; i < parts.size(); ++i)
    for (size_t j = i + 1; j < parts.size(); ++j)
      for (const auto& arm : parts[i].arms) {
        if (std::find(parts[j].arms.begin(), parts[j].arms.end(), arm) == parts[j].arms.end())
          continue;
        const Rows& ti = table_of(parts[i], "trials.csv");
        const size_t a = column(ti, "arm", path_in(parts[i], "trials.csv")),
                     s = column(ti, "seed", path_in(parts[i], "trials.csv"));
        for (size_t r = 1; r < ti.size(); ++r) {
          if (ti[r].at(a) != arm) continue;
          const auto& other = parts[j].trials;
          if (std::find(other.begin(), other.end(), parts[i].trials[r - 1]) == other.end())
            continue;
          throw Error(fmt::format(
              "arm {} has {} in both {} and {}: parts may share an arm only with other seeds", arm,
              ti[r].at(s).empty() ? "its one trial" : "seed " + ti[r].at(s), parts[i].dir,
              parts[j].dir));
        }
        const auto a_spec = arm_spec(parts[i], arm), b_spec = arm_spec(parts[j], arm);
        for (size_t k = 0; k < a_spec.size(); ++k)
          if (a_spec[k].second != b_spec[k].second)
            throw Error(
                fmt::format("arm {} differs between {} and {} in {}: they are not seeds of one arm",
                            arm, parts[i].dir, parts[j].dir, a_spec[k].first));
      }
}

std::string absolute_dir(const std::string& dir) {
  std::string s = fs::absolute(dir).lexically_normal().string();
  while (s.size() > 1 && s.back() == '/') s.pop_back();
  return s;
}

}  // namespace

const std::vector<std::string>& combined_tables() {
  static const std::vector<std::string> names = {"trials.csv",     "arms.csv",    "paired.csv",
                                                 "evaluation.csv", "summary.csv", "eval.csv"};
  return names;
}

ExperimentPart read_part(const std::string& dir) {
  const fs::path d(dir);
  if (!fs::is_regular_file(d / "trials.csv") || !fs::is_regular_file(d / "arms.csv"))
    throw Error(dir +
                ": not an experiment directory (no trials.csv and arms.csv; is its evaluation "
                "finished?)");
  ExperimentPart p{dir, {}, {}, {}};
  for (const auto& name : combined_tables()) p.tables.push_back(read_table((d / name).string()));
  p.tables.push_back(read_table((d / "table.csv").string()));
  const Rows& trials = p.tables[0];
  p.trials = column_values(trials, "trial", (d / "trials.csv").string());
  for (const auto& arm : column_values(trials, "arm", (d / "trials.csv").string()))
    if (std::find(p.arms.begin(), p.arms.end(), arm) == p.arms.end()) p.arms.push_back(arm);
  return p;
}

void check_parts(const std::vector<ExperimentPart>& parts) {
  if (parts.empty()) throw Error("no parts to combine");
  for (const auto& name : combined_tables())
    require_same(parts, "the columns of " + name,
                 [&](const ExperimentPart& p) { return table_of(p, name)[0]; });
  require_same(parts, "the evaluation settings (table.csv's map and target)", settings_of);
  for (const char* name : {"arms.csv", "evaluation.csv"})
    require_same(parts, fmt::format("the bootstrap options of {}", name),
                 [&](const ExperimentPart& p) { return bootstrap_options(p, name); });
  require_same(parts, "the evaluation episodes and their seeds (eval.csv)", evaluation_episodes);
  check_split_arms(parts);
}

std::vector<std::string> combine_experiments(const std::string& out,
                                             const std::vector<std::string>& part_dirs) {
  std::vector<ExperimentPart> parts;
  for (const auto& d : part_dirs) parts.push_back(read_part(d));
  check_parts(parts);
  const fs::path o(out);
  if (fs::exists(o / "trials.csv"))
    throw Error(out + " already holds an experiment (trials.csv); choose a new directory");
  make_dirs(out);
  const std::vector<PartTrial> order = whole_order(parts);
  for (const auto& p : parts) {
    std::vector<std::string> resolved;
    for (const auto& e : fs::directory_iterator(p.dir)) {
      const std::string f = e.path().filename().string();
      if (f.starts_with("resolved-") && f.ends_with(".yaml")) resolved.push_back(f);
    }
    std::sort(resolved.begin(), resolved.end());
    for (const auto& f : resolved) copy_into(fs::path(p.dir) / f, o / f);
  }
  // The whole's trials, their metrics.csv copied into OUT: the tables are computed again from
  // them and from the test episodes, as one run with every trial writes them.
  std::vector<Trial> trials;
  Rows origin = {{"trial", "part"}};
  for (const auto& [i, r] : order) {
    const ExperimentPart& p = parts[i];
    const Rows& t = table_of(p, "trials.csv");
    const std::string path = path_in(p, "trials.csv");
    Trial trial{.name = t[r].at(column(t, "trial", path)),
                .arm = t[r].at(column(t, "arm", path)),
                .run = t[r].at(column(t, "run", path))};
    if (const std::string& seed = t[r].at(column(t, "seed", path)); !seed.empty())
      trial.seed = std::stoull(seed);
    trial.dir = (o / trial.name).string();
    make_dirs(trial.dir);
    for (const auto& f : kTrialFiles)
      if (fs::is_regular_file(fs::path(p.dir) / trial.name / f))
        copy_into(fs::path(p.dir) / trial.name / f, fs::path(trial.dir) / f);
    origin.push_back({trial.name, absolute_dir(p.dir)});
    trials.push_back(std::move(trial));
  }
  std::vector<std::string> written;
  auto write = [&](const std::string& name, const Rows& rows) {
    write_table((o / name).string(), rows);
    written.push_back((o / name).string());
  };
  write("eval.csv", rows_in_order(parts, "eval.csv", order));
  write("summary.csv", rows_in_order(parts, "summary.csv", order));
  write("parts.csv", origin);

  std::vector<SettingLabel> labels;
  for (const auto& [map, target] : settings_of(parts[0])) labels.push_back({map, target});
  const std::vector<SettingResult> results = read_eval_results((o / "eval.csv").string());
  if (results.size() != labels.size() * trials.size())
    throw Error(
        fmt::format("{}: {} results, expected one per setting and trial ({} x {}); "
                    "a setting with several map kinds cannot be combined",
                    (o / "eval.csv").string(), results.size(), labels.size(), trials.size()));
  std::vector<std::vector<SettingResult>> by_setting(labels.size());
  for (size_t s = 0; s < labels.size(); ++s)
    by_setting[s].assign(results.begin() + long(s * trials.size()),
                         results.begin() + long((s + 1) * trials.size()));
  std::ostream discard(nullptr);  // the tables are the result; the CLI prints their paths
  write_sweep_report(trials, labels, by_setting, stats_of(parts[0]), out, discard);
  for (const char* name : {"table.csv", "trials.csv", "arms.csv", "paired.csv", "curves.csv",
                           "evaluation.csv", "evaluation_paired.csv"})
    written.push_back((o / name).string());
  return written;
}

}  // namespace advat::lab

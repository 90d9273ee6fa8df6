#include "advat/lab/combine.h"

#include <fmt/format.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <tuple>

#include "advat/csv.h"
#include "advat/error.h"
#include "advat/evaluate.h"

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
  std::ofstream f(path, std::ios::binary);
  if (!(f << text)) throw Error(path + ": cannot write");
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

// The parts' rows of a table in the whole experiment's order: setting-major where the table
// has a row per setting (evaluation.csv, summary.csv, eval.csv), then part by part.
Rows stacked(const std::vector<ExperimentPart>& parts, const std::string& name) {
  const auto settings = settings_of(parts[0]);
  const auto& header = table_of(parts[0], name)[0];
  auto has = [&](const char* c) {
    return std::find(header.begin(), header.end(), c) != header.end();
  };
  auto setting_of = [&](const ExperimentPart& p, const std::vector<std::string>& row) -> size_t {
    if (has("map") && has("target")) {
      const std::pair<std::string, std::string> s = {row.at(column({header}, "map", name)),
                                                     row.at(column({header}, "target", name))};
      const auto it = std::find(settings.begin(), settings.end(), s);
      if (it == settings.end())
        throw Error(fmt::format("{}: setting {}/{} is no setting of table.csv", path_in(p, name),
                                s.first, s.second));
      return size_t(it - settings.begin());
    }
    if (has("scenario")) {  // "<map>_<target>_<trial>"
      const std::string& label = row.at(column({header}, "scenario", name));
      for (size_t k = 0; k < settings.size(); ++k)
        for (const auto& trial : p.trials)
          if (label == fmt::format("{}_{}_{}", settings[k].first, settings[k].second, trial))
            return k;
      throw Error(
          fmt::format("{}/{}: scenario {} is no setting of table.csv and trial of "
                      "trials.csv",
                      p.dir, name, label));
    }
    return 0;
  };
  std::vector<std::tuple<size_t, size_t, size_t>> order;  // setting, part, row
  for (size_t i = 0; i < parts.size(); ++i) {
    const Rows& t = table_of(parts[i], name);
    for (size_t j = 1; j < t.size(); ++j) order.emplace_back(setting_of(parts[i], t[j]), i, j);
  }
  std::sort(order.begin(), order.end());
  Rows out = {header};
  for (const auto& [s, i, j] : order) out.push_back(table_of(parts[i], name)[j]);
  return out;
}

// table.csv: map, target, then every part's AR columns, then every part's EL columns.
Rows table_side_by_side(const std::vector<ExperimentPart>& parts) {
  auto columns = [](const ExperimentPart& p, const std::string& prefix) {
    std::vector<size_t> c;
    const auto& h = settings_table(p)[0];
    for (size_t i = 0; i < h.size(); ++i)
      if (h[i].starts_with(prefix)) c.push_back(i);
    return c;
  };
  const Rows& first = settings_table(parts[0]);
  Rows out(first.size());
  for (size_t r = 0; r < first.size(); ++r) {
    out[r] = {first[r].at(0), first[r].at(1)};
    for (const char* prefix : {"ar_", "el_"})
      for (const auto& p : parts)
        for (size_t c : columns(p, prefix)) out[r].push_back(settings_table(p).at(r).at(c));
  }
  return out;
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
  std::vector<std::pair<std::string, std::string>> seen;  // arm, part
  for (const auto& p : parts)
    for (const auto& arm : p.arms) {
      for (const auto& [a, dir] : seen)
        if (a == arm)
          throw Error(fmt::format("arm {} is in both {} and {}: train each arm in one part", arm,
                                  dir, p.dir));
      seen.emplace_back(arm, p.dir);
    }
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
  std::vector<std::string> written;
  auto write = [&](const std::string& name, const Rows& rows) {
    write_table((o / name).string(), rows);
    written.push_back((o / name).string());
  };
  for (const auto& name : combined_tables()) write(name, stacked(parts, name));
  write("table.csv", table_side_by_side(parts));
  // The learning-curve bands are per arm, and every arm lives in one part: the parts' rows
  // stacked are the whole's. Experiments from before curves.csv combine without it.
  if (std::all_of(parts.begin(), parts.end(), [](const ExperimentPart& p) {
        return fs::is_regular_file(fs::path(p.dir) / "curves.csv");
      })) {
    Rows curves;
    for (const auto& p : parts) {
      const Rows t = read_table(path_in(p, "curves.csv"));
      if (curves.empty()) curves.push_back(t.at(0));
      if (t.at(0) != curves[0])
        throw Error(path_in(p, "curves.csv") + ": its columns differ from " +
                    path_in(parts[0], "curves.csv") + "'s");
      curves.insert(curves.end(), t.begin() + 1, t.end());
    }
    write("curves.csv", curves);
  }
  Rows origin = {{"trial", "part"}};
  for (const auto& p : parts)
    for (const auto& t : p.trials) origin.push_back({t, absolute_dir(p.dir)});
  write("parts.csv", origin);
  for (const auto& p : parts) {
    for (const auto& t : p.trials) {
      fs::create_directories(o / t);
      for (const auto& f : kTrialFiles)
        if (fs::is_regular_file(fs::path(p.dir) / t / f))
          fs::copy_file(fs::path(p.dir) / t / f, o / t / f, fs::copy_options::overwrite_existing);
    }
    std::vector<std::string> resolved;
    for (const auto& e : fs::directory_iterator(p.dir)) {
      const std::string f = e.path().filename().string();
      if (f.starts_with("resolved-") && f.ends_with(".yaml")) resolved.push_back(f);
    }
    std::sort(resolved.begin(), resolved.end());
    for (const auto& f : resolved)
      fs::copy_file(fs::path(p.dir) / f, o / f, fs::copy_options::overwrite_existing);
  }
  return written;
}

}  // namespace advat::lab

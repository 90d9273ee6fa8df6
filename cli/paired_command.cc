// `advat paired DIR`: the test episodes of an experiment's arms compared pairwise, from the
// directory's CSV files alone, so it works on a directory that combine_experiments.py put
// together from parts trained on different machines.
#include <fmt/format.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <map>

#include "advat/csv.h"
#include "advat/error.h"
#include "commands.h"
#include "sweep_report.h"

namespace advat::cli {
namespace fs = std::filesystem;
namespace {

// A CSV file read whole, its columns found by name.
struct Table {
  std::string path;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;

  explicit Table(std::string p) : path(std::move(p)) {
    if (!fs::exists(path))
      throw Error(path + ": no such file (is this a finished experiment directory?)");
    auto all = read_csv(path);
    if (all.empty()) throw Error(path + " line 1: empty file, expected a header line");
    header = all.front();
    rows.assign(all.begin() + 1, all.end());
  }
  size_t column(const std::string& name) const {
    const auto it = std::find(header.begin(), header.end(), name);
    if (it == header.end()) throw Error(fmt::format("{} line 1: missing column {}", path, name));
    return size_t(it - header.begin());
  }
  double number(size_t row, size_t col) const {
    const std::string& text = rows[row].at(col);
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (text.empty() || *end)
      throw Error(fmt::format("{} line {}: column {} is '{}', not a number", path, row + 2,
                              header[col], text));
    return v;
  }
};

}  // namespace

int run_paired(const std::string& dir) {
  const fs::path d(dir);
  const Table trials((d / "trials.csv").string()), table((d / "table.csv").string()),
      evaluation((d / "evaluation.csv").string()), eval((d / "eval.csv").string());

  // Arms in trial order; only arms of one trial are compared episode by episode.
  std::vector<std::string> arms;
  std::map<std::string, std::vector<std::string>> members;
  const size_t trial_col = trials.column("trial"), arm_col = trials.column("arm");
  for (const auto& r : trials.rows) {
    if (!members.count(r.at(arm_col))) arms.push_back(r.at(arm_col));
    members[r.at(arm_col)].push_back(r.at(trial_col));
  }
  std::vector<SettingLabel> settings;
  const size_t map_col = table.column("map"), target_col = table.column("target");
  for (const auto& r : table.rows) settings.push_back({r.at(map_col), r.at(target_col)});

  if (evaluation.rows.empty()) throw Error(evaluation.path + ": no rows");
  BootstrapOptions bo;
  bo.level = evaluation.number(0, evaluation.column("level"));
  bo.samples = int(evaluation.number(0, evaluation.column("bootstrap_samples")));
  bo.seed = uint64_t(evaluation.number(0, evaluation.column("bootstrap_seed")));

  // eval.csv labels a row "<map>_<target>_<trial>"; episodes are put in episode order, each
  // with the evaluation seed it was played from.
  std::map<std::string, std::map<long, std::pair<double, double>>> episodes;
  std::map<std::string, std::map<long, std::string>> seeds;
  const size_t sc = eval.column("scenario"), ep = eval.column("episode"), ar = eval.column("ar"),
               el = eval.column("el"), seed = eval.column("seed");
  for (size_t i = 0; i < eval.rows.size(); ++i) {
    const std::string& label = eval.rows[i].at(sc);
    const long index = long(eval.number(i, ep));
    episodes[label][index] = {eval.number(i, ar), eval.number(i, el)};
    seeds[label][index] = eval.rows[i].at(seed);
  }
  std::vector<ArmEpisodes> single;
  // The first arm's episodes of every setting: every other arm must have played the same.
  std::vector<std::map<long, std::string>> reference(settings.size());
  for (const auto& arm : arms) {
    if (members[arm].size() != 1) continue;
    ArmEpisodes e{arm, std::vector<std::vector<double>>(settings.size()),
                  std::vector<std::vector<double>>(settings.size())};
    for (size_t s = 0; s < settings.size(); ++s) {
      const std::string label =
          fmt::format("{}_{}_{}", settings[s].map, settings[s].target, members[arm][0]);
      const auto it = episodes.find(label);
      if (it == episodes.end())
        throw Error(fmt::format("{}: no episodes of scenario {} (arm {} in setting {}/{})",
                                eval.path, label, arm, settings[s].map, settings[s].target));
      for (const auto& [index, v] : it->second) {
        e.ar[s].push_back(v.first);
        e.el[s].push_back(v.second);
      }
      if (single.empty()) reference[s] = seeds[label];
      if (seeds[label] != reference[s])
        throw Error(fmt::format(
            "{}: scenario {} played other episodes (indices or seeds) than arm {} in setting "
            "{}/{}; paired episodes need the same episodes",
            eval.path, label, single.front().arm, settings[s].map, settings[s].target));
    }
    single.push_back(std::move(e));
  }
  if (single.size() < 2)
    throw Error(
        fmt::format("{}: fewer than 2 arms of one trial each to compare by episodes "
                    "(arms with seeds are compared over seeds in paired.csv)",
                    trials.path));
  const std::string out = (d / "evaluation_paired.csv").string();
  write_evaluation_paired(single, settings, bo, out);
  fmt::print("\nresults: {}\n", out);
  return 0;
}

}  // namespace advat::cli

#include "advat/lab/paired.h"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <filesystem>
#include <map>

#include "advat/csv.h"
#include "advat/error.h"
#include "advat/lab/report.h"

namespace advat::lab {
namespace fs = std::filesystem;

std::string write_paired(const std::string& dir, std::ostream& log) {
  const fs::path d(dir);
  if (!fs::exists(d / "trials.csv"))
    throw Error((d / "trials.csv").string() +
                ": no such file (is this a finished experiment directory?)");
  const CsvTable trials((d / "trials.csv").string()), table((d / "table.csv").string()),
      evaluation((d / "evaluation.csv").string()), eval((d / "eval.csv").string());

  // Arms in trial order; only arms of one trial are compared episode by episode.
  std::vector<std::string> arms;
  std::map<std::string, std::vector<std::string>> members;
  const size_t trial_col = trials.column("trial", "the trial"),
               arm_col = trials.column("arm", "the trial's arm");
  for (size_t r = 1; r < trials.size(); ++r) {
    const std::string& arm = trials.field(r, arm_col);
    if (!members.count(arm)) arms.push_back(arm);
    members[arm].push_back(trials.field(r, trial_col));
  }
  std::vector<SettingLabel> settings;
  const size_t map_col = table.column("map", "the setting"),
               target_col = table.column("target", "the setting");
  for (size_t r = 1; r < table.size(); ++r)
    settings.push_back({table.field(r, map_col), table.field(r, target_col)});

  if (evaluation.size() < 2) throw Error(evaluation.path() + ": no data rows");
  const std::string options = "the experiment's bootstrap options";
  BootstrapOptions bo;
  bo.level = evaluation.number(1, evaluation.column("level", options));
  bo.samples = int(evaluation.integer(1, evaluation.column("bootstrap_samples", options)));
  bo.seed = uint64_t(evaluation.integer(1, evaluation.column("bootstrap_seed", options)));

  // eval.csv labels a row "<map>_<target>_<trial>"; episodes are put in episode order, each
  // with the evaluation seed it was played from.
  std::map<std::string, std::map<long long, std::pair<double, double>>> episodes;
  std::map<std::string, std::map<long long, std::string>> seeds;
  const std::string per_episode = "the per-episode results";
  const size_t sc = eval.column("scenario", per_episode), ep = eval.column("episode", per_episode),
               ar = eval.column("ar", per_episode), el = eval.column("el", per_episode),
               seed = eval.column("seed", per_episode);
  for (size_t r = 1; r < eval.size(); ++r) {
    const std::string& label = eval.field(r, sc);
    const long long index = eval.integer(r, ep);
    episodes[label][index] = {eval.number(r, ar), eval.number(r, el)};
    seeds[label][index] = eval.field(r, seed);
  }

  std::vector<ArmEpisodes> single;
  // The first arm's episodes of every setting: every other arm must have played the same.
  std::vector<std::map<long long, std::string>> reference(settings.size());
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
                                eval.path(), label, arm, settings[s].map, settings[s].target));
      for (const auto& [index, v] : it->second) {
        e.ar[s].push_back(v.first);
        e.el[s].push_back(v.second);
      }
      if (single.empty()) reference[s] = seeds[label];
      if (seeds[label] != reference[s])
        throw Error(fmt::format(
            "{}: scenario {} played other episodes (indices or seeds) than arm {} in setting "
            "{}/{}; paired episodes need the same episodes",
            eval.path(), label, single.front().arm, settings[s].map, settings[s].target));
    }
    single.push_back(std::move(e));
  }
  if (single.size() < 2)
    throw Error(
        fmt::format("{}: fewer than 2 arms of one trial each to compare by episodes "
                    "(arms with seeds are compared over seeds in paired.csv)",
                    trials.path()));
  const std::string out = (d / "evaluation_paired.csv").string();
  write_evaluation_paired(single, settings, bo, out, log);
  return out;
}

}  // namespace advat::lab

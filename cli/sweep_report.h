// The tables of a finished sweep: per-trial statistics (trials.csv), per-arm means with
// bootstrap intervals over seeds (arms.csv), paired differences between arms on the same
// seeds (paired.csv), Table 1 as mean and interval (evaluation.csv: over seeds, or over the
// episodes of an arm's one trial), and a printed reading of which differences are resolved.
#pragma once

#include <string>
#include <vector>

#include "advat/config.h"
#include "advat/evaluate.h"
#include "advat/stats.h"
#include "sweep.h"

namespace advat::cli {

// The experiment's `statistics:` block.
struct StatsOptions {
  BootstrapOptions bootstrap;
  std::vector<double> thresholds = {250, 300};  // validation AR levels for steps_to_<t>
};
StatsOptions parse_statistics(const ConfigDoc& doc, const YAML::Node& root);

// An evaluation setting of the experiment, as Table 1 labels it.
struct SettingLabel {
  std::string map, target;
};

// Writes table.csv (pooled over each arm's trials), trials.csv, arms.csv, paired.csv and
// evaluation.csv (Table 1 with intervals) into out_dir and prints Table 1 and the summary.
// results[s][t]: setting s, trial t.
void write_sweep_report(const std::vector<Trial>& trials, const std::vector<SettingLabel>& settings,
                        const std::vector<std::vector<SettingResult>>& results,
                        const StatsOptions& stats, const std::string& out_dir);

// Draws out_dir/learning_curves.png and out_dir/experiment.ipynb with the Python exporter;
// says so (and how to retry) when it cannot, since the tables are already written.
void draw_sweep_plots(const std::string& out_dir);
// The same for any directory the exporter knows: `what` names the plot in the message.
void draw_exported_plots(const std::string& dir, const std::string& png,
                         const std::string& notebook, const std::string& what);

}  // namespace advat::cli

// The tables of a finished sweep: per-trial statistics (trials.csv), per-arm means with
// bootstrap intervals over seeds (arms.csv), paired differences between arms on the same
// seeds (paired.csv), Table 1 as mean and interval (evaluation.csv: over seeds, or over the
// episodes of an arm's one trial), and a printed reading of which differences are resolved.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "advat/config.h"
#include "advat/evaluate.h"
#include "advat/lab/stats.h"
#include "advat/lab/trials.h"

namespace advat::lab {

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

// Writes table.csv (pooled over each arm's trials), trials.csv, arms.csv, paired.csv,
// curves.csv, evaluation.csv (Table 1 with intervals) and evaluation_paired.csv into out_dir
// and prints Table 1 and the summary on `out`. results[s][t]: setting s, trial t.
void write_sweep_report(const std::vector<Trial>& trials, const std::vector<SettingLabel>& settings,
                        const std::vector<std::vector<SettingResult>>& results,
                        const StatsOptions& stats, const std::string& out_dir, std::ostream& out);

// Writes curves.csv, the mean validation curve of every arm for the plots: one row per arm
// and per global_updates value that every trial of the arm has (arm order, then update
// order), with env_steps and val_ar_mean the means over the arm's trials and the same
// percentile bootstrap interval over trials as arms.csv (NaN with fewer than 2 trials).
// curves[t]: trial t's validation curve.
void write_learning_curves(const std::vector<Trial>& trials,
                           const std::vector<std::vector<CurvePoint>>& curves,
                           const BootstrapOptions& bootstrap, const std::string& path);

// One arm's test episodes, [setting][episode] in episode order: AR and EL.
struct ArmEpisodes {
  std::string arm;
  std::vector<std::vector<double>> ar, el;
};

// Writes evaluation_paired.csv: for every setting, pair of arms (a before b) and metric, the
// mean over episodes of a_i - b_i with its bootstrap interval (episodes resampled). Episode i
// of a setting plays the same seed for every tracker, so the same map and starts: pairing
// removes that shared luck from the comparison. Prints the AR differences on `out`, resolved
// first.
void write_evaluation_paired(const std::vector<ArmEpisodes>& arms,
                             const std::vector<SettingLabel>& settings,
                             const BootstrapOptions& bootstrap, const std::string& path,
                             std::ostream& out);

}  // namespace advat::lab

// `advat combine OUT PART...`: the parts of one experiment, each trained and evaluated on its
// own with `advat experiment CONFIG --only RUN[,RUN...]` or with some of its seeds
// (`seeds=[2,3]`), on machines that may share no file system, put into one experiment
// directory with the tables of the whole.
//
// Every part must come from the same experiment config: the same evaluation settings, the
// same evaluation episodes and seeds, the same bootstrap options and thresholds. An arm may
// be in several parts when their seeds are disjoint and the arm's resolved training config
// (its seed aside) and resolved evaluation settings (its checkpoints aside) agree. The tables
// are computed again (write_sweep_report) from every trial's metrics.csv and test episodes
// (eval.csv), as one run with every trial writes them: the arms in the order they first
// appear in the parts, an arm's trials part after part. Each trial's metrics.csv,
// command.yaml, resolved.yaml and train.log are copied (not the checkpoints), with the
// top-level resolved-*.yaml files, and OUT gets parts.csv (which trial came from which part).
#pragma once

#include <string>
#include <vector>

namespace advat::lab {

// The tables every part must have, with the same columns.
const std::vector<std::string>& combined_tables();

// One part as read from its directory: every table's rows, fields as written.
struct ExperimentPart {
  std::string dir;
  std::vector<std::vector<std::vector<std::string>>> tables;  // combined_tables(), then table.csv
  std::vector<std::string> trials, arms;                      // trials.csv order; arms once
};
// Throws advat::Error when `dir` is no finished experiment directory or a table is unreadable.
ExperimentPart read_part(const std::string& dir);

// Throws advat::Error naming the two parts when they are not parts of one experiment, or an
// arm in two of them with a seed in both or trained or evaluated differently.
void check_parts(const std::vector<ExperimentPart>& parts);

// Writes the combined experiment into `out`, which must not hold one yet (no trials.csv).
// Returns the paths of the tables written.
std::vector<std::string> combine_experiments(const std::string& out,
                                             const std::vector<std::string>& part_dirs);

}  // namespace advat::lab

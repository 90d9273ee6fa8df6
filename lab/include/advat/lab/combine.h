// `advat combine OUT PART...`: the parts of one experiment, each trained and evaluated on its
// own with `advat experiment CONFIG --only RUN[,RUN...]` (on machines that may share no file
// system), put into one experiment directory with the tables of the whole.
//
// Every part must come from the same experiment config: the same evaluation settings, the
// same evaluation episodes and seeds, the same bootstrap options, and no arm in two parts (an
// arm's interval over seeds needs all its trials in one part). The tables hold the parts'
// rows in the whole experiment's order (setting by setting, and within a setting the parts in
// the order given; table.csv's columns side by side); paired.csv compares arms only within a
// part. Each trial's metrics.csv, command.yaml, resolved.yaml and train.log are copied (not
// the checkpoints), with the top-level resolved-*.yaml files, and OUT gets parts.csv (which
// trial came from which part). `advat paired OUT` then compares the arms of one trial each
// on the same test episodes, across parts too.
#pragma once

#include <string>
#include <vector>

namespace advat::lab {

// The tables stacked part after part (setting-major where a table has a row per setting).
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
// arm that is in two parts.
void check_parts(const std::vector<ExperimentPart>& parts);

// Writes the combined experiment into `out`, which must not hold one yet (no trials.csv).
// Returns the paths of the tables written.
std::vector<std::string> combine_experiments(const std::string& out,
                                             const std::vector<std::string>& part_dirs);

}  // namespace advat::lab

// One training run as `advat train` makes it: the training config with its overrides, the
// learner the registry names, checkpoints and metrics.csv in the run directory, command.yaml
// so that --resume repeats it exactly, then the config's test phase for the best checkpoint
// (the tracker, or the target when it learned against a frozen tracker).
#pragma once

#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include "advat/learner.h"

namespace advat::lab {

struct TrainOptions {
  std::string config;                  // the training config ("" with resume: command.yaml's)
  std::vector<std::string> overrides;  // key.path=value, after the config's (and resume's)
  bool more_configs = false;           // more than one config was given: refused
  std::string out = "runs/train";
  std::string resume;  // a run directory to continue
  bool overwrite = false;
  std::vector<std::string> plugins;  // --plugin libraries, recorded for --resume
  int workers = 0;                   // > 0: overrides learner.workers
  int64_t budget = 0;                // > 0: overrides learner.global_updates
};
// Trains without the test phase; returns the resolved run (out_dir filled in). A resumed run
// of another build is reported on `warnings`.
TrainRun train_only(TrainOptions o, std::ostream& log, std::ostream& warnings);
// Trains, then plays the test phase into OUT/test (eval.csv, summary.csv).
void train(const TrainOptions& o, std::ostream& log, std::ostream& warnings);

}  // namespace advat::lab

// `advat tune`: an NLopt search (tune.h) over named training-config fields; every point is a
// small sweep (R seeds) trained by the experiment machinery, scored by a trials.csv statistic.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "advat/lab/runner.h"

namespace advat::lab {

struct TuneSearchOptions {
  std::string config;                  // a tune config
  std::vector<std::string> overrides;  // key.path=value, applied to it
  std::string out = "runs/tune";
  PoolOptions pool;  // the trials of a point
};
// Every check run_tune makes before its search starts, with the same errors: the config and
// o.overrides read, `run:`, `seeds:`, `fields:` (bounds, log scale, start) and the top-level
// keys, and the command line's training keys (some run must accept each; said on `log` when
// only some do). Creates and writes nothing. A point's field values are checked against the
// training config when the search reaches that point, as in run_tune. Throws advat::Error.
void check_tune_config(const TuneSearchOptions& o, std::ostream& log);
// Searches, writing o.out/trials.csv (one row per point) and o.out/points/; prints on `log`.
// Throws TrainingStopped after a clean stop (points kept, resumable), advat::Error otherwise.
void run_tune(const TuneSearchOptions& o, std::ostream& log);

}  // namespace advat::lab

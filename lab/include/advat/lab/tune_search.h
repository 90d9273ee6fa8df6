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
// Searches, writing o.out/trials.csv (one row per point) and o.out/points/; prints on `log`.
// Throws TrainingStopped after a clean stop (points kept, resumable), advat::Error otherwise.
void run_tune(const TuneSearchOptions& o, std::ostream& log);

}  // namespace advat::lab

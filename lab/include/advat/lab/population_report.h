// `advat population`: one AD-VAT run's snapshots (learner.snapshot_every) against each other.
// Every tracker snapshot meets every target snapshot through `advat crossplay` (common random
// numbers, resumable cells, --jobs); then the zero-sum meta-Nash of the first k snapshots of
// each side as k grows, and a paired test of cycling (population.h).
#pragma once

#include <cstdint>
#include <functional>
#include <ostream>
#include <string>
#include <vector>

namespace advat::lab {

struct PopulationOptions {
  std::string run_dir, out, scenario;  // out: default RUN/population
  std::vector<std::string> overrides;  // key.path=value, applied to the scenario
  int episodes = 20, jobs = 1, every = 1;
  uint64_t seed = 1;
  double z = 2;  // cycling threshold in standard errors
  // Draws the plots of `dir` into `png` and `notebook`; `what` names them in messages.
  std::function<void(const std::string& dir, const std::string& png, const std::string& notebook,
                     const std::string& what)>
      draw_plots;
};
// Writes payoff.csv, crossplay.csv, nash_over_time.csv and cycling.csv; prints on `log`.
void run_population(const PopulationOptions& o, std::ostream& log);

}  // namespace advat::lab

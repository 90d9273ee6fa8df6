// `advat experiment`: several trainings, then every trained tracker evaluated in every
// setting, written as a Table-1-shaped summary (paper 4.4). The paper's Table 1 and its
// ablation (fig. 3 right) are configs of it. Config -> runs x grid x seeds = trials
// (trials.h) -> this process's share trained (runner.h) -> every trial's best tracker
// evaluated in every setting -> the tables (report.h).
#pragma once

#include <functional>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "advat/lab/runner.h"

namespace advat::lab {

struct ExperimentOptions {
  std::string config;                  // an experiment config
  std::vector<std::string> overrides;  // key.path=value, applied to it
  std::string out = "runs/experiment";
  PoolOptions pool;               // the trainings (jobs at once); evaluation: jobs x workers
  std::string shard;              // "K/N": train only that share of the trials
  bool merge = false;             // train nothing; evaluate and write the tables
  std::vector<std::string> only;  // run names: train and evaluate only these runs
  std::function<std::unique_ptr<RankGroup>()> join_ranks;  // see ShareOptions
  // Draws the plots of the finished experiment directory (the tables are written first).
  std::function<void(const std::string& dir)> draw_plots;
};
// Runs the experiment into o.out (resumable: rerun the same options to continue); prints
// progress, Table 1 and the summary on `log`. Throws advat::Error on a bad config and
// TrainingStopped after a clean stop.
void run_experiment(const ExperimentOptions& o, std::ostream& log);

}  // namespace advat::lab

// The `advat` subcommands. Each returns the process exit code; user errors are thrown as
// advat::Error and turned into a one-line message by main().
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "advat/learner.h"

namespace CLI {
class App;
}

namespace advat::cli {

// Positional words of a subcommand, split into scenario paths and key.path=value overrides.
// Installs `handler` for SIGINT and SIGTERM, once: after the first of them the default
// action is back, so a second Ctrl-C kills the process.
void on_first_stop_signal(void (*handler)(int));

struct Inputs {
  std::vector<std::string> files, overrides;
  static Inputs split(const std::vector<std::string>& words);
};

struct EvalOptions {
  Inputs inputs;
  int episodes = 100;
  uint64_t seed = 1;
  int jobs = 1;  // scenarios played at once
  std::string out = "runs/eval";
};
int run_eval(const EvalOptions& o);

// One episode for trace and render: episode `episode` of `advat eval --seed seed`, exactly.
struct EpisodeOptions {
  Inputs inputs;
  uint64_t seed = 1;
  uint64_t episode = 0;
  std::string out;  // trace: a directory; render: a PNG file
};
int run_trace(const EpisodeOptions& o);
int run_render(const EpisodeOptions& o);

struct TrainOptions {
  Inputs inputs;  // one training config, then overrides
  std::string out = "runs/train";
  std::string resume;  // a run directory to continue
  bool overwrite = false;
  std::vector<std::string> plugins;  // --plugin libraries, recorded for --resume
  int workers = 0;                   // > 0: overrides learner.workers
  int64_t budget = 0;                // > 0: overrides learner.global_updates
};
int run_train(TrainOptions o);
// Trains without the config's test phase; returns the resolved run (out_dir filled in).
TrainRun run_train_only(TrainOptions o);

struct ExperimentOptions {
  std::string config, out = "runs/experiment";
  std::vector<std::string> overrides;
  int workers = 0;
  int64_t budget = 0;
  int jobs = 1;                      // trials trained at once
  std::string shard;                 // "K/N": train only that share of the trials
  bool merge = false;                // train nothing; evaluate and write the tables
  std::vector<std::string> only;     // run names: train and evaluate only these runs
  std::vector<std::string> plugins;  // --plugin libraries, passed on to every trial
  double time_limit_minutes = 0;
};
int run_experiment(const ExperimentOptions& o);

struct TuneCommandOptions {
  std::string config, out = "runs/tune";
  std::vector<std::string> overrides;
  int workers = 0, jobs = 1;
  int64_t budget = 0;
  std::vector<std::string> plugins;
  double time_limit_minutes = 0;
};
int run_tune(const TuneCommandOptions& o);

int run_list(bool markdown);

struct ExploitOptions {
  std::vector<std::string> words;  // the config, then key.path=value overrides
  std::string config;
  std::vector<std::string> overrides;
  std::string out = "runs/exploit";
  bool target = false;  // exploit the targets (exploit=target)
  int jobs = 1, workers = 0;
  int64_t budget = 0;
  std::vector<std::string> plugins;  // --plugin libraries, passed on to every trial
  double time_limit_minutes = 0;
};
CLI::App* add_exploit_command(CLI::App& app, ExploitOptions& o);
int run_exploit(ExploitOptions o);

struct NashOptions {
  std::string payoff, out = "runs/nash", metric = "ar", game = "zero-sum";
  std::string target_metric = "target_return", episodes_csv;
  std::vector<std::string> where;  // COLUMN=VALUE row filters
  int bootstrap = 0;
  uint64_t seed = 1;
};
// Declares the `nash` subcommand and its options on `app`.
CLI::App* add_nash_command(CLI::App& app, NashOptions& o);
int run_nash(const NashOptions& o);

// `advat paired DIR`: evaluation_paired.csv of an experiment directory from its CSV files
// (trials.csv, table.csv, evaluation.csv, eval.csv), also of one put together from parts.
int run_paired(const std::string& dir);

struct CrossplayOptions {
  std::vector<std::string> words;  // the config, then key.path=value overrides
  std::string out = "runs/crossplay";
  int jobs = 1;
};
CLI::App* add_crossplay_command(CLI::App& app, CrossplayOptions& o);
int run_crossplay(const CrossplayOptions& o);

struct PopulationOptions {
  std::string run_dir, out, scenario;  // out: default RUN/population
  std::vector<std::string> overrides;  // key.path=value, applied to the scenario
  int episodes = 20, jobs = 1, every = 1;
  uint64_t seed = 1;
  double z = 2;  // cycling threshold in standard errors
};
CLI::App* add_population_command(CLI::App& app, PopulationOptions& o);
int run_population(const PopulationOptions& o);

}  // namespace advat::cli

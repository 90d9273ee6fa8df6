// Sweeps of `advat experiment`: runs x grid points x seeds expanded into trials, each trial
// its own resumable run directory; a deterministic share of the trials per process (--shard,
// Slurm job arrays, MPI ranks); and a pool that trains J trials at once as child processes.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "advat/config.h"

namespace advat::cli {

// One entry of an experiment's `runs:`.
struct RunSpec {
  std::string name, config;
  std::vector<std::string> overrides;
};

// `seeds:` and `grid:` of an experiment config.
struct SweepSpec {
  std::vector<uint64_t> seeds;  // empty: no `seeds:` key, every run trained once as configured
  struct Axis {
    std::string key;
    std::vector<std::string> values;
  };
  std::vector<Axis> grid;  // cartesian product, first axis slowest
};
// `seeds: N` means seeds 1..N; `seeds: [a, b]` those. `grid:` maps an override key to a list.
SweepSpec parse_sweep(const ConfigDoc& doc, const YAML::Node& root);

// One training of a sweep. The arm is the run plus the grid point; trials of one arm differ
// only in learner.seed.
struct Trial {
  std::string name;  // "<arm>" or "<arm>/seed<s>": the run directory under --out
  std::string arm;   // "<run>" or "<run>@key=value,key=value"
  std::string run;   // its entry in `runs:`
  size_t run_index = 0;
  std::optional<uint64_t> seed;  // set by `seeds:`
  std::string config, dir;
  std::vector<std::string> overrides;  // the run's, then the grid point's, then learner.seed
};
// Trials in a fixed order: run (config order), grid point, seed.
std::vector<Trial> expand_trials(const std::vector<RunSpec>& runs, const SweepSpec& sweep,
                                 const std::string& out_dir);
// Arm names in trial order, each once.
std::vector<std::string> arm_names(const std::vector<Trial>& trials);
// The trial of `run_index` at the same grid point and seed as `t` (for target_from).
const Trial& sibling_trial(const std::vector<Trial>& trials, const Trial& t, size_t run_index);

// Loads every trial's training config with its overrides, so that a bad config or grid value
// fails at once, naming it, instead of in every child process. Throws advat::Error.
void check_trials(const std::vector<Trial>& trials);

// A finished trial has a `done` marker, written by its owner after a successful training.
bool trial_done(const Trial& t);

// This process's share of the trials: trial i belongs to share i mod count.
struct Share {
  int index = 0, count = 1;  // 0-based
  std::string source;        // "--shard", "Slurm array", "MPI", or "" (everything)
};
// "K/N" with 1 <= K <= N. Throws advat::Error on anything else.
Share parse_shard(const std::string& text);
// --shard if given, else a Slurm job array's task (SLURM_ARRAY_TASK_ID minus
// SLURM_ARRAY_TASK_MIN of SLURM_ARRAY_TASK_COUNT), else the whole sweep.
Share share_from_environment(const std::string& shard_flag);
std::vector<const Trial*> owned_trials(const std::vector<Trial>& trials, const Share& share);

struct PoolOptions {
  int jobs = 1;                      // trials trained at once
  int workers = 0;                   // > 0: --workers of every trial
  int64_t budget = 0;                // > 0: --budget of every trial
  std::vector<std::string> plugins;  // --plugin libraries, passed on
  double time_limit_minutes = 0;     // > 0: no trial starts after it, running ones stop at it
};
struct PoolResult {
  std::vector<std::string> failed;  // trial names whose training failed (see their train.log)
  bool stopped = false;             // Ctrl-C, SIGTERM or --time-limit: trials left resumable
};
// Trains every trial that is not done, `jobs` at a time, each as `advat train` in a child
// process of this executable (output in DIR/train.log; DIR/last.ckpt -> --resume), and marks
// it done when it exits 0. Shows trials done / running / left and an ETA on stdout.
PoolResult run_trials(const std::vector<const Trial*>& trials, const PoolOptions& o);

struct ShareOptions {
  std::string shard;    // --shard K/N, or "" (then a Slurm array task, an MPI rank, or all)
  bool merge = false;   // train nothing
  std::string command;  // "advat experiment CONFIG --out DIR", for the messages
};
// Trains this process's share of the trials (under MPI: waits for every rank) and returns
// whether this process now writes the tables: every trial is done and it is the unsharded
// process, MPI rank 0 or --merge. A shard returns false and says how to merge. Throws
// TrainingStopped after a clean stop, advat::Error after failed trials or when --merge
// finds unfinished ones.
bool train_share(const std::vector<Trial>& trials, const PoolOptions& pool, const ShareOptions& o);

}  // namespace advat::cli

// The trials of a sweep: runs x grid points x seeds expanded into trials, each trial its own
// resumable run directory, and a deterministic share of them per process (--shard, Slurm job
// arrays, MPI ranks). runner.h trains them.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "advat/config.h"

namespace advat::lab {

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

// The command-line overrides of a command that trains runs (experiment, exploit, tune, psro),
// split: `config` are those whose first key is one of `config_keys` (the command config's own
// top-level keys: runs, seeds, ...), applied to that config; `training` are all the others
// (learner.*, validation.*, test.*, scenario keys such as episode.max_steps), for every run.
struct CommandOverrides {
  std::vector<std::string> config, training;
};
CommandOverrides split_command_overrides(const std::vector<std::string>& overrides,
                                         const std::vector<std::string>& config_keys);

// Appends each of `training` to the overrides of every run whose training config accepts it
// (after the run's own). One no run accepts throws advat::Error ("command line 'k=v': no run
// accepts it; <why the first run refused it>"); one only some accept is applied to those and
// said on `log`. `world.*` keys also belong in the evaluation scenarios of the runs' trackers
// (the observation must not change); the caller adds them there.
void add_training_overrides(std::vector<RunSpec>& runs, const std::vector<std::string>& training,
                            std::ostream& log);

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
// The Slurm rule alone, on the three variables' values (nullptr: unset): {} when the process
// is no array task. Throws advat::Error on a task outside 0..count-1.
Share slurm_share(const char* task_id, const char* task_count, const char* task_min);
// MPI rank `rank` of `size`.
Share mpi_share(int rank, int size);
std::vector<const Trial*> owned_trials(const std::vector<Trial>& trials, const Share& share);

}  // namespace advat::lab

// Learners train the learning agents of a scenario (`advat train`). A training config names
// the training scenario (the learner decides which of its agents learn, e.g. those whose
// policy is its own and has no checkpoint; the others play their scripted policy), the
// learner and its hyper-parameters, and the validation scenario. The learner writes its
// results into the run directory; TrainingSession (training_session.h) does the
// bookkeeping every learner shares.
#pragma once

#include <string>

#include "advat/config.h"
#include "advat/error.h"
#include "advat/params.h"

namespace advat {

// learner.opponent_pool: a learning agent meets, in a share of its episodes, a frozen earlier
// snapshot of its learning opponent instead of the opponent's live weights (AD-VAT's two
// learners then face past selves too, against cycling). Off when `size` is 0 (absent).
struct OpponentPoolConfig {
  int size = 0;               // snapshots kept (the oldest leaves first)
  int64_t every = 1000;       // global updates between snapshots entering the pool
  double latest_share = 0.5;  // share of episodes against the live weights
  bool on() const { return size > 0; }
};

struct TrainRun {
  std::string config_path;  // the training config as given
  Scenario train;           // where the agents learn
  Scenario validation;      // where the tracker is validated (greedy), e.g. vs Nav on blocks
  // `validation.opponent: training`: the validation scenario's agents are the training
  // scenario's, so the learning side is validated against the frozen opponent it trains
  // against (a best response); `scenario` (default): as the validation scenario says.
  bool validate_against_training_opponent = false;
  int validation_episodes = 100;
  int64_t validation_every = 0;  // global updates between validations
  Params learner;                // the learner's resolved parameters (common ones included)
  std::string learner_name;
  // The parameters every learner has (learner_common_params()), read from `learner`.
  int workers = 1;
  int64_t global_updates = 0;  // the budget
  uint64_t seed = 1;
  double progress_seconds = 2;
  int64_t snapshot_every = 0;  // global updates between RUN/snapshots/ checkpoints; 0: none
  // A checkpoint whose weights the learning agents start from ("": from the seed); a learner
  // that cannot must refuse it. Ignored by a resumed run, which continues from last.ckpt.
  std::string warm_start;
  OpponentPoolConfig opponent_pool;
  std::string out_dir;
  bool resume = false;  // continue from out_dir's last checkpoint
  // After training: the best tracker is evaluated in these scenarios (their trackers are
  // replaced by it), test_episodes each.
  std::vector<Scenario> test;
  int test_episodes = 100;
  // The whole resolved config (scenarios inlined, every default filled in), stored in
  // resolved.yaml and every checkpoint as a record; rerun a run from its command.yaml.
  YAML::Node resolved;
};

// The `learner:` parameters every learner has, declared by the core so that `--workers`,
// `--budget` and the seeds of sweeps mean the same for every learner: workers,
// global_updates, seed, progress_seconds, snapshot_every, warm_start; and the map `opponent_pool`
// (learner_opponent_pool_params()). A learner entry declares only its own.
ParamSpecs learner_common_params();
ParamSpecs learner_opponent_pool_params();

class Learner {
 public:
  virtual ~Learner() = default;
  // Trains until the budget is spent. Throws advat::Error on bad input and on divergence
  // (NaN/inf), after keeping every finished result and the last good checkpoint. When
  // training_stop_requested() turns true it stops at the next update boundary, saves its
  // last checkpoint and throws TrainingStopped.
  virtual void train(const TrainRun& run) = 0;
  // The learning role `train(run)` validates and keeps in best.ckpt: the tracker, or for a
  // learner that trains a target against a frozen tracker, the target. Throws advat::Error
  // when the run has no agent this learner can train.
  virtual Role validated_role(const TrainRun& run) const {
    (void)run;
    return Role::kTracker;
  }
};

// Stopping a training early but cleanly (Ctrl-C, SIGTERM, `--time-limit`): every finished
// result stays, the run's last checkpoint holds the weights of the stop, and `advat train
// --resume` continues from there.
void request_training_stop() noexcept;  // async-signal-safe
// A stop at this many seconds from now (<= 0: none).
void set_training_time_limit(double seconds);
bool training_stop_requested() noexcept;
bool training_stopped_by_time_limit() noexcept;  // the reason, once requested
void clear_training_stop() noexcept;

// What a learner throws after a requested stop, once its checkpoint is saved.
class TrainingStopped : public Error {
 public:
  TrainingStopped(const std::string& message, int64_t global_updates)
      : Error(message), global_updates(global_updates) {}
  int64_t global_updates;  // done when it stopped
};

// Loads a training config (YAML): top-level keys `scenario` (a path, relative to the
// config file), `learner` (name: + params), `validation` (scenario, episodes, every) and
// `test` (scenarios, episodes). Overrides `learner.x=..`, `validation.x=..`, `test.x=..` go
// to the config, all others (world., reward., tracker., target., episode.) to the training
// scenario.
TrainRun load_train_config(const std::string& path, const std::vector<std::string>& overrides);

}  // namespace advat

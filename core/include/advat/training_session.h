// What every learner needs around its algorithm, so that a learner is only its algorithm:
// the run's counters (restored on resume), worker threads that share the global-update
// budget, periodic greedy validation of the learning tracker with best/last checkpoint
// rotation, snapshots every `learner.snapshot_every` updates, metrics.csv rows, progress
// lines, failure propagation and the clean stop (`--time-limit`, Ctrl-C).
// plugins/a3c/learner.cc is its first user.
#pragma once

#include <atomic>
#include <chrono>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "advat/csv.h"
#include "advat/learner.h"
#include "advat/metrics.h"
#include "advat/policy.h"

namespace advat {

// The counters a learner keeps in its checkpoints and hands back on resume.
struct TrainingProgress {
  int64_t global_updates = 0, env_steps = 0;
  double wall_seconds = 0;
  double best_validation_ar = -1e300;
  int64_t validations = 0;
};

// metrics.csv, one row per validation: the columns, declared once. A learner fills the
// learner-statistics columns by name (TrainingSession::add_statistic); the others are the
// session's. docs/csv.md documents them and a test checks that the two agree. A run with an
// opponent pool has one more, pool_episodes (so a run without one writes what it always did).
std::vector<std::string> metrics_columns(bool opponent_pool = false);

// The learner's weights at one moment: validated, then saved as best/last checkpoint, so a
// checkpoint always holds exactly the weights its validation row describes.
class TrainingSnapshot {
 public:
  virtual ~TrainingSnapshot() = default;
  // The tracker of this snapshot, playing greedily (paper 4.3's evaluation). Policies must
  // not refer to the snapshot: validation keeps the last one after the snapshot is gone.
  virtual std::unique_ptr<Policy> tracker_policy() const = 0;
  // The learned target of this snapshot, greedy; needed only by a session that validates
  // the target (a target trained against a frozen tracker).
  virtual std::unique_ptr<Policy> target_policy() const;
  // Writes the learner's checkpoint (weights, optimiser state, progress) atomically.
  virtual void save(const std::string& path, const TrainingProgress& progress) const = 0;
  // The agent of `role` as a frozen opponent in training (learner.opponent_pool): acting as
  // it did while it learned (sampling, not greedy). By default the greedy policy.
  virtual std::unique_ptr<Policy> opponent_policy(Role role) const;
};

// A learning agent's seat in a worker's match: its live policy, or, for an episode the
// opponent pool gives it, a frozen snapshot in its place (TrainingSession::draw_opponent).
class SeatPolicy : public Policy {
 public:
  explicit SeatPolicy(std::unique_ptr<Policy> live) : live_(std::move(live)) {}
  // Null: the live policy plays from the next episode on.
  void seat(std::unique_ptr<Policy> frozen) { frozen_ = std::move(frozen); }
  bool frozen() const { return frozen_ != nullptr; }
  void start_episode(Rng& episode_rng) override { current().start_episode(episode_rng); }
  void reset() override { current().reset(); }
  int act(const PolicyInput& in, Rng& rng) override { return current().act(in, rng); }

 private:
  Policy& current() { return frozen_ ? *frozen_ : *live_; }
  std::unique_ptr<Policy> live_, frozen_;
};

// One frozen opponent for one episode: which role it plays, and the pool snapshot that
// plays it (null: none, both learning agents play live). The snapshot is one the learner's
// own LoadFn made (use_opponent_pool), so a learner takes from it what it needs: a Policy
// (`snapshot->opponent_policy(role)`), or, cast to the learner's own type, its weights.
struct PoolOpponent {
  Role role = Role::kTarget;
  std::shared_ptr<const TrainingSnapshot> snapshot;
};

// RUN/snapshots/uNNNNNNNNNN.ckpt: the checkpoint of global update `update`, zero-padded to
// ten digits so that the file names sort chronologically.
std::string snapshot_path(const std::string& out_dir, int64_t update);

// The seed streams the session uses; learners derive theirs from other stream numbers.
inline constexpr uint64_t kValidationSeedStream = 2;
// The stream of a worker's episode seed that the opponent pool draws from (Match uses 0-4).
inline constexpr uint64_t kPoolDrawStream = 5;

// RUN/pool/uNNNNNNNNNN.ckpt: the opponent pool's snapshot of global update `update`.
std::string pool_path(const std::string& out_dir, int64_t update);

class TrainingSession {
 public:
  using SnapshotFn = std::function<std::unique_ptr<TrainingSnapshot>()>;
  // `snapshot` is called under the session's validation lock, from any worker. `validated`
  // is the learning role whose snapshot replaces that role in the validation scenario: the
  // tracker (best = highest AR), or a target learning against a frozen tracker (best =
  // lowest AR: the target that exploits the tracker most).
  TrainingSession(const TrainRun& run, SnapshotFn snapshot, Role validated = Role::kTracker);
  ~TrainingSession();
  TrainingSession(const TrainingSession&) = delete;
  TrainingSession& operator=(const TrainingSession&) = delete;

  const TrainRun& run() const { return run_; }
  // Where training continues from: zeros, or the counters of RUN/last.ckpt (resume).
  void resume_from(const TrainingProgress& p);
  const TrainingProgress& start() const { return start_; }
  // For learner.opponent_pool (a no-op without one): `load` reads back a snapshot this
  // learner saved, `learns` says which roles learn. The pool's snapshots are files
  // RUN/pool/u<update>.ckpt, so a resumed run has its pool again. Throws advat::Error
  // unless both roles learn (a pool holds the learning opponent's past selves). A learner
  // that never calls it gets an error from run_workers when the config asks for a pool.
  using LoadFn = std::function<std::unique_ptr<TrainingSnapshot>(const std::string& path)>;
  void use_opponent_pool(LoadFn load, PerRole<bool> learns);

  // --- Called from worker threads ---
  // Counts a rollout of `env_steps` steps and claims the next global update: returns its
  // number (from 1), or 0 when the budget is spent (the rollout is then discarded).
  int64_t claim_update(int env_steps);
  // After update `update` is applied: counts the episode that just ended (if any; with
  // `met_pool` when one of its agents was a pool snapshot), then validates and rotates
  // checkpoints when one is due, keeps a snapshot when one is, and puts one in the
  // opponent pool when one is.
  void finish_update(int64_t update, const EpisodeStats* finished_episode, bool met_pool = false);
  // Counts an episode that ended during the coming update, for a learner whose update
  // spans many episodes (a batched learner); then finish_update(update, nullptr).
  void count_episode(const EpisodeStats& finished_episode, bool met_pool = false);
  // At the start of a worker's episode with seed `episode_seed`: with a non-empty opponent
  // pool, a share 1 - latest_share of episodes (drawn from the episode seed's stream
  // kPoolDrawStream) gives one learning role, drawn evenly, a snapshot drawn evenly from the
  // pool in the place of its live weights; every other episode, and always without a pool,
  // the result has no snapshot.
  PoolOpponent draw_opponent(uint64_t episode_seed);
  // A learner statistic of this update (a metrics_columns() name), averaged into the next
  // metrics row; columns nobody fills are nan.
  void add_statistic(const std::string& column, double value);
  // Adds the physics warnings (World::physics_warnings) of a worker's world since its last
  // call to the next metrics row.
  void count_physics_warnings(int64_t n) { physics_warnings_ += n; }
  // True once workers should end (failure, stop request, budget spent).
  bool stopping() const { return stop_.load(); }
  // Records the first failure and stops every worker; train() rethrows it.
  void fail(const std::string& message);

  // Runs worker(w) on run().workers threads and prints progress lines until they end. Then:
  // throws the first failure as Error; or, if the budget is spent, makes sure the last
  // update was validated (so best.ckpt and metrics.csv end there); or, after a stop
  // request, saves RUN/last.ckpt and throws TrainingStopped.
  void run_workers(const std::function<void(int)>& worker);

 private:
  void validate(int64_t update);
  struct ValidationJob;
  void record_validation(ValidationJob& job);  // on the validation thread
  void wait_for_validation();  // until the validation in flight is recorded; rethrows its error
  void drain_validation();     // the same, its error made the run's failure
  void keep_snapshot(int64_t update);
  void add_to_pool(int64_t update);
  void load_pool();
  void progress_line(bool final);
  double wall_seconds() const;
  TrainingProgress progress_at(int64_t update) const;

  using Clock = std::chrono::steady_clock;
  const TrainRun& run_;
  SnapshotFn snapshot_;
  Role validated_;
  TrainingProgress start_;
  std::atomic<int64_t> updates_{0}, env_steps_{0}, physics_warnings_{0};
  Clock::time_point started_;
  std::atomic<bool> stop_{false};
  std::mutex fail_mutex_;
  std::string failure_;

  std::mutex stats_mutex_;  // training returns and learner statistics since the last row
  RunningStat train_tracker_return_, train_target_return_;
  std::map<std::string, RunningStat> statistics_;

  LoadFn load_;  // set by use_opponent_pool
  std::mutex pool_mutex_;
  std::vector<std::pair<int64_t, std::shared_ptr<const TrainingSnapshot>>> pool_;  // oldest first
  int64_t pool_episodes_ = 0;  // since the last row, under stats_mutex_

  std::mutex validation_mutex_;
  int64_t validations_ = 0, last_validated_ = -1;
  // The validation's match and the one thread that builds, plays and frees it (started at
  // the first validation).
  class Validator;
  std::unique_ptr<Validator> validator_;
  double best_ar_ = -1e300;
  std::unique_ptr<CsvWriter> metrics_;
  std::atomic<double> last_val_ar_{0}, last_val_el_{0};
  std::atomic<bool> validated_once_{false};
  bool tty_ = false;
};

}  // namespace advat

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
// session's. docs/csv.md documents them and a test checks that the two agree.
const std::vector<std::string>& metrics_columns();

// The learner's weights at one moment: validated, then saved as best/last checkpoint, so a
// checkpoint always holds exactly the weights its validation row describes.
class TrainingSnapshot {
 public:
  virtual ~TrainingSnapshot() = default;
  // The tracker of this snapshot, playing greedily (paper 4.3's evaluation).
  virtual std::unique_ptr<Policy> tracker_policy() const = 0;
  // The learned target of this snapshot, greedy; needed only by a session that validates
  // the target (a target trained against a frozen tracker).
  virtual std::unique_ptr<Policy> target_policy() const;
  // Writes the learner's checkpoint (weights, optimiser state, progress) atomically.
  virtual void save(const std::string& path, const TrainingProgress& progress) const = 0;
};

// RUN/snapshots/uNNNNNNNNNN.ckpt: the checkpoint of global update `update`, zero-padded to
// ten digits so that the file names sort chronologically.
std::string snapshot_path(const std::string& out_dir, int64_t update);

// The seed streams the session uses; learners derive theirs from other stream numbers.
inline constexpr uint64_t kValidationSeedStream = 2;

class TrainingSession {
 public:
  using SnapshotFn = std::function<std::unique_ptr<TrainingSnapshot>()>;
  // `snapshot` is called under the session's validation lock, from any worker. `validated`
  // is the learning role whose snapshot replaces that role in the validation scenario: the
  // tracker (best = highest AR), or a target learning against a frozen tracker (best =
  // lowest AR: the target that exploits the tracker most).
  TrainingSession(const TrainRun& run, SnapshotFn snapshot, Role validated = Role::kTracker);
  TrainingSession(const TrainingSession&) = delete;
  TrainingSession& operator=(const TrainingSession&) = delete;

  const TrainRun& run() const { return run_; }
  // Where training continues from: zeros, or the counters of RUN/last.ckpt (resume).
  void resume_from(const TrainingProgress& p);
  const TrainingProgress& start() const { return start_; }

  // --- Called from worker threads ---
  // Counts a rollout of `env_steps` steps and claims the next global update: returns its
  // number (from 1), or 0 when the budget is spent (the rollout is then discarded).
  int64_t claim_update(int env_steps);
  // After update `update` is applied: counts the episode that just ended (if any), then
  // validates and rotates checkpoints when one is due, and keeps a snapshot when one is.
  void finish_update(int64_t update, const EpisodeStats* finished_episode);
  // Counts an episode that ended during the coming update, for a learner whose update
  // spans many episodes (a batched learner); then finish_update(update, nullptr).
  void count_episode(const EpisodeStats& finished_episode);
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
  void keep_snapshot(int64_t update);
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

  std::mutex validation_mutex_;
  int64_t validations_ = 0, last_validated_ = -1;
  double best_ar_ = -1e300;
  std::unique_ptr<CsvWriter> metrics_;
  std::atomic<double> last_val_ar_{0}, last_val_el_{0};
  std::atomic<bool> validated_once_{false};
  bool tty_ = false;
};

}  // namespace advat

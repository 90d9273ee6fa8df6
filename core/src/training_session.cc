#include "advat/training_session.h"

#include <fmt/format.h>
#include <unistd.h>
#ifdef __GLIBC__
#include <malloc.h>
#endif

#include <algorithm>
#include <cinttypes>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <thread>
#include <utility>

#include "advat/error.h"
#include "advat/rng.h"

namespace advat {
namespace fs = std::filesystem;

namespace {

// The columns a learner may fill with add_statistic; the others are the session's own.
const std::vector<std::string>& learner_statistic_columns() {
  static const std::vector<std::string> names = {"target_trp_loss", "tracker_entropy",
                                                 "tracker_value_loss", "target_entropy",
                                                 "target_value_loss"};
  return names;
}

bool is_learner_statistic(const std::string& column) {
  const std::vector<std::string>& names = learner_statistic_columns();
  return std::find(names.begin(), names.end(), column) != names.end();
}

double mean_or_nan(const RunningStat& s) { return s.count() ? s.mean() : NAN; }

// A validation builds a whole world and the snapshot's networks, then frees them (a 3D world
// with its renderer: ~50-140 MiB). glibc's malloc kept much of that in the worker's arena, so a
// 3D run's RSS stepped up ~8% over its first validations (docs/testing.md, the soak). Giving
// the free pages back after each validation costs little: validations are rare.
void return_freed_memory() {
#ifdef __GLIBC__
  malloc_trim(0);
#endif
}

}  // namespace

std::vector<std::string> metrics_columns(bool opponent_pool) {
  static const std::vector<std::string> columns = [] {
    std::vector<std::string> c = {"global_updates",       "env_steps",           "wall_seconds",
                                  "train_tracker_return", "train_target_return", "train_episodes",
                                  "val_ar_mean",          "val_ar_std",          "val_el_mean",
                                  "val_el_std",           "val_success_rate"};
    const std::vector<std::string>& learner = learner_statistic_columns();
    c.insert(c.end(), learner.begin(), learner.end());
    c.insert(c.end(), {"physics_warnings", "best"});
    return c;
  }();
  if (!opponent_pool) return columns;
  std::vector<std::string> with_pool = columns;
  with_pool.push_back("pool_episodes");
  return with_pool;
}

std::unique_ptr<Policy> TrainingSnapshot::target_policy() const {
  throw Error("this learner's snapshots hold no learned target to validate");
}

std::unique_ptr<Policy> TrainingSnapshot::opponent_policy(Role role) const {
  return role == Role::kTracker ? tracker_policy() : target_policy();
}

std::string snapshot_path(const std::string& out_dir, int64_t update) {
  return (fs::path(out_dir) / "snapshots" / fmt::format("u{:010d}.ckpt", update)).string();
}

std::string pool_path(const std::string& out_dir, int64_t update) {
  return (fs::path(out_dir) / "pool" / fmt::format("u{:010d}.ckpt", update)).string();
}

// Every validation plays one match, built at the first and kept for the run: rebuilding a
// 3D world (ODE, its renderer) per validation stepped a run's RSS up (docs/testing.md, the
// soak). Validations come from any worker, but an OSMesa context may be current on one
// thread at a time and ODE keeps per-thread data, so the match is built, played and freed
// on this one thread. The worker that hands it a snapshot trains on meanwhile (a blocked
// batched learner idled every core for the whole validation); it waits only when the
// validation before is still running, so at most one is in flight.
class TrainingSession::Validator {
 public:
  Validator() : thread_([this] { serve(); }) {}
  ~Validator() {
    try {
      post([this] { match.reset(); });
      wait();
    } catch (...) {  // a world that throws while freed must not end the process here
    }
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stopping_ = true;
    }
    wake_.notify_all();
    thread_.join();
  }
  // Starts `task` on the validation thread once the task before it has finished, and
  // returns without waiting for it. Rethrows what the task before threw.
  void post(std::function<void()> task) {
    std::unique_lock<std::mutex> lock(mutex_);
    idle_locked(lock);
    task_ = std::move(task);
    busy_ = true;
    wake_.notify_all();
  }
  // Waits until no task runs; rethrows what the last one threw.
  void wait() {
    std::unique_lock<std::mutex> lock(mutex_);
    idle_locked(lock);
  }

  std::unique_ptr<Match> match;  // only touched by tasks
  int64_t physics_warnings = 0;  // the match's world's count at the last validation

 private:
  void idle_locked(std::unique_lock<std::mutex>& lock) {
    wake_.wait(lock, [this] { return !busy_; });
    if (std::exception_ptr e = std::exchange(error_, nullptr)) std::rethrow_exception(e);
  }
  void serve() {
    std::unique_lock<std::mutex> lock(mutex_);
    for (;;) {
      wake_.wait(lock, [this] { return stopping_ || busy_; });
      if (!busy_) return;
      std::function<void()> task = std::move(task_);
      lock.unlock();
      std::exception_ptr error;
      try {
        task();
      } catch (...) {
        error = std::current_exception();
      }
      task = nullptr;  // what it holds (a snapshot's weights) goes now, not at the next task
      lock.lock();
      error_ = error;
      busy_ = false;
      wake_.notify_all();
    }
  }

  std::mutex mutex_;
  std::condition_variable wake_;
  std::function<void()> task_;
  bool busy_ = false, stopping_ = false;
  std::exception_ptr error_;
  std::thread thread_;  // last: starts after the members it reads
};

// What a validation's metrics.csv row says of the training since the row before, taken
// when its snapshot is (the workers go on counting for the next row meanwhile).
struct TrainingSession::ValidationJob {
  int64_t update = 0;
  std::unique_ptr<TrainingSnapshot> snapshot;
  TrainingProgress progress;
  RunningStat tracker_return, target_return;
  std::map<std::string, RunningStat> statistics;
  int64_t pool_episodes = 0, physics_warnings = 0;
};

TrainingSession::TrainingSession(const TrainRun& run, SnapshotFn snapshot, Role validated)
    : run_(run), snapshot_(std::move(snapshot)), validated_(validated) {}

// The validation in flight, if any, finishes first: it writes metrics_ and the checkpoints.
TrainingSession::~TrainingSession() { validator_.reset(); }

void TrainingSession::resume_from(const TrainingProgress& p) {
  start_ = p;
  best_ar_ = p.best_validation_ar;
  validations_ = p.validations;
}

int64_t TrainingSession::claim_update(int env_steps) {
  env_steps_ += env_steps;
  const int64_t update = updates_.fetch_add(1) + 1;
  return update > run_.global_updates ? 0 : update;
}

void TrainingSession::add_statistic(const std::string& column, double value) {
  if (!is_learner_statistic(column))
    throw Error(fmt::format("learner statistic '{}' is not a metrics.csv column", column));
  std::lock_guard<std::mutex> lock(stats_mutex_);
  statistics_[column].add(value);
}

void TrainingSession::use_opponent_pool(LoadFn load, PerRole<bool> learns) {
  if (!run_.opponent_pool.on()) return;
  if (!learns.tracker || !learns.target)
    throw Error(fmt::format(
        "{}: learner.opponent_pool needs both agents learning (it holds past selves of a "
        "learning opponent), but the {} does not learn",
        run_.train.source, learns.tracker ? "target" : "tracker"));
  load_ = std::move(load);
}

void TrainingSession::count_episode(const EpisodeStats& finished_episode, bool met_pool) {
  std::lock_guard<std::mutex> lock(stats_mutex_);
  train_tracker_return_.add(finished_episode.tracker_return);
  train_target_return_.add(finished_episode.target_return);
  if (met_pool) ++pool_episodes_;
}

void TrainingSession::finish_update(int64_t update, const EpisodeStats* finished_episode,
                                    bool met_pool) {
  if (finished_episode) count_episode(*finished_episode, met_pool);
  const int64_t every = run_.validation_every;
  if ((every > 0 && update % every == 0) || update == run_.global_updates) validate(update);
  if (run_.snapshot_every > 0 && update % run_.snapshot_every == 0) keep_snapshot(update);
  if (load_ && update % run_.opponent_pool.every == 0) add_to_pool(update);
}

// Under the validation lock, as keep_snapshot. The pool holds what was read back from the
// file, so a run and its resumed continuation draw from the same kind of entry.
void TrainingSession::add_to_pool(int64_t update) {
  std::lock_guard<std::mutex> lock(validation_mutex_);
  wait_for_validation();  // as keep_snapshot
  const std::string path = pool_path(run_.out_dir, update);
  snapshot_()->save(path, progress_at(update));
  std::shared_ptr<const TrainingSnapshot> entry = load_(path);
  std::lock_guard<std::mutex> pool_lock(pool_mutex_);
  pool_.emplace_back(update, std::move(entry));
  while (int(pool_.size()) > run_.opponent_pool.size) {
    std::error_code ec;
    fs::remove(pool_path(run_.out_dir, pool_.front().first), ec);
    pool_.erase(pool_.begin());
  }
}

// The pool of a fresh run starts empty; a resumed run's is the newest files up to the update
// it resumes from (a file after it was written after last.ckpt, by the stopped sitting).
void TrainingSession::load_pool() {
  const fs::path dir = fs::path(run_.out_dir) / "pool";
  std::error_code ec;
  if (!run_.resume) fs::remove_all(dir, ec);
  fs::create_directories(dir, ec);
  if (ec) throw Error(fmt::format("{}: cannot create directory: {}", dir.string(), ec.message()));
  if (!run_.resume) return;
  std::vector<std::pair<int64_t, std::string>> files;
  for (const auto& f : fs::directory_iterator(dir)) {
    const std::string name = f.path().filename().string();
    int64_t update = 0;
    if (std::sscanf(name.c_str(), "u%10" SCNd64 ".ckpt", &update) != 1) continue;
    if (update <= start_.global_updates && update % run_.opponent_pool.every == 0)
      files.emplace_back(update, f.path().string());
    else
      fs::remove(f.path(), ec);
  }
  std::sort(files.begin(), files.end());
  const size_t keep = size_t(run_.opponent_pool.size);
  for (size_t i = 0; i < files.size(); ++i) {
    if (i + keep < files.size())
      fs::remove(files[i].second, ec);
    else
      pool_.emplace_back(files[i].first, load_(files[i].second));
  }
}

PoolOpponent TrainingSession::draw_opponent(uint64_t episode_seed) {
  PoolOpponent out;
  if (!load_) return out;
  Rng rng(derive_seed(episode_seed, kPoolDrawStream));
  std::lock_guard<std::mutex> lock(pool_mutex_);
  if (pool_.empty() || rng.uniform01() < run_.opponent_pool.latest_share) return out;
  out.role = rng.bernoulli(0.5) ? Role::kTracker : Role::kTarget;
  out.snapshot = pool_[rng.uniform_int(uint64_t(pool_.size()))].second;
  return out;
}

// Under the validation lock, as validation takes its snapshot, so that a snapshot and a
// best/last checkpoint of the same update hold the same weights (with one worker). Its name
// is its update, so a resumed run rewrites a snapshot it redoes instead of adding one.
void TrainingSession::keep_snapshot(int64_t update) {
  std::lock_guard<std::mutex> lock(validation_mutex_);
  wait_for_validation();  // its counters (best AR, validations) are in the snapshot's progress
  snapshot_()->save(snapshot_path(run_.out_dir, update), progress_at(update));
}

void TrainingSession::fail(const std::string& message) {
  std::lock_guard<std::mutex> lock(fail_mutex_);
  if (failure_.empty()) failure_ = message;
  stop_ = true;
}

double TrainingSession::wall_seconds() const {
  return start_.wall_seconds + std::chrono::duration<double>(Clock::now() - started_).count();
}

TrainingProgress TrainingSession::progress_at(int64_t update) const {
  TrainingProgress p;
  p.global_updates = update;
  p.env_steps = env_steps_.load();
  p.wall_seconds = wall_seconds();
  p.best_validation_ar = best_ar_;
  p.validations = validations_;
  return p;
}

void TrainingSession::wait_for_validation() {
  if (validator_) validator_->wait();
}

// Greedy validation of a snapshot's learning role against the validation scenario's other
// role, on fixed episode seeds so that validations are comparable. The snapshot and the
// row's training counters are taken here; the episodes, checkpoints and row follow on the
// validation thread (record_validation).
void TrainingSession::validate(int64_t update) {
  std::lock_guard<std::mutex> lock(validation_mutex_);
  // A worker descheduled between claiming update u and finishing it can be overtaken by
  // another worker's later validation. The weights of u are gone by then, and its row and
  // last.ckpt would come after the later ones (metrics.csv out of order, last.ckpt moved
  // back, and the final validation done twice): drop it.
  if (update <= last_validated_) return;
  last_validated_ = update;
  // The validation before must be recorded first: its row comes first, and best_ar_ and
  // validations_ (which progress_at reads) are its to write.
  wait_for_validation();
  auto job = std::make_shared<ValidationJob>();
  job->update = update;
  job->snapshot = snapshot_();
  job->progress = progress_at(update);  // the counters of the snapshot's moment
  {
    std::lock_guard<std::mutex> s(stats_mutex_);
    std::swap(job->tracker_return, train_tracker_return_);
    std::swap(job->target_return, train_target_return_);
    std::swap(job->statistics, statistics_);
    job->pool_episodes = std::exchange(pool_episodes_, 0);  // counted with the same episodes
  }
  job->physics_warnings = physics_warnings_.exchange(0);
  if (!validator_) validator_ = std::make_unique<Validator>();
  validator_->post([this, job] {
    try {
      record_validation(*job);
    } catch (const std::exception& e) {
      fail(e.what());  // the workers stop now, not at the next validation
    }
  });
}

void TrainingSession::record_validation(ValidationJob& job) {
  const int64_t update = job.update;
  TrainingProgress& p = job.progress;
  EvalSummary val;
  {
    Validator& v = *validator_;
    std::unique_ptr<Policy> snapshot_policy = validated_ == Role::kTracker
                                                  ? job.snapshot->tracker_policy()
                                                  : job.snapshot->target_policy();
    if (v.match) {
      v.match->replace_policy(validated_, std::move(snapshot_policy));
    } else {
      PerRole<std::unique_ptr<Policy>> replace;
      replace[validated_] = std::move(snapshot_policy);
      v.match = make_match(run_.validation, std::move(replace));
    }
    // Worlds forget their history at reset (the world conformance suite checks it), so
    // the kept match plays the episodes a fresh one would: a resumed run validates alike.
    for (int i = 0; i < run_.validation_episodes; ++i)
      val.add(v.match->play_episode(derive_seed(run_.seed, kValidationSeedStream, uint64_t(i))));
    const int64_t warnings = v.match->world().physics_warnings();
    job.physics_warnings += warnings - v.physics_warnings;
    v.physics_warnings = warnings;
  }
  // A learning target is best when the frozen tracker does worst against it.
  const bool best = validations_ == 0 || (validated_ == Role::kTracker ? val.ar.mean() > best_ar_
                                                                       : val.ar.mean() < best_ar_);
  ++validations_;
  if (best) best_ar_ = val.ar.mean();
  p.best_validation_ar = best_ar_;
  p.validations = validations_;
  if (best) job.snapshot->save((fs::path(run_.out_dir) / "best.ckpt").string(), p);
  // last.ckpt must not get ahead of metrics.csv: a resume continues after its update and
  // would never write this validation's row. Until the row is written the previous
  // last.ckpt keeps a second name (a hard link: no space), and comes back if the row cannot
  // be written (a full disk).
  const std::string last = (fs::path(run_.out_dir) / "last.ckpt").string();
  const std::string previous = last + ".prev";
  std::error_code ec;
  fs::remove(previous, ec);
  const bool had_last = fs::exists(last, ec);
  const bool linked = had_last && ::link(last.c_str(), previous.c_str()) == 0;
  const auto roll_back = [&] {
    if (linked)
      fs::rename(previous, last, ec);
    else if (!had_last)
      fs::remove(last, ec);
    fs::remove(previous, ec);  // rename leaves both names when last.ckpt was not replaced
  };
  try {
    job.snapshot->save(last, p);
  } catch (...) {
    roll_back();
    throw;
  }
  last_val_ar_ = val.ar.mean();
  last_val_el_ = val.el.mean();
  validated_once_ = true;

  const std::map<std::string, double> values = {
      {"global_updates", double(update)},
      {"env_steps", double(p.env_steps)},
      {"wall_seconds", p.wall_seconds},
      {"train_tracker_return", mean_or_nan(job.tracker_return)},
      {"train_target_return", mean_or_nan(job.target_return)},
      {"train_episodes", double(job.tracker_return.count())},
      {"val_ar_mean", val.ar.mean()},
      {"val_ar_std", val.ar.std()},
      {"val_el_mean", val.el.mean()},
      {"val_el_std", val.el.std()},
      {"val_success_rate", val.success.mean()},
      {"physics_warnings", double(job.physics_warnings)},
      {"best", best ? 1.0 : 0.0},
  };
  std::map<std::string, double> pool_values;
  if (load_) pool_values["pool_episodes"] = double(job.pool_episodes);
  std::vector<std::string> row;
  for (const std::string& column : metrics_columns(load_ != nullptr)) {
    if (auto it = values.find(column); it != values.end()) {
      row.push_back(format_number(it->second));
    } else if (auto pv = pool_values.find(column); pv != pool_values.end()) {
      row.push_back(format_number(pv->second));
    } else {
      auto st = job.statistics.find(column);
      row.push_back(format_number(st == job.statistics.end() ? NAN : mean_or_nan(st->second)));
    }
  }
  try {
    metrics_->write(row);
  } catch (...) {
    roll_back();
    throw;
  }
  if (linked) fs::remove(previous, ec);
  job.snapshot.reset();
  return_freed_memory();
}

void TrainingSession::progress_line(bool final) {
  const double secs = std::chrono::duration<double>(Clock::now() - started_).count();
  const int64_t budget = run_.global_updates;
  const int64_t u = std::min(updates_.load(), budget);
  const int64_t done_u = u - start_.global_updates;
  const int64_t steps = env_steps_.load() - start_.env_steps;
  const double eta = done_u > 0 ? secs * double(budget - u) / double(done_u) : 0;
  const std::string val = validated_once_ ? fmt::format("val AR {:6.1f} EL {:5.1f}",
                                                        last_val_ar_.load(), last_val_el_.load())
                                          : "val AR -   EL -  ";
  const std::string line = fmt::format(
      "updates {:>8}/{} ({:3.0f}%)  env steps {:>10}  {:>7.0f} steps/s  {}  ETA {:.0f}s", u, budget,
      100.0 * double(u) / double(budget), env_steps_.load(), secs > 0 ? double(steps) / secs : 0.0,
      val, final ? 0.0 : eta);
  if (tty_)
    std::fprintf(stderr, "\r%s%s", line.c_str(), final ? "\n" : "");
  else
    std::fprintf(stderr, "%s\n", line.c_str());
  std::fflush(stderr);
}

// After the workers: the validation in flight is recorded (or its error is the run's).
void TrainingSession::drain_validation() {
  try {
    wait_for_validation();
  } catch (const std::exception& e) {
    fail(e.what());
  }
}

void TrainingSession::run_workers(const std::function<void(int)>& worker) {
  if (run_.opponent_pool.on() && !load_)  // else the option would be silently ignored
    throw Error(fmt::format("{}: learner '{}' does not support learner.opponent_pool",
                            run_.config_path, run_.learner_name));
  const std::string metrics_path = (fs::path(run_.out_dir) / "metrics.csv").string();
  metrics_ =
      std::make_unique<CsvWriter>(metrics_path, metrics_columns(load_ != nullptr), run_.resume);
  if (run_.resume) {
    const CsvTable rows(metrics_path);
    if (rows.size() > 1)
      last_validated_ = rows.integer(
          rows.size() - 1, rows.column("global_updates", "the last validation to resume after"));
  }
  updates_ = start_.global_updates;
  env_steps_ = start_.env_steps;
  if (run_.snapshot_every > 0) {
    std::error_code ec;
    fs::create_directories(fs::path(run_.out_dir) / "snapshots", ec);
    if (ec)
      throw Error(
          fmt::format("{}/snapshots: cannot create directory: {}", run_.out_dir, ec.message()));
  }
  if (load_) load_pool();
  tty_ = ::isatty(2);
  started_ = Clock::now();
  const int64_t budget = run_.global_updates;
  if (updates_ < budget) {
    std::vector<std::thread> threads;
    for (int w = 0; w < run_.workers; ++w)
      threads.emplace_back([this, w, &worker] {
        try {
          worker(w);
        } catch (const std::exception& e) {
          fail(fmt::format("worker {}: {}", w, e.what()));
        }
      });
    auto next = Clock::now();
    auto running = [&] {
      if (training_stop_requested()) stop_ = true;  // workers end after their rollout
      return updates_.load() < budget && !stop_;
    };
    while (running()) {
      next += std::chrono::duration_cast<Clock::duration>(
          std::chrono::duration<double>(run_.progress_seconds));
      while (Clock::now() < next && running())
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
      progress_line(false);
    }
    for (auto& t : threads) t.join();
  }
  drain_validation();
  progress_line(true);
  if (!failure_.empty()) throw Error(failure_);
  // Workers may count past the budget before they see it; a run resumed past its budget
  // (stopped early, continued with a smaller one) did no update here at all.
  const int64_t done = std::max(start_.global_updates, std::min(updates_.load(), budget));
  if (done >= budget) {
    // No worker reached the final validation: do it, so best.ckpt and metrics.csv end here.
    if (last_validated_ < done) validate(done);
    drain_validation();
    if (!failure_.empty()) throw Error(failure_);
    return;
  }
  const fs::path last = fs::path(run_.out_dir) / "last.ckpt";
  snapshot_()->save(last.string(), progress_at(done));
  throw TrainingStopped(
      fmt::format("training stopped ({}) at global update {} of {}; {} holds its weights and "
                  "every finished row of metrics.csv is kept; continue with: advat train "
                  "--resume {}",
                  training_stopped_by_time_limit() ? "time limit" : "interrupted", done, budget,
                  last.string(), run_.out_dir),
      done);
}

}  // namespace advat

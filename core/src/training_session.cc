#include "advat/training_session.h"

#include <fmt/format.h>
#include <unistd.h>
#ifdef __GLIBC__
#include <malloc.h>
#endif

#include <algorithm>
#include <cinttypes>
#include <cmath>
#include <cstdio>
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

TrainingSession::TrainingSession(const TrainRun& run, SnapshotFn snapshot, Role validated)
    : run_(run), snapshot_(std::move(snapshot)), validated_(validated) {}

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

// Greedy validation of a snapshot's learning role against the validation scenario's other
// role, on fixed episode seeds so that validations are comparable.
void TrainingSession::validate(int64_t update) {
  std::lock_guard<std::mutex> lock(validation_mutex_);
  // A worker descheduled between claiming update u and finishing it can be overtaken by
  // another worker's later validation. The weights of u are gone by then, and its row and
  // last.ckpt would come after the later ones (metrics.csv out of order, last.ckpt moved
  // back, and the final validation done twice): drop it.
  if (update <= last_validated_) return;
  std::unique_ptr<TrainingSnapshot> snap = snapshot_();
  TrainingProgress p = progress_at(update);  // the counters of the snapshot's moment
  EvalSummary val;
  {
    PerRole<std::unique_ptr<Policy>> replace;
    replace[validated_] =
        validated_ == Role::kTracker ? snap->tracker_policy() : snap->target_policy();
    auto match = make_match(run_.validation, std::move(replace));
    for (int i = 0; i < run_.validation_episodes; ++i)
      val.add(match->play_episode(derive_seed(run_.seed, kValidationSeedStream, uint64_t(i))));
    count_physics_warnings(match->world().physics_warnings());
  }
  // A learning target is best when the frozen tracker does worst against it.
  const bool best = validations_ == 0 || (validated_ == Role::kTracker ? val.ar.mean() > best_ar_
                                                                       : val.ar.mean() < best_ar_);
  ++validations_;
  last_validated_ = update;
  if (best) best_ar_ = val.ar.mean();
  p.best_validation_ar = best_ar_;
  p.validations = validations_;
  if (best) snap->save((fs::path(run_.out_dir) / "best.ckpt").string(), p);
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
    snap->save(last, p);
  } catch (...) {
    roll_back();
    throw;
  }
  last_val_ar_ = val.ar.mean();
  last_val_el_ = val.el.mean();
  validated_once_ = true;

  RunningStat tracker_return, target_return;
  std::map<std::string, RunningStat> statistics;
  int64_t pool_episodes = 0;
  {
    std::lock_guard<std::mutex> s(stats_mutex_);
    std::swap(tracker_return, train_tracker_return_);
    std::swap(target_return, train_target_return_);
    std::swap(statistics, statistics_);
    pool_episodes = std::exchange(pool_episodes_, 0);  // counted with the same episodes
  }
  const std::map<std::string, double> values = {
      {"global_updates", double(update)},
      {"env_steps", double(p.env_steps)},
      {"wall_seconds", p.wall_seconds},
      {"train_tracker_return", mean_or_nan(tracker_return)},
      {"train_target_return", mean_or_nan(target_return)},
      {"train_episodes", double(tracker_return.count())},
      {"val_ar_mean", val.ar.mean()},
      {"val_ar_std", val.ar.std()},
      {"val_el_mean", val.el.mean()},
      {"val_el_std", val.el.std()},
      {"val_success_rate", val.success.mean()},
      {"physics_warnings", double(physics_warnings_.exchange(0))},
      {"best", best ? 1.0 : 0.0},
  };
  std::map<std::string, double> pool_values;
  if (load_) pool_values["pool_episodes"] = double(pool_episodes);
  std::vector<std::string> row;
  for (const std::string& column : metrics_columns(load_ != nullptr)) {
    if (auto it = values.find(column); it != values.end()) {
      row.push_back(format_number(it->second));
    } else if (auto p = pool_values.find(column); p != pool_values.end()) {
      row.push_back(format_number(p->second));
    } else {
      auto st = statistics.find(column);
      row.push_back(format_number(st == statistics.end() ? NAN : mean_or_nan(st->second)));
    }
  }
  try {
    metrics_->write(row);
  } catch (...) {
    roll_back();
    throw;
  }
  if (linked) fs::remove(previous, ec);
  snap.reset();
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
  progress_line(true);
  if (!failure_.empty()) throw Error(failure_);
  // Workers may count past the budget before they see it; a run resumed past its budget
  // (stopped early, continued with a smaller one) did no update here at all.
  const int64_t done = std::max(start_.global_updates, std::min(updates_.load(), budget));
  if (done >= budget) {
    // No worker reached the final validation: do it, so best.ckpt and metrics.csv end here.
    if (last_validated_ < done) validate(done);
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

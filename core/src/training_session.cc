#include "advat/training_session.h"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <thread>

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

}  // namespace

const std::vector<std::string>& metrics_columns() {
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
  return columns;
}

std::unique_ptr<Policy> TrainingSnapshot::target_policy() const {
  throw Error("this learner's snapshots hold no learned target to validate");
}

std::string snapshot_path(const std::string& out_dir, int64_t update) {
  return (fs::path(out_dir) / "snapshots" / fmt::format("u{:010d}.ckpt", update)).string();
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

void TrainingSession::count_episode(const EpisodeStats& finished_episode) {
  std::lock_guard<std::mutex> lock(stats_mutex_);
  train_tracker_return_.add(finished_episode.tracker_return);
  train_target_return_.add(finished_episode.target_return);
}

void TrainingSession::finish_update(int64_t update, const EpisodeStats* finished_episode) {
  if (finished_episode) count_episode(*finished_episode);
  const int64_t every = run_.validation_every;
  if ((every > 0 && update % every == 0) || update == run_.global_updates) validate(update);
  if (run_.snapshot_every > 0 && update % run_.snapshot_every == 0) keep_snapshot(update);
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
  snap->save((fs::path(run_.out_dir) / "last.ckpt").string(), p);
  last_val_ar_ = val.ar.mean();
  last_val_el_ = val.el.mean();
  validated_once_ = true;

  RunningStat tracker_return, target_return;
  std::map<std::string, RunningStat> statistics;
  {
    std::lock_guard<std::mutex> s(stats_mutex_);
    std::swap(tracker_return, train_tracker_return_);
    std::swap(target_return, train_target_return_);
    std::swap(statistics, statistics_);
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
  std::vector<std::string> row;
  for (const std::string& column : metrics_columns()) {
    if (auto it = values.find(column); it != values.end()) {
      row.push_back(format_number(it->second));
    } else {
      auto st = statistics.find(column);
      row.push_back(format_number(st == statistics.end() ? NAN : mean_or_nan(st->second)));
    }
  }
  metrics_->write(row);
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
  const std::string metrics_path = (fs::path(run_.out_dir) / "metrics.csv").string();
  metrics_ = std::make_unique<CsvWriter>(metrics_path, metrics_columns(), run_.resume);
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

// The A3C learner end to end on the 2D grid: shared Adam, checkpoints (round trip and every
// kind of damage), determinism of a 1-worker training, divergence handling, resume.
#include <fmt/format.h>
#include <gtest/gtest-spi.h>
#include "file_size_limit.h"
#include <gtest/gtest.h>
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <mutex>

#include "a3c/checkpoint.h"
#include "a3c/learner_common.h"
#include "a3c/learner_test_util.h"
#include "a3c/shared_adam.h"
#include "advat/build.h"
#include "advat/config.h"
#include "advat/csv.h"
#include "advat/error.h"
#include "advat/learner.h"
#include "advat/registry.h"
#include "advat/rng.h"
#include "advat/training_session.h"
#include "csv_docs.h"

namespace advat::a3c {
namespace {
namespace fs = std::filesystem;

using namespace learner_test;

std::string read_all(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

TEST(SharedAdam, MatchesHandComputedAmsgradStep) {
  SharedParams s(2);
  s.params = {1.0f, -2.0f};
  AdamConfig c;  // lr 1e-3, betas (0.9, 0.999), eps 1e-3, amsgrad
  const float g[2] = {0.5f, -4.0f};
  float grads[2] = {g[0], g[1]};
  s.adam_update(grads, c);
  EXPECT_EQ(grads[0], 0.f);  // zeroed for the next rollout
  EXPECT_EQ(grads[1], 0.f);
  // t = 1: m = 0.1 g, v = 0.001 g^2, step = lr * sqrt(1 - 0.999) / (1 - 0.9).
  for (int i = 0; i < 2; ++i) {
    double m = 0.1 * g[i], v = 0.001 * g[i] * g[i];
    double step = 1e-3 * std::sqrt(0.001) / 0.1;
    double expected = (i == 0 ? 1.0 : -2.0) - step * m / (std::sqrt(v) + 1e-3);
    EXPECT_NEAR(s.params[i], expected, 1e-6);
    EXPECT_NEAR(s.vmax[i], v, 1e-4 * v);  // float: 1 - 0.999f is not exactly 0.001
  }
  EXPECT_EQ(s.step.load(), 1);
  // AMSGrad keeps the largest second moment: a zero gradient leaves vmax where it was.
  float zero[2] = {0, 0};
  const float v_before = s.vmax[1];
  s.adam_update(zero, c);
  EXPECT_EQ(s.vmax[1], v_before);
}

TEST(SharedAdam, ScaledGradientStepsAsTheGradientScaledBeforehand) {
  SharedParams a(3), b(3);
  a.params = b.params = {1.0f, -2.0f, 0.25f};
  AdamConfig c;
  float g[3] = {0.5f, -4.0f, 3.0f}, scaled[3];
  const float scale = 0.37f;
  for (int i = 0; i < 3; ++i) scaled[i] = g[i] * scale;
  for (int t = 0; t < 2; ++t) {  // twice, so that m and v carry over
    float ga[3] = {g[0], g[1], g[2]}, gb[3] = {scaled[0], scaled[1], scaled[2]};
    a.adam_update(ga, c, scale);
    b.adam_update(gb, c);
  }
  EXPECT_EQ(a.params, b.params);  // bit for bit
  EXPECT_EQ(a.vmax, b.vmax);
}

Checkpoint sample_checkpoint() {
  Checkpoint c;
  c.global_updates = 123;
  c.env_steps = 4567;
  c.best_validation_ar = 42.5;
  c.config["learner"]["name"] = "a3c";
  AgentCheckpoint a;
  a.role = "tracker";
  a.network_yaml = "encoder: []\nlstm: 4\n";
  a.observation = {1, 13, 13};
  a.num_actions = 4;
  a.params = {1, 2, 3}, a.m = {0.1f, 0.2f, 0.3f}, a.v = {4, 5, 6}, a.vmax = {7, 8, 9};
  a.adam_step = 99;
  c.agents.push_back(a);
  return c;
}

TEST(Checkpoint, RoundTripsEverything) {
  auto dir = temp_dir("ckpt");
  const std::string path = (dir / "a.ckpt").string();
  save_checkpoint(path, sample_checkpoint());
  Checkpoint c = load_checkpoint(path);
  EXPECT_EQ(c.global_updates, 123);
  EXPECT_EQ(c.env_steps, 4567);
  EXPECT_DOUBLE_EQ(c.best_validation_ar, 42.5);
  EXPECT_EQ(c.config["learner"]["name"].as<std::string>(), "a3c");
  ASSERT_NE(c.find("tracker"), nullptr);
  EXPECT_EQ(c.find("target"), nullptr);
  const AgentCheckpoint& a = *c.find("tracker");
  EXPECT_EQ(a.params, (FloatVec{1, 2, 3}));
  EXPECT_EQ(a.vmax, (FloatVec{7, 8, 9}));
  EXPECT_EQ(a.adam_step, 99);
  EXPECT_EQ(a.observation, (Shape{1, 13, 13}));
  EXPECT_EQ(a.network_yaml, "encoder: []\nlstm: 4\n");
  fs::remove_all(dir);
}

void expect_error(const std::string& path, const std::string& fragment) {
  try {
    load_checkpoint(path);
    FAIL() << "expected an error containing '" << fragment << "'";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

TEST(Checkpoint, DamageIsReportedPrecisely) {
  auto dir = temp_dir("damage");
  const std::string good = (dir / "good.ckpt").string();
  save_checkpoint(good, sample_checkpoint());
  const std::string bytes = read_all(good);

  expect_error((dir / "missing.ckpt").string(), "no such checkpoint");

  const std::string truncated = (dir / "truncated.ckpt").string();
  write(truncated, bytes.substr(0, bytes.size() - 20));
  expect_error(truncated, "truncated");

  std::string flipped = bytes;
  flipped[flipped.size() - 12] ^= 0x40;  // inside the weights
  const std::string corrupt = (dir / "corrupt.ckpt").string();
  write(corrupt, flipped);
  expect_error(corrupt, "checksum");

  const std::string other = (dir / "other.ckpt").string();
  write(other, "this is some other file entirely");
  expect_error(other, "not an advat checkpoint");

  std::string future = bytes;
  future[8] = 7;  // format version
  const std::string newer = (dir / "newer.ckpt").string();
  write(newer, future);
  expect_error(newer, "format v7");
  fs::remove_all(dir);
}

// Seen writing tests/fuzz/checkpoint_fuzz: a header declaring 10^12 weights made the reader
// allocate them (4 TB) before it looked at the file's size. It is refused as truncated,
// with nothing allocated, whatever the checksum says.
TEST(Checkpoint, HugeWeightCountIsRefusedBeforeAllocating) {
  auto dir = temp_dir("huge");
  const std::string good = (dir / "good.ckpt").string();
  save_checkpoint(good, sample_checkpoint());
  const std::string bytes = read_all(good);
  uint64_t header_len = 0;
  std::memcpy(&header_len, bytes.data() + 12, sizeof header_len);
  std::string header = bytes.substr(20, header_len);
  const size_t at = header.find("num_params: 3");
  ASSERT_NE(at, std::string::npos) << header;
  header.replace(at, 13, "num_params: 1000000000000");
  const uint64_t new_len = header.size();
  std::string huge = bytes.substr(0, 12);
  huge.append(reinterpret_cast<const char*>(&new_len), sizeof new_len);
  huge += header + bytes.substr(20 + header_len);
  const std::string path = (dir / "huge.ckpt").string();
  write(path, huge);
  expect_error(path, "truncated checkpoint (its header declares 1000000000000 weights");
  fs::remove_all(dir);
}

// A small AD-VAT or baseline training config in dir; returns its path.
std::string write_config(const fs::path& dir, const std::string& target_block, int64_t updates,
                         const std::string& reward = "pzr") {
  write(dir / "train_scenario.yaml",
        "world: {name: gridworld, map: block}\n"
        "reward: {name: " +
            reward +
            "}\n"
            "tracker: {policy: a3c, network: tracker_2d}\n"
            "target: " +
            target_block +
            "\n"
            "episode: {max_steps: 60}\n");
  write(dir / "val_scenario.yaml",
        "world: {name: gridworld, map: block}\n"
        "reward: {name: pzr}\n"
        "tracker: {policy: oracle}\n"
        "target: {policy: navigator}\n"
        "episode: {max_steps: 60}\n");
  write(dir / "train.yaml",
        "scenario: train_scenario.yaml\n"
        "learner: {name: a3c, workers: 1, global_updates: " +
            std::to_string(updates) +
            ", seed: 7, progress_seconds: 1000}\n"
            "validation: {scenario: val_scenario.yaml, episodes: 3, every: 20}\n");
  return (dir / "train.yaml").string();
}

TEST(A3cTraining, OneWorkerSameSeedGivesIdenticalMetrics) {
  auto dir = temp_dir("determinism");
  const std::string cfg = write_config(dir, "{policy: a3c}", 60);
  train_into(cfg, dir / "a");
  train_into(cfg, dir / "b");
  auto a = metrics_without_time(dir / "a"), b = metrics_without_time(dir / "b");
  ASSERT_EQ(a.size(), 4u);  // header + validations at updates 20, 40, 60
  EXPECT_EQ(a, b);
  EXPECT_EQ(a[0][0], "global_updates");
  EXPECT_EQ(a[3][0], "60");
  EXPECT_TRUE(fs::exists(dir / "a" / "best.ckpt"));
  Checkpoint last = load_checkpoint((dir / "a" / "last.ckpt").string());
  EXPECT_EQ(last.global_updates, 60);
  ASSERT_NE(last.find("target"), nullptr) << "an AD-VAT run checkpoints the learning target";
  EXPECT_TRUE(last.find("target")->tracker_aware);
  EXPECT_TRUE(last.find("target")->trp);
  // A different seed gives a different run.
  train_into(cfg, dir / "c", false, {"learner.seed=8"});
  EXPECT_NE(metrics_without_time(dir / "c"), a);
  fs::remove_all(dir);
}

TEST(A3cTraining, WarmStartBeginsFromTheCheckpointsWeights) {
  auto dir = temp_dir("warm_start");
  const std::string nav = write_config(dir, "{policy: navigator}", 20);
  train_into(nav, dir / "source");
  const std::string ckpt = (dir / "source" / "best.ckpt").string();
  const FloatVec weights = load_checkpoint(ckpt).find("tracker")->params;
  const AdamConfig adam;
  const auto warm =
      make_learning_agents(load_train_config(nav, {"learner.warm_start=" + ckpt}), adam);
  ASSERT_EQ(warm.size(), 1u);
  EXPECT_EQ(warm[0]->shared->params, weights);
  EXPECT_EQ(warm[0]->shared->step.load(), 0) << "the optimiser starts afresh";
  EXPECT_NE(make_learning_agents(load_train_config(nav, {}), adam)[0]->shared->params, weights);
  // An AD-VAT run's target has no weights in a tracker's checkpoint.
  try {
    make_learning_agents(
        load_train_config(write_config(dir, "{policy: a3c}", 20), {"learner.warm_start=" + ckpt}),
        adam);
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("holds no target"), std::string::npos) << e.what();
  }
}

// Several Hogwild workers on one set of shared weights: the run reaches its update count, its
// validations and checkpoints are whole, and the weights learned stay finite. (The TSan
// build runs this with the shared Adam step suppressed, .ci/tsan.supp: everything else the
// workers share must be synchronised; CI does not run it there yet, too slow at this size.)
TEST(A3cTraining, SeveralWorkersShareTheWeightsAndFinishTheRun) {
  auto dir = temp_dir("hogwild");
  const std::string cfg = write_config(dir, "{policy: a3c}", 60);
  train_into(cfg, dir / "a", false, {"learner.workers=3"});
  const auto rows = metrics_without_time(dir / "a");
  ASSERT_EQ(rows.size(), 4u);  // header + validations at updates 20, 40, 60
  EXPECT_EQ(rows[3][0], "60");
  Checkpoint last = load_checkpoint((dir / "a" / "last.ckpt").string());
  EXPECT_EQ(last.global_updates, 60);
  ASSERT_NE(last.find("tracker"), nullptr);
  for (float w : last.find("tracker")->params) ASSERT_TRUE(std::isfinite(w));
  fs::remove_all(dir);
}

// Hogwild at a size ThreadSanitizer runs in seconds (.ci/run): two workers, tiny networks for
// a learning tracker and target, 40 short rollouts and two validations, so that the lock-free Adam
// steps race each other and the validations' snapshots (without .ci/tsan.supp TSan reports
// SharedParams::adam_update's race here). Every other race fails the TSan build.
TEST(A3cTraining, HogwildTinyNetworksTwoWorkers) {
  auto dir = temp_dir("hogwild_tiny");
  write(dir / "tiny.yaml",
        "encoder:\n  - {conv: 4, kernel: 3, stride: 2}\n  - relu\n  - {fc: 8}\nlstm: 8\n");
  const std::string net = (dir / "tiny.yaml").string();
  const std::string cfg = write_config(dir, "{policy: a3c, network: " + net + "}", 40);
  train_into(cfg, dir / "a", false,
             {"learner.workers=2", "learner.rollout_steps=5", "validation.every=20",
              "validation.episodes=1", "tracker.network=" + net, "episode.max_steps=30"});
  const auto rows = metrics_without_time(dir / "a");
  // Validations at updates 20 and 40; the one at 20 is dropped when a worker is overtaken
  // (TrainingSession.AnOvertakenValidationIsDropped), which TSan's slow threads make likely.
  ASSERT_GE(rows.size(), 2u);
  ASSERT_LE(rows.size(), 3u);
  if (rows.size() == 3) {
    EXPECT_EQ(rows[1][0], "20");
  }
  EXPECT_EQ(rows.back()[0], "40");
  Checkpoint last = load_checkpoint((dir / "a" / "last.ckpt").string());
  EXPECT_EQ(last.global_updates, 40);
  for (const char* role : {"tracker", "target"}) {
    ASSERT_NE(last.find(role), nullptr) << role;
    for (float w : last.find(role)->params) ASSERT_TRUE(std::isfinite(w)) << role;
  }
  fs::remove_all(dir);
}

// A snapshot that plays the tracker still and saves only its progress, for driving a
// TrainingSession by hand.
class StillSnapshot : public TrainingSnapshot {
 public:
  std::unique_ptr<Policy> tracker_policy() const override {
    struct Still : Policy {
      int act(const PolicyInput&, Rng&) override { return 0; }
    };
    return std::make_unique<Still>();
  }
  void save(const std::string& path, const TrainingProgress& p) const override {
    write(path, std::to_string(p.global_updates));
  }
};

// A run of `updates` updates against the navigator for driving a TrainingSession by hand,
// validated every 2 updates with `episodes` episodes, its output in DIR/run.
TrainRun session_run(const fs::path& dir, int updates, int episodes) {
  TrainRun run = load_train_config(write_config(dir, "{policy: navigator}", updates),
                                   {"validation.every=2", fmt::format("validation.episodes={}", episodes)});
  run.out_dir = (dir / "run").string();
  fs::create_directories(run.out_dir);
  return run;
}

// A StillSnapshot that logs each save as "<file name>:<update>" (validations save from the
// session's validation thread).
class LoggingSnapshot : public StillSnapshot {
 public:
  struct Log {
    std::mutex mutex;
    std::vector<std::string> saves;
  };
  explicit LoggingSnapshot(Log& log) : log_(log) {}
  void save(const std::string& path, const TrainingProgress& p) const override {
    StillSnapshot::save(path, p);
    std::lock_guard<std::mutex> lock(log_.mutex);
    log_.saves.push_back(fs::path(path).filename().string() + ":" +
                         std::to_string(p.global_updates));
  }

 private:
  Log& log_;
};

// Two workers' updates finishing out of order: update 2 (a validation point) finishes after
// update 4 was validated. Its validation is dropped, so metrics.csv stays in update order,
// last.ckpt never moves back and the final validation is not repeated.
TEST(TrainingSession, AnOvertakenValidationIsDropped) {
  auto dir = temp_dir("overtaken_validation");
  TrainRun run = session_run(dir, 4, 1);
  LoggingSnapshot::Log log;
  TrainingSession session(run, [&] { return std::make_unique<LoggingSnapshot>(log); });
  session.run_workers([&](int) {
    std::vector<int64_t> u;
    for (int i = 0; i < 4; ++i) u.push_back(session.claim_update(1));
    ASSERT_EQ(u, (std::vector<int64_t>{1, 2, 3, 4}));
    for (int64_t update : {u[0], u[3], u[1], u[2]}) session.finish_update(update, nullptr);
  });
  const auto rows = metrics_without_time(run.out_dir);
  ASSERT_EQ(rows.size(), 2u);  // header + the validation at 4; the one at 2 was overtaken
  EXPECT_EQ(rows[1][0], "4");
  EXPECT_EQ(log.saves, (std::vector<std::string>{"best.ckpt:4", "last.ckpt:4"}));
  fs::remove_all(dir);
}

// A validation runs on the session's validation thread while the worker that asked for it
// trains on (update 3 is claimed while the validation at 2 plays); the next validation
// waits for it, so every row is written, in update order, with the training counters of
// its snapshot's moment.
TEST(TrainingSession, WorkersTrainOnWhileASnapshotIsValidated) {
  auto dir = temp_dir("async_validation");
  TrainRun run = session_run(dir, 6, 1);
  LoggingSnapshot::Log log;
  std::mutex gate_mutex;
  std::condition_variable gate;
  bool validating = false, release = false;
  // The snapshot's tracker blocks its first episode until the worker has gone on to the
  // next update: a validation that held the worker up would never be released.
  class GatedSnapshot : public LoggingSnapshot {
   public:
    GatedSnapshot(Log& log, std::function<void()> on_play)
        : LoggingSnapshot(log), on_play_(std::move(on_play)) {}
    std::unique_ptr<Policy> tracker_policy() const override {
      struct Gated : Policy {
        std::function<void()> on_play;
        bool first = true;
        int act(const PolicyInput&, Rng&) override {
          if (std::exchange(first, false)) on_play();
          return 0;
        }
      };
      auto p = std::make_unique<Gated>();
      p->on_play = on_play_;
      return p;
    }

   private:
    std::function<void()> on_play_;
  };
  bool released_during_validation = false;
  TrainingSession session(run, [&] {
    return std::make_unique<GatedSnapshot>(log, [&] {
      std::unique_lock<std::mutex> lock(gate_mutex);
      if (std::exchange(validating, true)) return;  // only the first validation waits
      gate.notify_all();
      // A validation that held its worker up times out here instead of hanging the test.
      released_during_validation =
          gate.wait_for(lock, std::chrono::seconds(20), [&] { return release; });
    });
  });
  std::vector<int64_t> claimed_while_validating;
  session.run_workers([&](int) {
    for (int64_t u; (u = session.claim_update(1)) != 0;) {
      EpisodeStats e;
      e.tracker_return = double(u);
      session.finish_update(u, &e);
      if (u == 2) {
        std::unique_lock<std::mutex> lock(gate_mutex);
        gate.wait(lock, [&] { return validating; });
        claimed_while_validating.push_back(session.claim_update(1));  // update 3
        release = true;
        gate.notify_all();
        lock.unlock();
        e.tracker_return = 3;
        session.finish_update(3, &e);
      }
    }
  });
  EXPECT_TRUE(released_during_validation);
  EXPECT_EQ(claimed_while_validating, (std::vector<int64_t>{3}));
  const CsvTable t((fs::path(run.out_dir) / "metrics.csv").string());
  ASSERT_EQ(t.size(), 4u);  // header + validations at 2, 4, 6
  const size_t u = t.column("global_updates", ""), r = t.column("train_tracker_return", "");
  EXPECT_EQ(t.field(1, u), "2");
  EXPECT_EQ(t.field(2, u), "4");
  EXPECT_EQ(t.field(3, u), "6");
  // Row 2 counts the episodes of updates 1-2; row 4 those of 3-4 (3 finished during the
  // validation at 2, so after its snapshot).
  EXPECT_EQ(std::stod(t.field(1, r)), 1.5);
  EXPECT_EQ(std::stod(t.field(2, r)), 3.5);
  EXPECT_EQ(std::stod(t.field(3, r)), 5.5);
  std::lock_guard<std::mutex> lock(log.mutex);
  EXPECT_EQ(log.saves.back(), "last.ckpt:6");
  fs::remove_all(dir);
}

// Validation keeps one match for the run and seats each snapshot in it, validating from
// whichever worker reaches the point. The same weights must score the same every time:
// the kept match may carry nothing from one validation to the next.
TEST(TrainingSession, EveryValidationOfTheSameWeightsScoresTheSame) {
  auto dir = temp_dir("kept_validation_match");
  TrainRun run = session_run(dir, 6, 3);
  run.workers = 2;
  class RandomTrackerSnapshot : public StillSnapshot {
   public:
    std::unique_ptr<Policy> tracker_policy() const override {
      struct Random : Policy {
        int act(const PolicyInput&, Rng& rng) override { return int(rng.uniform_int(uint64_t{3})); }
      };
      return std::make_unique<Random>();
    }
  };
  TrainingSession session(run, [] { return std::make_unique<RandomTrackerSnapshot>(); });
  std::atomic<int> turn{0};  // worker 0 validates at 2, worker 1 at 4 and 6
  session.run_workers([&](int w) {
    while (turn.load() != w) std::this_thread::yield();
    const int n = w == 0 ? 2 : 4;
    for (int i = 0; i < n; ++i) session.finish_update(session.claim_update(1), nullptr);
    turn = w + 1;
  });
  const auto rows = metrics_without_time(run.out_dir);
  ASSERT_EQ(rows.size(), 4u);  // header + 2, 4, 6
  const auto column = [&](const std::string& name) {
    return size_t(std::find(rows[0].begin(), rows[0].end(), name) - rows[0].begin());
  };
  const size_t ar = column("val_ar_mean"), el = column("val_el_mean");
  ASSERT_LT(el, rows[0].size());
  for (size_t i : {2u, 3u}) {
    EXPECT_EQ(rows[i][ar], rows[1][ar]) << "validation " << i;
    EXPECT_EQ(rows[i][el], rows[1][el]) << "validation " << i;
  }
  fs::remove_all(dir);
}

using testing::FileSizeLimit;

// A validation whose metrics row cannot be written leaves last.ckpt at the previous
// validation: a resume starting after the lost row would never write it. Here the row fails
// (metrics.csv padded past a file-size limit the checkpoints stay under) and the rerun after
// the limit is gone writes it.
TEST(A3cTraining, LastCheckpointDoesNotGetAheadOfAMetricsRowThatFailed) {
  auto dir = temp_dir("row_fails");
  write(dir / "tiny.yaml", "encoder:\n  - {conv: 4, kernel: 3, stride: 2}\n  - {fc: 8}\n");
  const std::string net = (dir / "tiny.yaml").string();
  const std::string cfg = write_config(dir, "{policy: navigator}", 20);
  const std::vector<std::string> small = {"tracker.network=" + net, "learner.rollout_steps=5",
                                          "validation.every=10", "validation.episodes=1"};
  const fs::path out = dir / "a";
  train_into(cfg, out, false, small);
  const fs::path metrics = out / "metrics.csv", last = out / "last.ckpt";
  // Copies of the first row in front make metrics.csv larger than a checkpoint.
  auto rows = read_csv(metrics.string());
  ASSERT_EQ(rows.size(), 3u);
  std::string text = read_all(metrics);
  const size_t header_end = text.find('\n') + 1;
  const std::string first = text.substr(header_end, text.find('\n', header_end) + 1 - header_end);
  std::string padding;
  while (padding.size() < fs::file_size(last) + 4096) padding += first;
  text.insert(header_end, padding);
  write(metrics, text);
  const std::string last_before = read_all(last);
  auto resumed = small;
  resumed.push_back("learner.global_updates=30");
  {
    FileSizeLimit limit(fs::file_size(metrics) + 8);
    std::string error;
    try {
      train_into(cfg, out, true, resumed);
    } catch (const Error& e) {
      error = e.what();
    }
    EXPECT_NE(error.find(metrics.string() + ": write failed: File too large"), std::string::npos)
        << error;
  }
  EXPECT_EQ(read_all(metrics), text) << "no part of the failed row is kept";
  EXPECT_TRUE(read_all(last) == last_before) << "last.ckpt is no longer the one of update 20";
  EXPECT_FALSE(fs::exists(out / "last.ckpt.prev"));
  train_into(cfg, out, true, resumed);
  const auto after = read_csv(metrics.string());
  EXPECT_EQ(after.back()[0], "30");
  EXPECT_EQ(load_checkpoint(last.string()).global_updates, 30);
  fs::remove_all(dir);
}

fs::path g_header_only;  // EXPECT_NONFATAL_FAILURE cannot see local variables

TEST(A3cTraining, MetricsColumnFailsOnAFileWithoutRows) {
  g_header_only = temp_dir("header_only");
  fs::create_directories(g_header_only);
  std::ofstream(g_header_only / "metrics.csv") << "global_updates,physics_warnings\n";
  EXPECT_NONFATAL_FAILURE(metrics_column(g_header_only, "physics_warnings"), "has no rows");
  fs::remove_all(g_header_only);
}

TEST(A3cTraining, MetricsRecordEachLearnersEntropyAndValueLoss) {
  auto dir = temp_dir("diagnostics");
  train_into(write_config(dir, "{policy: a3c}", 40), dir / "advat");
  train_into(write_config(dir, "{policy: navigator}", 40), dir / "nav");
  const double max_entropy = std::log(4.0);  // 4 grid actions
  for (const char* run : {"advat", "nav"})
    for (double h : metrics_column(dir / run, "tracker_entropy")) {
      EXPECT_GT(h, 0.5 * max_entropy) << run << ": a fresh policy is nearly uniform";
      EXPECT_LE(h, max_entropy + 1e-9) << run;
    }
  for (double h : metrics_column(dir / "advat", "target_entropy")) {
    EXPECT_GT(h, 0.5 * max_entropy);
    EXPECT_LE(h, max_entropy + 1e-9);
  }
  for (const char* col : {"tracker_value_loss", "target_value_loss"})
    for (double l : metrics_column(dir / "advat", col)) EXPECT_GT(l, 0) << col;
  for (const char* col : {"target_entropy", "target_value_loss"})
    for (double x : metrics_column(dir / "nav", col))
      EXPECT_TRUE(std::isnan(x)) << col << " of a scripted target";
  for (const char* run : {"advat", "nav"})
    for (double x : metrics_column(dir / run, "physics_warnings")) EXPECT_EQ(x, 0) << run;
  fs::remove_all(dir);
}

TEST(A3cTraining, ResumeContinuesCountersAndAppendsMetrics) {
  auto dir = temp_dir("resume");
  const std::string cfg = write_config(dir, "{policy: navigator}", 40);
  train_into(cfg, dir / "run");
  train_into(cfg, dir / "run", /*resume=*/true, {"learner.global_updates=80"});
  auto rows = read_csv((dir / "run" / "metrics.csv").string());
  ASSERT_EQ(rows.size(), 5u);  // header + 20, 40, then 60, 80
  EXPECT_EQ(rows[4][0], "80");
  EXPECT_EQ(load_checkpoint((dir / "run" / "last.ckpt").string()).global_updates, 80);
  EXPECT_EQ(load_checkpoint((dir / "run" / "last.ckpt").string()).find("target"), nullptr)
      << "a scripted target has nothing to checkpoint";
  fs::remove_all(dir);
}

// Scores normally for a while, then NaN: divergence must stop the run with a message that
// names the agent and the update, and keep the finished results.
class NanLater : public RewardShape {
 public:
  JointReward operator()(const Relation& rel) const override {
    if (++calls_ > 1000) return {NAN, NAN};
    return {1.0 - rel.rho / 6.0, rel.rho / 6.0 - 1.0};
  }
  double bound() const override { return 1.0; }
  mutable int calls_ = 0;
};

TEST(A3cTraining, NanStopsWithAClearMessageAndKeepsResults) {
  Registry::global().rewards.add(RewardEntry{
      "nan_later", "test only", {}, nullptr, [](const Params&) -> std::unique_ptr<RewardShape> {
        return std::make_unique<NanLater>();
      }});
  auto dir = temp_dir("nan");
  const std::string cfg = write_config(dir, "{policy: navigator}", 500, "nan_later");
  try {
    train_into(cfg, dir / "run");
    FAIL() << "training on NaN rewards must fail";
  } catch (const Error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("tracker"), std::string::npos) << msg;
    EXPECT_NE(msg.find("NaN"), std::string::npos) << msg;
    EXPECT_NE(msg.find("global update"), std::string::npos) << msg;
  }
  // 1000 good steps is at least 50 updates: validations at 20 and 40 finished and stay.
  auto rows = read_csv((dir / "run" / "metrics.csv").string());
  EXPECT_GE(rows.size(), 3u);
  Checkpoint last = load_checkpoint((dir / "run" / "last.ckpt").string());
  for (float x : last.find("tracker")->params) ASSERT_TRUE(std::isfinite(x));
  fs::remove_all(dir);
}

TEST(A3cPolicy, CheckpointErrorsAreClear) {
  auto dir = temp_dir("policy");
  const std::string cfg = write_config(dir, "{policy: navigator}", 20);
  train_into(cfg, dir / "run");
  const std::string ckpt = (dir / "run" / "best.ckpt").string();
  // Plays in eval with the learned weights.
  Scenario s = load_scenario((dir / "val_scenario.yaml").string(),
                             {"tracker.policy=a3c", "tracker.checkpoint=" + ckpt});
  auto m = make_match(s);
  EXPECT_GT(m->play_episode(1).length, 0);
  // The checkpoint trained no target.
  Scenario t = load_scenario((dir / "val_scenario.yaml").string(),
                             {"target.policy=a3c", "target.checkpoint=" + ckpt});
  EXPECT_THROW(make_match(t), Error);
  // A world with other observations does not fit the network.
  Scenario o =
      load_scenario((dir / "val_scenario.yaml").string(),
                    {"tracker.policy=a3c", "tracker.checkpoint=" + ckpt, "world.encoding=onehot"});
  try {
    make_match(o);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("expects 1x13x13"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

// A best response (advat exploit): the target learns against a frozen checkpoint tracker.
// The tracker's weights are never touched or written; validation measures the target
// against that tracker, and the best checkpoint is the one with the lowest tracker AR.
class FrozenTrackerTraining : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = temp_dir("frozen");
    fs::create_directories(dir_ / "cfg_tracker");
    fs::create_directories(dir_ / "cfg_target");
    tracker_cfg_ = write_config(dir_ / "cfg_tracker", "{policy: navigator}", 20);
    train_into(tracker_cfg_, dir_ / "tracker");
    frozen_ = (dir_ / "tracker" / "best.ckpt").string();
  }
  void TearDown() override { fs::remove_all(dir_); }
  // 120 updates of a learning target against the frozen tracker, validated every 20.
  void train_best_response(const fs::path& out) {
    const std::string cfg = write_config(dir_ / "cfg_target", "{policy: a3c}", 120);
    train_into(
        cfg, out, false,
        {"tracker.checkpoint=" + frozen_, "validation.opponent=training", "validation.every=20"});
  }
  fs::path dir_;
  std::string tracker_cfg_, frozen_;
};

TEST_F(FrozenTrackerTraining, TrackerWeightsStayBitIdentical) {
  const std::string before = read_all(frozen_);
  const FloatVec weights = load_checkpoint(frozen_).find("tracker")->params;
  train_best_response(dir_ / "br");
  EXPECT_EQ(read_all(frozen_), before) << "the frozen tracker's checkpoint changed";
  EXPECT_EQ(load_checkpoint(frozen_).find("tracker")->params, weights);
  // Nothing of the tracker is written as if it had learned: the run keeps only the target.
  for (const char* f : {"best.ckpt", "last.ckpt"}) {
    const Checkpoint c = load_checkpoint((dir_ / "br" / f).string());
    EXPECT_EQ(c.find("tracker"), nullptr) << f;
    ASSERT_NE(c.find("target"), nullptr) << f;
    EXPECT_EQ(c.agents.size(), 1u) << f;
  }
  const auto rows = read_csv((dir_ / "br" / "metrics.csv").string());
  const auto& h = rows[0];
  const size_t entropy = size_t(std::find(h.begin(), h.end(), "tracker_entropy") - h.begin());
  for (size_t r = 1; r < rows.size(); ++r) EXPECT_EQ(rows[r][entropy], "nan") << "row " << r;
}

TEST_F(FrozenTrackerTraining, BestCheckpointIsTheLowestValidationAr) {
  train_best_response(dir_ / "br");
  const auto rows = read_csv((dir_ / "br" / "metrics.csv").string());
  ASSERT_EQ(rows.size(), 7u);  // validations at 20, 40, ..., 120
  const auto& h = rows[0];
  auto col = [&](const char* name) {
    return size_t(std::find(h.begin(), h.end(), name) - h.begin());
  };
  const size_t ar = col("val_ar_mean"), best = col("best"), updates = col("global_updates");
  double lowest = INFINITY, highest = -INFINITY;
  int64_t lowest_at = 0;
  for (size_t r = 1; r < rows.size(); ++r) {
    const double v = std::stod(rows[r][ar]);
    EXPECT_EQ(rows[r][best], v < lowest ? "1" : "0") << "row " << r << ": best marks a new minimum";
    if (v < lowest) lowest = v, lowest_at = std::stoll(rows[r][updates]);
    highest = std::max(highest, v);
  }
  ASSERT_LT(lowest, highest) << "every validation alike: the test could not tell min from max";
  const Checkpoint c = load_checkpoint((dir_ / "br" / "best.ckpt").string());
  EXPECT_EQ(c.global_updates, lowest_at);
  EXPECT_DOUBLE_EQ(c.best_validation_ar, lowest);
}

TEST_F(FrozenTrackerTraining, NeedsValidationAgainstTheFrozenTracker) {
  const std::string cfg = write_config(dir_ / "cfg_target", "{policy: a3c}", 20);
  try {
    train_into(cfg, dir_ / "br", false, {"tracker.checkpoint=" + frozen_});
    FAIL() << "a frozen tracker validated against the validation scenario's oracle";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("validation.opponent=training"), std::string::npos)
        << e.what();
  }
  try {
    train_into(tracker_cfg_, dir_ / "none", false,
               {"tracker.checkpoint=" + frozen_, "validation.opponent=training"});
    FAIL() << "neither agent learns";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("nothing to train"), std::string::npos) << e.what();
  }
}

// Without learner.opponent_pool a training is what it was before pools existed: this run's
// metrics were recorded by the build before them (commit 66554bb, x86-64-v4), with
// write_config(dir, "{policy: a3c}", 60) and the wall-clock column dropped.
TEST(A3cTraining, WithoutAPoolMetricsAreThoseOfTheBuildBeforePools) {
  if (std::string(build_info().isa) != "x86-64-v4")
    GTEST_SKIP() << "the recorded metrics are of an x86-64-v4 build; this one is "
                 << build_info().isa;
  auto dir = temp_dir("prepool");
  train_into(write_config(dir, "{policy: a3c}", 60), dir / "a");
  EXPECT_EQ(metrics_without_time(dir / "a"),
            read_csv("plugins/a3c/testdata/advat_seed7_u60_metrics.csv"));
  EXPECT_FALSE(fs::exists(dir / "a" / "pool"));
  fs::remove_all(dir);
}

int64_t sum_from(const std::vector<double>& v, size_t from) {
  double s = 0;
  for (size_t i = from; i < v.size(); ++i) s += v[i];
  return int64_t(s);
}

TEST(OpponentPool, EpisodesMeetPoolSnapshotsInTheShareAsked) {
  auto dir = temp_dir("pool_share");
  const std::string cfg = write_config(dir, "{policy: a3c}", 300);
  // latest_share 0: every episode that starts once the pool has a snapshot meets one. The
  // first snapshot enters at update 20, after the first row.
  train_into(cfg, dir / "all", false, {pool_override(2, 20, 0)});
  const auto pool = metrics_column(dir / "all", "pool_episodes");
  const auto episodes = metrics_column(dir / "all", "train_episodes");
  ASSERT_EQ(pool.size(), 15u);
  EXPECT_EQ(pool[0], 0);
  for (size_t i = 2; i < pool.size(); ++i) EXPECT_EQ(pool[i], episodes[i]) << "row " << i;
  EXPECT_EQ(pool_files(dir / "all"),
            (std::vector<std::string>{"u0000000280.ckpt", "u0000000300.ckpt"}));
  advat::testing::expect_documented_header("metrics.csv",
                                           read_csv((dir / "all" / "metrics.csv").string())[0]);

  // latest_share 0.5: about half, counted over the rows whose episodes all began after the
  // pool had a snapshot.
  train_into(cfg, dir / "half", false, {pool_override(3, 20, 0.5)});
  const int64_t met = sum_from(metrics_column(dir / "half", "pool_episodes"), 2),
                all = sum_from(metrics_column(dir / "half", "train_episodes"), 2);
  ASSERT_GT(all, 60);
  EXPECT_GT(double(met) / double(all), 0.3) << met << " of " << all;
  EXPECT_LT(double(met) / double(all), 0.7) << met << " of " << all;

  // latest_share 1: never a snapshot, and the run is the run without a pool.
  train_into(cfg, dir / "live", false, {pool_override(3, 20, 1)});
  train_into(cfg, dir / "none");
  for (double x : metrics_column(dir / "live", "pool_episodes")) EXPECT_EQ(x, 0);
  auto live = metrics_without_time(dir / "live");
  for (auto& row : live) row.pop_back();  // pool_episodes
  EXPECT_EQ(live, metrics_without_time(dir / "none"));
  fs::remove_all(dir);
}

TEST(OpponentPool, ResumedRunHasItsPoolAgain) {
  auto dir = temp_dir("pool_resume");
  const std::string cfg = write_config(dir, "{policy: a3c}", 60);
  train_into(cfg, dir / "run", false, {pool_override(8, 20, 0)});
  train_into(cfg, dir / "run", true, {pool_override(8, 20, 0), "learner.global_updates=120"});
  const auto pool = metrics_column(dir / "run", "pool_episodes");
  const auto episodes = metrics_column(dir / "run", "train_episodes");
  ASSERT_EQ(pool.size(), 6u);
  // Every episode after the resume starts with the pool of updates 20-60 loaded.
  for (size_t i = 3; i < pool.size(); ++i) {
    EXPECT_GT(episodes[i], 0) << "row " << i;
    EXPECT_EQ(pool[i], episodes[i]) << "row " << i;
  }
  EXPECT_EQ(pool_files(dir / "run").size(), 6u);
  EXPECT_EQ(load_checkpoint((dir / "run" / "last.ckpt").string()).global_updates, 120);
  fs::remove_all(dir);
}

TEST(OpponentPool, ErrorsAreOneLine) {
  auto dir = temp_dir("pool_errors");
  auto message = [&](const std::string& target, const std::string& pool) -> std::string {
    try {
      train_into(write_config(dir, target, 20), dir / "run", false, {pool});
    } catch (const Error& e) {
      return e.what();
    }
    return "(no error)";
  };
  std::string m = message("{policy: navigator}", pool_override(2, 10, 0.5));
  EXPECT_NE(m.find("learner.opponent_pool needs both agents learning"), std::string::npos) << m;
  EXPECT_NE(m.find("the target does not learn"), std::string::npos) << m;
  m = message("{policy: a3c}", "learner.opponent_pool={size: 0}");
  EXPECT_NE(m.find("command line 'learner.opponent_pool={size: 0}'"), std::string::npos) << m;
  EXPECT_NE(m.find("key 'size' must be an integer in [1,"), std::string::npos) << m;
  m = message("{policy: a3c}", "learner.opponent_pool={sise: 3}");
  EXPECT_NE(m.find("unknown key 'sise'"), std::string::npos) << m;
  m = message("{policy: a3c}", "learner.opponent_pool={latest_share: 1.5}");
  EXPECT_NE(m.find("key 'latest_share' must be a number in [0, 1]"), std::string::npos) << m;
  EXPECT_EQ(m.find('\n'), std::string::npos) << m;
  fs::remove_all(dir);
}

// A mixture of trained agents (a tracker-aware target among them) plays in evaluation, is the
// frozen opponent a learner trains against, and is the frozen agent a best response attacks.
TEST(Mixture, OfTrainedAgentsPlaysAndIsTrainedAgainst) {
  auto dir = temp_dir("mixture");
  train_into(write_config(dir, "{policy: a3c}", 20), dir / "advat");
  const std::string ckpt = (dir / "advat" / "best.ckpt").string();
  ASSERT_TRUE(load_checkpoint(ckpt).find("target")->tracker_aware);
  const std::string learned_target = "{policy: a3c, checkpoint: " + ckpt + "}";
  const std::string val = (dir / "val_scenario.yaml").string();

  // A one-member mixture of the tracker-aware target plays its episodes exactly.
  auto alone = make_match(load_scenario(val, {"target=" + learned_target}));
  auto mixed = make_match(load_scenario(
      val, {"target={policy: mixture, weights: [1], members: [" + learned_target + "]}"}));
  for (uint64_t i = 0; i < 5; ++i) {
    const EpisodeStats a = alone->play_episode(derive_seed(9, i));
    const EpisodeStats m = mixed->play_episode(derive_seed(9, i));
    EXPECT_EQ(a.tracker_return, m.tracker_return) << i;
    EXPECT_EQ(a.length, m.length) << i;
    EXPECT_EQ(mixed->policy(Role::kTarget).played(), "0:a3c");
  }

  // The learner's frozen opponent: a tracker learns against a mixture of targets.
  const std::string target_mix = "target={policy: mixture, weights: [1, 1], members: [" +
                                 learned_target + ", {policy: rambler}]}";
  train_into(write_config(dir, "{policy: navigator}", 20), dir / "vs_mix", false, {target_mix});
  const Checkpoint trained = load_checkpoint((dir / "vs_mix" / "last.ckpt").string());
  EXPECT_EQ(trained.global_updates, 20);
  EXPECT_EQ(trained.find("target"), nullptr) << "a mixture does not learn";

  // A best response: the target learns against a frozen mixture of trackers.
  const std::string tracker_mix =
      "tracker={policy: mixture, weights: [3, 1], members: [{policy: a3c, checkpoint: " + ckpt +
      "}, {policy: oracle}]}";
  train_into(write_config(dir, "{policy: a3c}", 20), dir / "br", false,
             {tracker_mix, "validation.opponent=training"});
  const Checkpoint br = load_checkpoint((dir / "br" / "best.ckpt").string());
  EXPECT_EQ(br.find("tracker"), nullptr);
  EXPECT_NE(br.find("target"), nullptr);
  fs::remove_all(dir);
}

// `profile=code` on a training's command line reaches its validation and test scenarios too.
TEST(TrainConfig, ProfileOverrideReachesEveryScenario) {
  TrainRun run = load_train_config("configs/quick_2d.yaml", {"profile=code"});
  EXPECT_EQ(run.train.profile, "code");
  EXPECT_EQ(run.validation.profile, "code");
  ASSERT_FALSE(run.test.empty());
  for (const Scenario& t : run.test) {
    EXPECT_EQ(t.profile, "code") << t.source;
    EXPECT_EQ(t.episode.params.get_int("lost_steps"), 11) << t.source;
  }
  TrainRun paper = load_train_config("configs/quick_2d.yaml", {});
  EXPECT_EQ(paper.validation.profile, "paper");
  EXPECT_EQ(paper.validation.episode.params.get_int("lost_steps"), 10);
}

}  // namespace
}  // namespace advat::a3c

// The a2c learner end to end on the 2D grid: bit-identical runs for a fixed (seed, B, W),
// checkpoints that play through eval, a clean stop and resume, learning roles as a3c's.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "a3c/checkpoint.h"
#include "a3c/learner_test_util.h"
#include "advat/config.h"
#include "advat/csv.h"
#include "advat/error.h"
#include "advat/learner.h"
#include "advat/registry.h"

namespace advat {
namespace {
namespace fs = std::filesystem;

using namespace learner_test;

// A small training config in dir (AD-VAT when target_block is a learning a3c target);
// returns its path. 8 episodes x 10 steps per update, 2 threads.
std::string write_config(const fs::path& dir, const std::string& target_block, int64_t updates) {
  write(dir / "train_scenario.yaml",
        "world: {name: gridworld, map: block}\nreward: {name: pzr}\n"
        "tracker: {policy: a3c, network: tracker_2d}\ntarget: " +
            target_block + "\nepisode: {max_steps: 30}\n");
  write(dir / "val_scenario.yaml",
        "world: {name: gridworld, map: block}\nreward: {name: pzr}\n"
        "tracker: {policy: oracle}\ntarget: {policy: navigator}\nepisode: {max_steps: 30}\n");
  write(dir / "train.yaml",
        "scenario: train_scenario.yaml\n"
        "learner: {name: a2c, workers: 2, num_envs: 8, rollout_steps: 10, global_updates: " +
            std::to_string(updates) +
            ", seed: 7, progress_seconds: 1000}\n"
            "validation: {scenario: val_scenario.yaml, episodes: 2, every: 4}\n");
  return (dir / "train.yaml").string();
}

a3c::FloatVec weights(const fs::path& run, const char* role) {
  const a3c::Checkpoint c = a3c::load_checkpoint((run / "last.ckpt").string());
  const a3c::AgentCheckpoint* a = c.find(role);
  EXPECT_NE(a, nullptr) << role;
  return a ? a->params : a3c::FloatVec{};
}

TEST(A2cTraining, SameSeedBatchAndThreadsGiveIdenticalRuns) {
  auto dir = temp_dir("determinism");
  const std::string cfg = write_config(dir, "{policy: a3c}", 8);
  train_into(cfg, dir / "a");
  train_into(cfg, dir / "b");
  auto a = metrics_without_time(dir / "a");
  ASSERT_EQ(a.size(), 3u);  // header + validations at updates 4 and 8
  EXPECT_EQ(a, metrics_without_time(dir / "b"));
  EXPECT_EQ(a[2][0], "8");
  for (const char* role : {"tracker", "target"})
    EXPECT_EQ(weights(dir / "a", role), weights(dir / "b", role)) << role << ": bit for bit";
  const a3c::Checkpoint last = a3c::load_checkpoint((dir / "a" / "last.ckpt").string());
  EXPECT_EQ(last.global_updates, 8);
  EXPECT_EQ(last.env_steps, 8 * 8 * 10);  // B x T env steps per update
  ASSERT_NE(last.find("target"), nullptr);
  EXPECT_TRUE(last.find("target")->tracker_aware && last.find("target")->trp);
  // Training moved the weights, and a different seed or thread count gives another run.
  train_into(cfg, dir / "c", false, {"learner.seed=8"});
  EXPECT_NE(weights(dir / "c", "tracker"), weights(dir / "a", "tracker"));
  train_into(cfg, dir / "w1", false, {"learner.workers=1"});
  train_into(cfg, dir / "w1b", false, {"learner.workers=1"});
  EXPECT_EQ(weights(dir / "w1", "target"), weights(dir / "w1b", "target"));
  fs::remove_all(dir);
}

TEST(A2cTraining, PpoWithOneEpochIsA2cAndMoreEpochsAreDeterministic) {
  // At epoch 0 the ratio is 1, so PPO's surrogate gradient is A3C's policy gradient: one
  // epoch must give a2c's weights bit for bit.
  auto dir = temp_dir("ppo");
  const std::string cfg = write_config(dir, "{policy: a3c}", 4);
  train_into(cfg, dir / "a2c");
  train_into(cfg, dir / "ppo1", false, {"learner.algorithm=ppo", "learner.ppo_epochs=1"});
  for (const char* role : {"tracker", "target"})
    EXPECT_EQ(weights(dir / "ppo1", role), weights(dir / "a2c", role)) << role;
  train_into(cfg, dir / "ppo3", false, {"learner.algorithm=ppo", "learner.ppo_epochs=3"});
  train_into(cfg, dir / "ppo3b", false, {"learner.algorithm=ppo", "learner.ppo_epochs=3"});
  for (const char* role : {"tracker", "target"}) {
    EXPECT_EQ(weights(dir / "ppo3", role), weights(dir / "ppo3b", role)) << role;
    EXPECT_NE(weights(dir / "ppo3", role), weights(dir / "a2c", role)) << role;
  }
  const a3c::Checkpoint last = a3c::load_checkpoint((dir / "ppo3" / "last.ckpt").string());
  EXPECT_EQ(last.global_updates, 4);
  EXPECT_EQ(last.find("tracker")->adam_step, 4 * 3) << "one Adam step per epoch";
  fs::remove_all(dir);
}

TEST(A2cTraining, MetricsHoldEntropiesValueLossesAndTrainingReturns) {
  auto dir = temp_dir("metrics");
  train_into(write_config(dir, "{policy: a3c}", 8), dir / "run");
  const auto rows = read_csv((dir / "run" / "metrics.csv").string());
  const auto& h = rows[0];
  auto col = [&](const char* name) {
    const auto it = std::find(h.begin(), h.end(), name);
    EXPECT_NE(it, h.end()) << name;
    return size_t(it - h.begin());
  };
  for (size_t r = 1; r < rows.size(); ++r) {
    for (const char* c : {"tracker_entropy", "target_entropy"}) {
      const double x = std::stod(rows[r][col(c)]);
      EXPECT_GT(x, 0.5 * std::log(4.0)) << c << ": a fresh policy is nearly uniform";
      EXPECT_LE(x, std::log(4.0) + 1e-6) << c;
    }
    for (const char* c : {"tracker_value_loss", "target_value_loss", "target_trp_loss"})
      EXPECT_GT(std::stod(rows[r][col(c)]), 0) << c;
  }
  fs::remove_all(dir);
}

TEST(A2cTraining, CheckpointPlaysThroughEval) {
  auto dir = temp_dir("eval");
  train_into(write_config(dir, "{policy: navigator}", 4), dir / "run");
  const std::string ckpt = (dir / "run" / "best.ckpt").string();
  EXPECT_EQ(checkpoint_policy(ckpt), "a3c") << "eval and crossplay find the policy that plays it";
  Scenario s = load_scenario((dir / "val_scenario.yaml").string(),
                             {"tracker.policy=a3c", "tracker.checkpoint=" + ckpt});
  auto m = make_match(s);
  EXPECT_GT(m->play_episode(1).length, 0);
  EXPECT_EQ(a3c::load_checkpoint(ckpt).find("target"), nullptr) << "a scripted target";
  fs::remove_all(dir);
}

TEST(A2cTraining, StopsCleanlyAndResumes) {
  auto dir = temp_dir("resume");
  const std::string cfg = write_config(dir, "{policy: navigator}", 4);
  train_into(cfg, dir / "run");
  // A stop requested as the resumed run starts: the session sees it within 20 ms, so an
  // update may finish first (slow ones here, 64 x 20 steps, so that 4 cannot), and
  // last.ckpt holds the update it stopped at.
  request_training_stop();
  EXPECT_THROW(
      train_into(cfg, dir / "run", true,
                 {"learner.global_updates=8", "learner.num_envs=64", "learner.rollout_steps=20"}),
      TrainingStopped);
  clear_training_stop();
  const a3c::Checkpoint stopped = a3c::load_checkpoint((dir / "run" / "last.ckpt").string());
  const int64_t at = stopped.global_updates;
  EXPECT_GE(at, 4);
  EXPECT_LT(at, 8);
  EXPECT_EQ(stopped.env_steps, 4 * 8 * 10 + (at - 4) * 64 * 20);
  train_into(cfg, dir / "run", true, {"learner.global_updates=8"});
  const auto rows = read_csv((dir / "run" / "metrics.csv").string());
  ASSERT_EQ(rows.size(), 3u);  // header + 4, then 8 appended
  EXPECT_EQ(rows[2][0], "8");
  const a3c::Checkpoint last = a3c::load_checkpoint((dir / "run" / "last.ckpt").string());
  EXPECT_EQ(last.global_updates, 8);
  EXPECT_EQ(last.env_steps, stopped.env_steps + (8 - at) * 8 * 10);
  fs::remove_all(dir);
}

TEST(A2cTraining, TargetLearnsAgainstAFrozenCheckpointTracker) {
  auto dir = temp_dir("frozen");
  fs::create_directories(dir / "t");
  fs::create_directories(dir / "b");
  train_into(write_config(dir / "t", "{policy: navigator}", 4), dir / "tracker");
  const std::string frozen = (dir / "tracker" / "best.ckpt").string();
  const a3c::FloatVec before = a3c::load_checkpoint(frozen).find("tracker")->params;
  train_into(write_config(dir / "b", "{policy: a3c}", 4), dir / "br", false,
             {"tracker.checkpoint=" + frozen, "validation.opponent=training"});
  EXPECT_EQ(a3c::load_checkpoint(frozen).find("tracker")->params, before);
  const a3c::Checkpoint c = a3c::load_checkpoint((dir / "br" / "last.ckpt").string());
  EXPECT_EQ(c.find("tracker"), nullptr);
  ASSERT_NE(c.find("target"), nullptr);
  fs::remove_all(dir);
}

TEST(A2cTraining, BadSettingsAreOneLineErrors) {
  auto dir = temp_dir("errors");
  const std::string cfg = write_config(dir, "{policy: navigator}", 4);
  try {
    train_into(cfg, dir / "run", false, {"learner.workers=9"});
    FAIL() << "more workers than episodes";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("learner.num_envs=8"), std::string::npos) << e.what();
  }
  EXPECT_THROW(train_into(cfg, dir / "run", false, {"learner.num_envs=0"}), Error);
  EXPECT_THROW(train_into(cfg, dir / "run", false, {"tracker.policy=oracle"}), Error);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace advat

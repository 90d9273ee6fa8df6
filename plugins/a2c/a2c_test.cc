// The a2c learner end to end on the 2D grid: bit-identical runs for a fixed (seed, B, W),
// checkpoints that play through eval, a clean stop and resume, learning roles as a3c's, and
// opponent pools.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "a3c/checkpoint.h"
#include "a3c/learner_test_util.h"
#include "advat/build.h"
#include "advat/config.h"
#include "advat/csv.h"
#include "advat/error.h"
#include "advat/learner.h"
#include "advat/registry.h"
#include "csv_docs.h"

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

int64_t adam_steps(const fs::path& run, const char* role) {
  return a3c::load_checkpoint((run / "last.ckpt").string()).find(role)->adam_step;
}

// FNV-1a over the bits of both roles' final weights (last.ckpt), tracker first.
uint64_t weights_hash(const fs::path& run) {
  uint64_t h = 14695981039346656037ull;
  for (const char* role : {"tracker", "target"}) {
    const a3c::FloatVec w = weights(run, role);
    const auto* bytes = reinterpret_cast<const unsigned char*>(w.data());
    for (size_t i = 0; i < w.size() * sizeof(float); ++i) h = (h ^ bytes[i]) * 1099511628211ull;
  }
  return h;
}

// ppo_minibatches: 1 is the ppo of the build before minibatches existed: these hashes of the
// final weights were recorded by it (commit d88f765, x86-64-v4) from the same configs, with
// and without an opponent pool.
TEST(A2cTraining, PpoWithOneMinibatchIsThePpoOfTheBuildBeforeMinibatches) {
  if (std::string(build_info().isa) != "x86-64-v4")
    GTEST_SKIP() << "the recorded weights are of an x86-64-v4 build; this one is "
                 << build_info().isa;
#if defined(__SANITIZE_THREAD__) || defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "the recorded weights are of an optimised build; sanitizer builds run at -O1";
#endif
  auto dir = temp_dir("ppo_m1");
  const std::string cfg = write_config(dir, "{policy: a3c}", 8);
  const std::vector<std::string> ppo = {"learner.algorithm=ppo", "learner.ppo_epochs=3"};
  std::vector<std::string> pooled = ppo;
  pooled.push_back(pool_override(2, 2, 0.5));
  train_into(cfg, dir / "ppo", false, ppo);
  EXPECT_EQ(fmt::format("{:016x}", weights_hash(dir / "ppo")), "3d8ffb4fb9d2b274");
  std::vector<std::string> one = ppo;
  one.push_back("learner.ppo_minibatches=1");
  train_into(cfg, dir / "m1", false, one);
  EXPECT_EQ(fmt::format("{:016x}", weights_hash(dir / "m1")), "3d8ffb4fb9d2b274");
  train_into(cfg, dir / "pool", false, pooled);
  EXPECT_GT(metrics_column(dir / "pool", "pool_episodes").back(), 0);
  EXPECT_EQ(fmt::format("{:016x}", weights_hash(dir / "pool")), "1ff3f50576997cd3");
  fs::remove_all(dir);
}

TEST(A2cTraining, PpoMinibatchesAreDeterministicAndTakeOneAdamStepEach) {
  auto dir = temp_dir("ppo_minibatches");
  const std::string cfg = write_config(dir, "{policy: a3c}", 4);
  const std::vector<std::string> ppo = {"learner.algorithm=ppo", "learner.ppo_epochs=3"};
  auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> o = ppo;
    o.insert(o.end(), extra.begin(), extra.end());
    return o;
  };
  // B = 8 on 2 threads: 4 episodes per shard, one of each shard per minibatch.
  train_into(cfg, dir / "m4", false, with({"learner.ppo_minibatches=4"}));
  train_into(cfg, dir / "m4b", false, with({"learner.ppo_minibatches=4"}));
  train_into(cfg, dir / "m1", false, ppo);
  EXPECT_EQ(metrics_without_time(dir / "m4"), metrics_without_time(dir / "m4b"));
  for (const char* role : {"tracker", "target"}) {
    EXPECT_EQ(weights(dir / "m4", role), weights(dir / "m4b", role)) << role;
    EXPECT_NE(weights(dir / "m4", role), weights(dir / "m1", role)) << role;
    EXPECT_EQ(adam_steps(dir / "m4", role), 4 * 4 * 3) << "M x epochs Adam steps per rollout";
    EXPECT_EQ(adam_steps(dir / "m1", role), 4 * 3) << role;
  }
  fs::remove_all(dir);
}

// The same on one thread (one shard of 8, M = 2). A test of its own so that the TSan step of
// .ci/run, which has no threads to check here, can leave it out.
TEST(A2cTraining, OneThreadPpoMinibatchesAreDeterministic) {
  auto dir = temp_dir("ppo_minibatches_w1");
  const std::string cfg = write_config(dir, "{policy: a3c}", 4);
  const std::vector<std::string> o = {"learner.algorithm=ppo", "learner.ppo_epochs=3",
                                      "learner.ppo_minibatches=2", "learner.workers=1"};
  train_into(cfg, dir / "w1", false, o);
  train_into(cfg, dir / "w1b", false, o);
  EXPECT_EQ(metrics_without_time(dir / "w1"), metrics_without_time(dir / "w1b"));
  for (const char* role : {"tracker", "target"})
    EXPECT_EQ(weights(dir / "w1", role), weights(dir / "w1b", role)) << role;
  fs::remove_all(dir);
}

// A minibatch's gradient is that of its own episodes, scaled as the mean over them. With a
// learning rate of 0 the weights stay the initial ones, so every epoch's gradients are
// those of the rollout as acted, and with adam_beta1 = 0 the checkpoint's first moment m is
// the last Adam step's gradient. B = 2 episodes, M = 2: the last step's gradient is that of
// one episode, which one depends on the epochs' permutations (runs of 1, 2, ... epochs until
// both have been last). The two must differ, and
// their mean must be the gradient of both (M = 1, the same rollout: the permutations draw
// from a stream of their own). Of the second rollout, so that the replays start from the
// episodes' LSTM states at its start rather than from zero.
TEST(A2cTraining, PpoMinibatchGradientIsItsEpisodesGradient) {
  auto dir = temp_dir("ppo_split");
  const std::string cfg = write_config(dir, "{policy: a3c}", 2);
  const std::vector<std::string> frozen = {"learner.algorithm=ppo", "learner.num_envs=2",
                                           "learner.workers=1",     "tracker.lr=0",
                                           "target.lr=0",           "learner.adam_beta1=0"};
  auto first_moment = [](const fs::path& run, const char* role) {
    return a3c::load_checkpoint((run / "last.ckpt").string()).find(role)->m;
  };
  auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> o = frozen;
    o.insert(o.end(), extra.begin(), extra.end());
    return o;
  };
  train_into(cfg, dir / "whole", false, with({"learner.ppo_epochs=1"}));
  const std::vector<const char*> roles = {"tracker", "target"};
  std::vector<std::vector<a3c::FloatVec>> halves(roles.size());  // distinct last-step gradients
  for (int epochs = 1; epochs <= 10 && halves[0].size() < 2; ++epochs) {
    const fs::path run = dir / fmt::format("m2_{}", epochs);
    train_into(cfg, run, false,
               with({"learner.ppo_minibatches=2", fmt::format("learner.ppo_epochs={}", epochs)}));
    for (size_t r = 0; r < roles.size(); ++r) {
      EXPECT_EQ(weights(run, roles[r]), weights(dir / "whole", roles[r])) << "lr 0 moves nothing";
      const a3c::FloatVec g = first_moment(run, roles[r]);
      if (std::find(halves[r].begin(), halves[r].end(), g) == halves[r].end())
        halves[r].push_back(g);
    }
  }
  for (size_t r = 0; r < roles.size(); ++r) {
    const char* role = roles[r];
    ASSERT_EQ(halves[r].size(), 2u) << role << ": each step's gradient is one episode's";
    const a3c::FloatVec whole = first_moment(dir / "whole", role);
    const a3c::FloatVec &a = halves[r][0], &b = halves[r][1];
    double diff = 0, norm = 0, apart = 0;
    for (size_t i = 0; i < whole.size(); ++i) {
      const double mean = 0.5 * (double(a[i]) + double(b[i]));
      diff += (mean - whole[i]) * (mean - whole[i]);
      norm += double(whole[i]) * whole[i];
      apart += (double(a[i]) - whole[i]) * (double(a[i]) - whole[i]);
    }
    ASSERT_GT(norm, 0) << role;
    EXPECT_LT(std::sqrt(diff), 1e-4 * std::sqrt(norm)) << role << ": the mean of the halves";
    EXPECT_GT(std::sqrt(apart), 0.1 * std::sqrt(norm)) << role << ": a half is not the whole";
  }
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
  try {
    train_into(cfg, dir / "run", false, {"learner.algorithm=ppo", "learner.ppo_minibatches=3"});
    FAIL() << "3 minibatches of 4 episodes per worker";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("learner.ppo_minibatches=3 does not divide"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(train_into(cfg, dir / "run", false,
                          {"learner.algorithm=ppo", "learner.ppo_minibatches=2",
                           "learner.num_envs=7", "learner.workers=1"}),
               Error);
  EXPECT_THROW(train_into(cfg, dir / "run", false, {"learner.ppo_minibatches=2"}), Error)
      << "minibatches without ppo";
  EXPECT_THROW(train_into(cfg, dir / "run", false, {"tracker.policy=oracle"}), Error);
  fs::remove_all(dir);
}

TEST(A2cOpponentPool, EpisodesMeetSnapshotsAndRunsRepeat) {
  auto dir = temp_dir("pool");
  const std::string cfg = write_config(dir, "{policy: a3c}", 16);
  // latest_share 0: the first snapshot enters at update 4 (after the first row); episodes
  // last at most 3 rollouts, so every episode of the rows from update 12 on began with it.
  train_into(cfg, dir / "a", false, {pool_override(2, 4, 0)});
  const auto pool = metrics_column(dir / "a", "pool_episodes");
  const auto episodes = metrics_column(dir / "a", "train_episodes");
  ASSERT_EQ(pool.size(), 4u);
  EXPECT_EQ(pool[0], 0);
  EXPECT_GT(pool[1], 0);
  for (size_t i = 2; i < pool.size(); ++i) {
    EXPECT_GT(episodes[i], 0) << "row " << i;
    EXPECT_EQ(pool[i], episodes[i]) << "row " << i;
  }
  EXPECT_EQ(pool_files(dir / "a"),
            (std::vector<std::string>{"u0000000012.ckpt", "u0000000016.ckpt"}));
  advat::testing::expect_documented_header("metrics.csv",
                                           read_csv((dir / "a" / "metrics.csv").string())[0]);
  // The loss statistics are per step each agent played: a seated snapshot's steps add none
  // (they would lift a nearly uniform policy's entropy above log 4, the most it can be).
  for (const char* c : {"tracker_entropy", "target_entropy"})
    for (double x : metrics_column(dir / "a", c)) {
      EXPECT_GT(x, 0.5 * std::log(4.0)) << c;
      EXPECT_LE(x, std::log(4.0) + 1e-6) << c;
    }
  // The same seed, B and W: the same run, bit for bit; ppo too.
  train_into(cfg, dir / "b", false, {pool_override(2, 4, 0)});
  EXPECT_EQ(metrics_without_time(dir / "a"), metrics_without_time(dir / "b"));
  for (const char* role : {"tracker", "target"})
    EXPECT_EQ(weights(dir / "a", role), weights(dir / "b", role)) << role;
  const std::vector<std::string> ppo = {pool_override(2, 4, 0.5), "learner.algorithm=ppo",
                                        "learner.ppo_epochs=2"};
  train_into(cfg, dir / "ppo", false, ppo);
  train_into(cfg, dir / "ppo_b", false, ppo);
  EXPECT_EQ(metrics_without_time(dir / "ppo"), metrics_without_time(dir / "ppo_b"));
  EXPECT_GT(metrics_column(dir / "ppo", "pool_episodes").back(), 0);
  // latest_share 1: never a snapshot; the pool's draws shift no action draw, so the run is
  // the run without a pool.
  train_into(cfg, dir / "live", false, {pool_override(2, 4, 1)});
  train_into(cfg, dir / "none");
  for (double x : metrics_column(dir / "live", "pool_episodes")) EXPECT_EQ(x, 0);
  auto live = metrics_without_time(dir / "live");
  for (auto& row : live) row.pop_back();  // pool_episodes
  EXPECT_EQ(live, metrics_without_time(dir / "none"));
  for (const char* role : {"tracker", "target"})
    EXPECT_EQ(weights(dir / "live", role), weights(dir / "none", role)) << role;
  EXPECT_FALSE(fs::exists(dir / "none" / "pool"));
  fs::remove_all(dir);
}

// One episode (B = 1) of at most 8 steps, one step per rollout, latest_share 0: once the
// pool has a snapshot (update 20), every episode seats it in one role, whose steps give no
// gradient, so each update then moves one agent only (an Adam step of none would still move
// the weights). Only the first 20 updates and the rest of the episode they end in update
// both; without the mask both agents would take all 200 steps.
TEST(A2cOpponentPool, ASeatedSnapshotsRoleGetsNoGradient) {
  auto dir = temp_dir("pool_mask");
  const std::string cfg = write_config(dir, "{policy: a3c}", 200);
  const std::vector<std::string> one = {"learner.num_envs=1", "learner.workers=1",
                                        "learner.rollout_steps=1", "validation.every=100",
                                        "episode.max_steps=8"};
  std::vector<std::string> pooled = one;
  pooled.push_back(pool_override(1, 20, 0));
  train_into(cfg, dir / "pool", false, pooled);
  const int64_t tracker = adam_steps(dir / "pool", "tracker"),
                target = adam_steps(dir / "pool", "target");
  EXPECT_LT(tracker, 200 - 20) << "the tracker sat out its seated episodes";
  EXPECT_LT(target, 200 - 20) << "the target sat out its seated episodes";
  EXPECT_GE(tracker + target, 200 + 20);
  EXPECT_LE(tracker + target, 200 + 20 + 8);
  const auto pool = metrics_column(dir / "pool", "pool_episodes");
  ASSERT_EQ(pool.size(), 2u);
  EXPECT_EQ(pool[1], metrics_column(dir / "pool", "train_episodes")[1]);
  train_into(cfg, dir / "none", false, one);
  EXPECT_EQ(adam_steps(dir / "none", "tracker"), 200);
  EXPECT_EQ(adam_steps(dir / "none", "target"), 200);
  fs::remove_all(dir);
}

// ppo minibatches with a pool: the same run twice, and the mask and the no-step rule per
// minibatch. B = 2 episodes, one per minibatch, one step per rollout, latest_share 0: once
// the pool has a snapshot (update 20) every episode seats it in one role, so each
// minibatch's Adam step moves only the agent that played its episode (L = 0 for the other:
// no step). Without a pool, or with a zero-gradient step for the seated role, both agents
// would take 2 steps per update.
TEST(A2cOpponentPool, PpoMinibatchesMaskTheirSeatedRole) {
  auto dir = temp_dir("pool_minibatches");
  const std::vector<std::string> ppo = {pool_override(2, 4, 0.5), "learner.algorithm=ppo",
                                        "learner.ppo_epochs=2", "learner.ppo_minibatches=2"};
  const std::string cfg16 = write_config(dir, "{policy: a3c}", 16);
  train_into(cfg16, dir / "a", false, ppo);
  train_into(cfg16, dir / "b", false, ppo);
  EXPECT_EQ(metrics_without_time(dir / "a"), metrics_without_time(dir / "b"));
  for (const char* role : {"tracker", "target"})
    EXPECT_EQ(weights(dir / "a", role), weights(dir / "b", role)) << role;
  EXPECT_GT(metrics_column(dir / "a", "pool_episodes").back(), 0);

  const std::string cfg = write_config(dir, "{policy: a3c}", 200);
  const std::vector<std::string> two = {"learner.num_envs=2",      "learner.workers=1",
                                        "learner.rollout_steps=1", "validation.every=100",
                                        "episode.max_steps=8",     "learner.algorithm=ppo",
                                        "learner.ppo_epochs=1",    "learner.ppo_minibatches=2"};
  std::vector<std::string> pooled = two;
  pooled.push_back(pool_override(1, 20, 0));
  train_into(cfg, dir / "pool", false, pooled);
  const int64_t tracker = adam_steps(dir / "pool", "tracker"),
                target = adam_steps(dir / "pool", "target");
  EXPECT_LT(tracker, 2 * (200 - 20)) << "the tracker sat out its seated episodes";
  EXPECT_LT(target, 2 * (200 - 20)) << "the target sat out its seated episodes";
  // Both agents in both minibatches of the first 20 updates and of the rest of the
  // episodes then running (at most 8 steps each), one agent per minibatch after.
  EXPECT_GE(tracker + target, 2 * 2 * 20 + 2 * (200 - 20));
  EXPECT_LE(tracker + target, 2 * 2 * 20 + 2 * (200 - 20) + 2 * 8);
  train_into(cfg, dir / "none", false, two);
  EXPECT_EQ(adam_steps(dir / "none", "tracker"), 2 * 200);
  EXPECT_EQ(adam_steps(dir / "none", "target"), 2 * 200);
  fs::remove_all(dir);
}

// --resume reads the pool back: every episode after it meets the snapshots of updates 4
// and 8 (without them the pool would be empty until update 12).
TEST(A2cOpponentPool, ResumedRunHasItsPoolAgain) {
  auto dir = temp_dir("pool_resume");
  const std::string cfg = write_config(dir, "{policy: a3c}", 8);
  train_into(cfg, dir / "run", false, {pool_override(8, 4, 0)});
  EXPECT_EQ(pool_files(dir / "run").size(), 2u);
  train_into(cfg, dir / "run", true, {pool_override(8, 4, 0), "learner.global_updates=16"});
  const auto pool = metrics_column(dir / "run", "pool_episodes");
  const auto episodes = metrics_column(dir / "run", "train_episodes");
  ASSERT_EQ(pool.size(), 4u);
  for (size_t i = 2; i < pool.size(); ++i) {
    EXPECT_GT(episodes[i], 0) << "row " << i;
    EXPECT_EQ(pool[i], episodes[i]) << "row " << i;
  }
  EXPECT_EQ(pool_files(dir / "run").size(), 4u);
  EXPECT_EQ(a3c::load_checkpoint((dir / "run" / "last.ckpt").string()).global_updates, 16);
  fs::remove_all(dir);
}

TEST(A2cOpponentPool, NeedsBothAgentsLearning) {
  auto dir = temp_dir("pool_errors");
  try {
    train_into(write_config(dir, "{policy: navigator}", 4), dir / "run", false,
               {pool_override(2, 4, 0.5)});
    FAIL() << "a pool with a scripted target";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("needs both agents learning"), std::string::npos)
        << e.what();
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace advat

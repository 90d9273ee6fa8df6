// VectorEnv: env i plays episodes i, i + B, ... of `advat eval --seed S` whatever the number
// of threads; callers from several threads take turns instead of corrupting the matches.
#include "advat/vector_env.h"

#include <gtest/gtest.h>

#include <thread>
#include <vector>

#include "advat/config.h"
#include "advat/error.h"
#include "advat/rng.h"

namespace advat {
namespace {

constexpr const char* kScenario = "scenarios/grid_block_ram.yaml";
constexpr const char* kStandIn = "random";

Scenario short_episodes() { return load_scenario(kScenario, {"episode.max_steps=12"}); }

// Everything the env wrote over `steps` steps of pseudo-random actions.
std::vector<float> trace(int threads, std::optional<Role> learner, int num_envs = 37,
                         int steps = 40) {
  VectorEnv v(short_episodes(), num_envs, threads, learner, kStandIn);
  EXPECT_EQ(v.threads(), std::min(threads, num_envs));
  v.reset(5);
  Rng rng(9);
  const int per_env = learner ? 1 : 2;
  std::vector<int64_t> actions(size_t(per_env * num_envs));
  std::vector<float> out;
  auto record = [&] {
    for (Role r : kRoles) out.insert(out.end(), v.obs[r].begin(), v.obs[r].end());
    out.insert(out.end(), v.reward.begin(), v.reward.end());
    for (int i = 0; i < num_envs; ++i) {
      out.push_back(v.terminated[i] + 2 * v.truncated[i] + 4 * v.visible[i]);
      out.push_back(v.distance[i]);
      out.push_back(float(v.t[i]));
      out.push_back(float(v.tracker_action[i]));
      if (v.terminated[i] || v.truncated[i]) {
        out.push_back(v.episode_return[i]);
        out.push_back(float(v.episode_length[i]));
      }
    }
  };
  record();
  for (int s = 0; s < steps; ++s) {
    for (auto& a : actions) a = int64_t(rng.uniform_int(uint64_t(4)));
    v.step(actions.data());
    record();
  }
  return out;
}

TEST(VectorEnv, ResultsDoNotDependOnThreadCount) {
  for (std::optional<Role> learner : {std::optional<Role>{}, std::optional<Role>{Role::kTracker},
                                      std::optional<Role>{Role::kTarget}}) {
    const std::vector<float> one = trace(1, learner);
    EXPECT_EQ(one, trace(2, learner));
    EXPECT_EQ(one, trace(3, learner));
  }
}

TEST(VectorEnv, EnvIPlaysEpisodeIOfTheSeed) {
  // Env 3 after reset(seed) starts from the same state as a lone match of episode 3.
  const Scenario s = short_episodes();
  VectorEnv v(s, 4, 2, Role::kTracker, kStandIn);
  v.reset(21);
  auto m = make_match(with_stand_ins(s, {Role::kTracker}, kStandIn));
  m->reset(derive_seed(21, 3));
  const size_t n = size_t(v.spec().observation[Role::kTracker].size());
  const float* lone = m->observation(Role::kTracker);
  EXPECT_EQ(std::vector<float>(lone, lone + n),
            std::vector<float>(v.obs[Role::kTracker].begin() + 3 * n,
                               v.obs[Role::kTracker].begin() + 4 * n));
}

TEST(VectorEnv, AutoResetStartsTheNextEpisode) {
  VectorEnv v(short_episodes(), 3, 1, std::nullopt, kStandIn);
  v.reset(1);
  std::vector<int64_t> noop(6, 0);
  int ends = 0;
  for (int s = 0; s < 30; ++s) {
    v.step(noop.data());
    for (int i = 0; i < 3; ++i) {
      if (!v.terminated[i] && !v.truncated[i]) continue;
      ++ends;
      EXPECT_LE(v.episode_length[i], 12);
      EXPECT_EQ(v.t[i], 0);  // the new episode's first observation
    }
  }
  EXPECT_GE(ends, 3);
}

TEST(VectorEnv, FinalObsIsTheEndedEpisodesLastObservation) {
  // Env 1 against a lone match of its first episode, stepped alike: at the step that ends
  // it, final_obs holds what the lone match observes then, obs the next episode's first.
  const Scenario s = short_episodes();
  VectorEnv v(s, 2, 1, std::nullopt, kStandIn);
  v.reset(5);
  auto lone = make_match(with_stand_ins(s, {Role::kTracker, Role::kTarget}, kStandIn));
  lone->reset(derive_seed(5, 1));
  const std::vector<int64_t> actions = {0, 1, 2, 3};  // env 1: tracker 2, target 3
  for (int step = 0; step < 100; ++step) {
    v.step(actions.data());
    const Transition& tr = lone->step({2, 3});
    if (!tr.done()) continue;
    ASSERT_TRUE(v.terminated[1] || v.truncated[1]);
    for (Role r : kRoles) {
      const size_t n = size_t(v.spec().observation[r].size());
      const float* last = lone->observation(r);
      EXPECT_EQ(std::vector<float>(last, last + n),
                std::vector<float>(v.final_obs[r].begin() + n, v.final_obs[r].begin() + 2 * n))
          << role_name(r);
    }
    EXPECT_EQ(v.t[1], 0);
    return;
  }
  FAIL() << "the episode did not end in 100 steps";
}

TEST(VectorEnv, ConcurrentCallersTakeTurns) {
  // Four threads stepping one env: each call runs whole, so every env's step counter
  // advances by one per call and no episode outlives the scenario's limit.
  // Without the lock this aborted with "double free or corruption".
  constexpr int kEnvs = 256;
  VectorEnv v(short_episodes(), kEnvs, 2, std::nullopt, kStandIn);
  v.reset(2);
  std::vector<std::thread> callers;
  for (int k = 0; k < 4; ++k) {
    callers.emplace_back([&v, k] {
      Rng rng{uint64_t(k)};
      std::vector<int64_t> a(2 * kEnvs);
      for (int s = 0; s < 200; ++s) {
        for (auto& x : a) x = int64_t(rng.uniform_int(uint64_t(4)));
        v.step(a.data());
      }
    });
  }
  for (auto& c : callers) c.join();
  for (int i = 0; i < kEnvs; ++i) EXPECT_LE(v.t[i], 12);
}

TEST(VectorEnv, BadArgumentsThrowErrorNamingThem) {
  const Scenario s = short_episodes();
  EXPECT_THROW(VectorEnv(s, 0, 1, std::nullopt, kStandIn), Error);
  EXPECT_THROW(VectorEnv(s, 4, -1, std::nullopt, kStandIn), Error);
  try {
    VectorEnv(s, 2, 1, std::nullopt, "no_such_policy");
    FAIL() << "an unknown stand-in must be refused";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_policy"), std::string::npos);
  }
  VectorEnv v(s, 2, 1, Role::kTarget, kStandIn);
  v.reset(1);
  std::vector<int64_t> bad{0, 99};
  try {
    v.step(bad.data());
    FAIL() << "an out-of-range action must be refused";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("env 1's target action 99"), std::string::npos);
  }
}

TEST(VectorEnv, DefaultThreadsFollowNumEnvs) {
  EXPECT_EQ(default_vector_threads(8), 1);
  EXPECT_EQ(default_vector_threads(kEnvsPerThread - 1), 1);
  const int cores = int(std::max(1u, std::thread::hardware_concurrency()));
  EXPECT_EQ(default_vector_threads(2 * kEnvsPerThread), std::min(2, cores));
  EXPECT_EQ(VectorEnv(short_episodes(), 8, 0, std::nullopt, kStandIn).threads(), 1);
}

}  // namespace
}  // namespace advat

// The conformance harness every world must pass (OpenSpiel-style): random rollouts through
// advat::Match that check the spec's contract (shapes, bounds, occupancy, move sizes,
// episode flags, pictures) and determinism. A world's test calls check_world_conformance() once per
// configuration; failures are reported through gtest with the seed, episode and step.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>

#include "advat/match.h"
#include "advat/reward.h"
#include "advat/world.h"

namespace advat {

using WorldFactory = std::function<std::unique_ptr<World>()>;
using RewardFactory = std::function<std::unique_ptr<RewardShape>()>;

struct ConformanceOptions {
  int episodes = 6;              // random episodes under `rules`
  uint64_t seed = 12345;         // base seed; episode i plays seed derive_seed(seed, i)
  EpisodeRules rules;            // the lost rule is also exercised with forced-lost/never-lost
  int short_max_steps = 60;      // max_steps of the forced truncation / termination episodes
  int determinism_steps = 200;   // world-level same-seed replay length
  double move_tolerance = 1e-9;  // slack on spec().max_move_per_step and reward bounds
  double noop_tolerance = 1e-9;  // how far spec().noop_action may move an agent
  bool check_occupancy = true;   // agents' cells must be free in occupancy()
  int guard_floats = 64;         // guard region on each side of every observation buffer
  int guard_bytes = 256;         // guard region on each side of every render_view buffer
};

// Runs every check; use with ASSERT_NO_FATAL_FAILURE or EXPECT_NO_FATAL_FAILURE.
void check_world_conformance(const WorldFactory& make_world, const RewardFactory& make_reward,
                             const ConformanceOptions& opts = {});

// A policy that picks uniformly among the actions of its role; useful in other tests too.
class ConformanceRandomPolicy : public Policy {
 public:
  explicit ConformanceRandomPolicy(int num_actions) : num_actions_(num_actions) {}
  int act(const PolicyInput&, Rng& rng) override {
    return static_cast<int>(rng.uniform_int(uint64_t(num_actions_)));
  }

 private:
  int num_actions_;
};

// The registered reward `name` with the defaults of `world`'s family (e.g. Table 2's 3D
// row for a 3D world); the test must link the plugin that registers it.
std::unique_ptr<RewardShape> registered_reward(const std::string& name, const WorldSpec& world);

}  // namespace advat

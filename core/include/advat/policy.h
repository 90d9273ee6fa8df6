// A policy picks one agent's action from what that agent may know. The game loop fills a
// PolicyInput each step; a tracker-aware target (paper eq. 7) also sees the tracker's
// observation and its action of this step, since the tracker acts first.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "advat/rng.h"
#include "advat/world.h"

namespace advat {

struct PolicyInput {
  Role role = Role::kTracker;
  int t = 0;                           // step index within the episode, from 0
  const float* observation = nullptr;  // own observation, spec().observation[role] floats
  // Only for the target: the tracker's observation and chosen action of this step.
  const float* tracker_observation = nullptr;
  int tracker_action = -1;
  // Privileged state for scripted policies (planners, oracle). Learned policies must not
  // read it.
  const WorldView* world = nullptr;
};

class Policy {
 public:
  virtual ~Policy() = default;
  // Called at the start of each episode (clears plans, recurrent state).
  virtual void reset() {}
  // The game loop starts an episode with this. `episode_rng` is a stream of the episode's
  // own, apart from the one act() draws from, for choices made once per episode (a
  // mixture's member), so that they shift no draw of act(). By default: reset().
  virtual void start_episode(Rng& episode_rng) {
    (void)episode_rng;
    reset();
  }
  virtual int act(const PolicyInput& in, Rng& rng) = 0;
  // What played this episode, for result tables (a mixture: its member); "" by default.
  virtual std::string played() const { return ""; }
};

// What a policy factory knows about where the policy will play.
struct PolicyContext {
  const WorldSpec* world = nullptr;
  Role role = Role::kTracker;
  // For a policy with members (PolicyEntry::has_members): their names in result tables, and
  // a builder of member i playing this role in this world (valid only during make()).
  std::vector<std::string> member_labels = {};
  std::function<std::unique_ptr<Policy>(size_t)> make_member = {};
};

}  // namespace advat

// A policy picks one agent's action from what that agent may know. The game loop fills a
// PolicyInput each step; a tracker-aware target (paper eq. 7) also sees the tracker's
// observation and its action of this step, since the tracker acts first.
#pragma once

#include <string>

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
  virtual int act(const PolicyInput& in, Rng& rng) = 0;
};

// What a policy factory knows about where the policy will play.
struct PolicyContext {
  const WorldSpec* world = nullptr;
  Role role = Role::kTracker;
};

}  // namespace advat

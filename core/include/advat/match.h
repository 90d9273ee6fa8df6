// The game loop of one two-agent episode: observe both; the tracker
// acts; the target acts, seeing the tracker's action if it wants to; the world steps; the
// reward shape scores the new relation; termination is checked; observers see the step.
#pragma once

#include <memory>
#include <vector>

#include "advat/params.h"
#include "advat/policy.h"
#include "advat/reward.h"
#include "advat/world.h"

namespace advat {

// When an episode ends. `terminated`: the target was lost for lost_steps consecutive steps.
// `truncated`: max_steps reached first. Never both.
struct EpisodeRules {
  enum class LostRule { kDistance, kReward };
  int max_steps = 500;
  int lost_steps = 10;
  LostRule lost_rule = LostRule::kDistance;
  double lost_distance = 6.0;  // kDistance: a step is "lost" when rho > lost_distance
  double lost_reward = -0.99;  // kReward: a step is "lost" when r_tracker <= lost_reward

  // Parameter specs of the `episode:` block, with the defaults of a world family.
  static ParamSpecs specs(WorldFamily family);
  static EpisodeRules from(const Params& p);
};

struct Transition {
  int t = 0;  // index of this step, from 0
  JointAction action;
  JointReward reward;
  Relation relation;   // after the move
  PerRole<Pose> pose;  // after the move
  int lost_steps = 0;  // consecutive lost steps so far
  bool terminated = false, truncated = false;
  bool done() const { return terminated || truncated; }
};

struct EpisodeStats {
  double tracker_return = 0;  // AR: summed tracker reward
  double target_return = 0;
  double penalty = 0;  // summed RewardShape::penalty (0 for zero-sum shapes)
  int length = 0;      // EL
  bool terminated = false, truncated = false;
  bool success = false;  // the episode reached max_steps
};

class StepObserver {
 public:
  virtual ~StepObserver() = default;
  virtual void on_reset(const World& /*world*/) {}
  virtual void on_step(const World& /*world*/, const Transition& /*tr*/) {}
};

class Match {
 public:
  Match(std::unique_ptr<World> world, std::unique_ptr<RewardShape> reward,
        std::unique_ptr<Policy> tracker, std::unique_ptr<Policy> target, EpisodeRules rules);

  // Starts an episode. The world, tracker and target draw from separate streams derived from
  // episode_seed, so one agent's randomness never shifts another's; each policy's
  // once-per-episode choices (Policy::start_episode) from yet another.
  void reset(uint64_t episode_seed);
  // Plays one step with the scenario's policies choosing; call only while !done().
  const Transition& step();
  // Plays one step with actions chosen elsewhere (a Python learner, a batched env); step()
  // is act() for both roles and then this, so both paths share the rules. Throws
  // advat::Error for an action out of range.
  const Transition& step(const JointAction& a);
  // The action the scenario's policy for `r` picks now, seeing what step() would show it;
  // for the target, tracker_action is the tracker's action of this step.
  int act(Role r, int tracker_action = -1);
  bool done() const { return last_.done(); }

  // reset + step until done; observers (may be null) see every step.
  EpisodeStats play_episode(uint64_t episode_seed, StepObserver* observer = nullptr);

  const World& world() const { return *world_; }
  World& world() { return *world_; }
  const RewardShape& reward() const { return *reward_; }
  const EpisodeRules& rules() const { return rules_; }
  const EpisodeStats& stats() const { return stats_; }
  const Transition& last() const { return last_; }
  Policy& policy(Role r) { return r == Role::kTracker ? *tracker_ : *target_; }
  const Policy& policy(Role r) const { return r == Role::kTracker ? *tracker_ : *target_; }
  // Seats `policy` in role `r` for the next episodes (the world, reward and the other policy
  // stay: a validation keeps one match and seats each new snapshot); only between episodes.
  // Returns the policy it replaces.
  std::unique_ptr<Policy> replace_policy(Role r, std::unique_ptr<Policy> policy);
  // The observation the agent will act on in the next step.
  const float* observation(Role r) const { return obs_[r].data(); }

 private:
  std::unique_ptr<World> world_;
  std::unique_ptr<RewardShape> reward_;
  std::unique_ptr<Policy> tracker_, target_;
  EpisodeRules rules_;
  PerRole<Rng> rng_;
  Rng world_rng_;
  PerRole<std::vector<float>> obs_;
  Transition last_;
  EpisodeStats stats_;
  int t_ = 0;
};

}  // namespace advat

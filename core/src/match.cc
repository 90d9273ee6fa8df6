#include "advat/match.h"

#include <cassert>

#include "advat/error.h"

namespace advat {

ParamSpecs EpisodeRules::specs(WorldFamily family) {
  const bool grid = family == WorldFamily::kGrid2d;
  ParamSpec lost_steps = ParamSpec::Int("lost_steps", grid ? 10 : 20, 1, 1000000,
                                        "the episode terminates after this many consecutive lost "
                                        "steps (2D paper: 10; the reference code ends at 11)");
  if (grid) lost_steps.profile("code", int64_t{11});
  return {
      ParamSpec::Int("max_steps", 500, 1, 1000000, "episode length limit (truncation)"),
      lost_steps,
      ParamSpec::Choice("lost_rule", grid ? "distance" : "reward", {"distance", "reward"},
                        "what makes a step lost: rho > lost_distance, or tracker reward <= "
                        "lost_reward (3D reference code)"),
      ParamSpec::Double("lost_distance", grid ? 6.0 : 5.0, 0, 1e9,
                        "distance beyond which the target counts as lost (rho_max)"),
      ParamSpec::Double("lost_reward", -0.99, -1e9, 1e9,
                        "tracker reward at or below which a step counts as lost"),
  };
}

EpisodeRules EpisodeRules::from(const Params& p) {
  EpisodeRules r;
  r.max_steps = static_cast<int>(p.get_int("max_steps"));
  r.lost_steps = static_cast<int>(p.get_int("lost_steps"));
  r.lost_rule = p.get_string("lost_rule") == "reward" ? LostRule::kReward : LostRule::kDistance;
  r.lost_distance = p.get_double("lost_distance");
  r.lost_reward = p.get_double("lost_reward");
  return r;
}

Match::Match(std::unique_ptr<World> world, std::unique_ptr<RewardShape> reward,
             std::unique_ptr<Policy> tracker, std::unique_ptr<Policy> target, EpisodeRules rules)
    : world_(std::move(world)),
      reward_(std::move(reward)),
      tracker_(std::move(tracker)),
      target_(std::move(target)),
      rules_(rules) {
  if (!world_ || !reward_ || !tracker_ || !target_)
    throw Error("a match needs a world, a reward shape and two policies");
  for (Role r : kRoles) obs_[r].assign(world_->spec().observation[r].size(), 0.0f);
  last_.terminated = true;  // not started: done() until reset()
}

std::unique_ptr<Policy> Match::replace_policy(Role r, std::unique_ptr<Policy> policy) {
  if (!policy) throw Error(std::string("Match::replace_policy: no policy given for the ") + role_name(r));
  if (!done()) throw Error("Match::replace_policy: an episode is being played");
  std::swap(r == Role::kTracker ? tracker_ : target_, policy);
  return policy;
}

void Match::reset(uint64_t episode_seed) {
  world_rng_.reseed(derive_seed(episode_seed, 0));
  rng_.tracker.reseed(derive_seed(episode_seed, 1));
  rng_.target.reseed(derive_seed(episode_seed, 2));
  world_->reset(world_rng_);
  // Streams 3 and 4: once-per-episode choices of each role's policy (a mixture's member).
  for (Role r : kRoles) {
    Rng episode_rng(derive_seed(episode_seed, 3 + uint64_t(index(r))));
    policy(r).start_episode(episode_rng);
  }
  t_ = 0;
  last_ = Transition{};
  last_.relation = world_->relation();
  for (Role r : kRoles) last_.pose[r] = world_->pose(r);
  stats_ = EpisodeStats{};
  for (Role r : kRoles) world_->observe(r, obs_[r].data());
}

int Match::act(Role r, int tracker_action) {
  assert(!done());
  PolicyInput in;
  in.t = t_;
  in.world = world_.get();
  in.role = r;
  in.observation = obs_[r].data();
  // The target acts second and may see the tracker's observation and action (paper eq. 7).
  if (r == Role::kTarget) {
    in.tracker_observation = obs_.tracker.data();
    in.tracker_action = tracker_action;
  }
  return policy(r).act(in, rng_[r]);
}

const Transition& Match::step() {
  JointAction a;
  a.tracker = act(Role::kTracker);
  a.target = act(Role::kTarget, a.tracker);
  return step(a);
}

const Transition& Match::step(const JointAction& a) {
  assert(!done());
  const WorldSpec& spec = world_->spec();
  for (Role r : kRoles)
    if (a[r] < 0 || a[r] >= spec.num_actions[r])
      throw Error("the " + std::string(role_name(r)) + " policy chose action " +
                  std::to_string(a[r]) + ", but the world has " +
                  std::to_string(spec.num_actions[r]) + " actions");

  world_->step(a);
  Transition& tr = last_;
  const int lost_before = tr.lost_steps;
  tr = Transition{};
  tr.t = t_;
  tr.action = a;
  tr.relation = world_->relation();
  for (Role r : kRoles) tr.pose[r] = world_->pose(r);
  tr.reward = (*reward_)(tr.relation);

  const bool lost = rules_.lost_rule == EpisodeRules::LostRule::kDistance
                        ? tr.relation.rho > rules_.lost_distance
                        : tr.reward.tracker <= rules_.lost_reward;
  tr.lost_steps = lost ? lost_before + 1 : 0;
  ++t_;
  tr.terminated = tr.lost_steps >= rules_.lost_steps;
  tr.truncated = !tr.terminated && t_ >= rules_.max_steps;

  stats_.tracker_return += tr.reward.tracker;
  stats_.target_return += tr.reward.target;
  stats_.penalty += reward_->penalty(tr.relation);
  stats_.length = t_;
  stats_.terminated = tr.terminated;
  stats_.truncated = tr.truncated;
  stats_.success = t_ >= rules_.max_steps;

  for (Role r : kRoles) world_->observe(r, obs_[r].data());
  return tr;
}

EpisodeStats Match::play_episode(uint64_t episode_seed, StepObserver* observer) {
  reset(episode_seed);
  if (observer) observer->on_reset(*world_);
  while (!done()) {
    const Transition& tr = step();
    if (observer) observer->on_step(*world_, tr);
  }
  return stats_;
}

}  // namespace advat

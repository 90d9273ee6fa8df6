// The game loop's contract: the tracker acts first, the target sees that action, the lost
// counter and the two kinds of episode end, per-agent random streams.
#include "advat/match.h"

#include <gtest/gtest.h>

#include <cmath>

#include "advat/error.h"

namespace advat {
namespace {

// Agents on a line; action 0 stays, 1 steps +1, 2 steps -1. rho = |target - tracker|.
class LineWorld : public World {
 public:
  LineWorld() {
    spec_.name = "line";
    spec_.observation = {Shape{1, 1, 1}, Shape{1, 1, 1}};
    spec_.num_actions = {3, 3};
    spec_.noop_action = 0;
  }
  const WorldSpec& spec() const override { return spec_; }
  Pose pose(Role r) const override { return {double(x_[r]), 0, 0}; }
  Relation relation() const override {
    double d = x_.target - x_.tracker;
    return {std::fabs(d), d >= 0 ? 0.0 : 180.0, std::fabs(d) <= 2};
  }
  const Occupancy& occupancy() const override { return occ_; }
  int action_toward(Role r, double x, double) const override {
    return x > x_[r] ? 1 : (x < x_[r] ? 2 : 0);
  }
  void reset(Rng& rng) override {
    x_.tracker = int(rng.uniform_int(int64_t{0}, int64_t{100}));
    x_.target = x_.tracker + 1;
  }
  void step(const JointAction& a) override {
    for (Role r : kRoles) x_[r] += a[r] == 1 ? 1 : (a[r] == 2 ? -1 : 0);
  }
  void observe(Role r, float* out) const override { out[0] = float(x_[r]); }
  std::string map_kind() const override { return "line"; }
  TopDown top_down() const override { return {}; }

 private:
  WorldSpec spec_;
  Occupancy occ_{1, 1};
  PerRole<int> x_;
};

class DistanceReward : public RewardShape {
 public:
  JointReward operator()(const Relation& rel) const override {
    double r1 = std::max(-1.0, 1.0 - rel.rho / 2.0);
    return {r1, -r1};
  }
  double bound() const override { return 1.0; }
};

class ScriptedPolicy : public Policy {
 public:
  explicit ScriptedPolicy(int action) : action_(action) {}
  int act(const PolicyInput& in, Rng&) override {
    seen_tracker_action = in.tracker_action;
    seen_t = in.t;
    return action_;
  }
  int action_;
  int seen_tracker_action = -7, seen_t = -1;
};

class RandomPolicy : public Policy {
 public:
  int act(const PolicyInput&, Rng& rng) override { return int(rng.uniform_int(3)); }
};

EpisodeRules rules(int max_steps, int lost_steps, double lost_distance) {
  EpisodeRules r;
  r.max_steps = max_steps;
  r.lost_steps = lost_steps;
  r.lost_distance = lost_distance;
  return r;
}

TEST(Match, TargetSeesTheTrackersActionOfThisStep) {
  auto tracker = std::make_unique<ScriptedPolicy>(1);
  auto target = std::make_unique<ScriptedPolicy>(1);
  ScriptedPolicy* tp = target.get();
  Match m(std::make_unique<LineWorld>(), std::make_unique<DistanceReward>(), std::move(tracker),
          std::move(target), rules(5, 10, 100));
  m.reset(1);
  m.step();
  EXPECT_EQ(tp->seen_tracker_action, 1);
  EXPECT_EQ(tp->seen_t, 0);
  m.step();
  EXPECT_EQ(tp->seen_t, 1);
}

TEST(Match, TruncatesAtMaxStepsWhenTargetStaysClose) {
  Match m(std::make_unique<LineWorld>(), std::make_unique<DistanceReward>(),
          std::make_unique<ScriptedPolicy>(1), std::make_unique<ScriptedPolicy>(1), rules(7, 3, 2));
  EpisodeStats e = m.play_episode(3);
  EXPECT_EQ(e.length, 7);
  EXPECT_TRUE(e.truncated);
  EXPECT_FALSE(e.terminated);
  EXPECT_TRUE(e.success);
  EXPECT_DOUBLE_EQ(e.tracker_return, 7 * 0.5);  // rho stays 1 -> r1 = 0.5
  EXPECT_DOUBLE_EQ(e.target_return, -7 * 0.5);
}

TEST(Match, TerminatesAfterLostStepsConsecutiveLostSteps) {
  // Tracker stays, target walks away: rho after step t is t + 2, lost once rho > 3, i.e.
  // from t = 2 on; with lost_steps 4 the episode ends after step t = 5 (length 6).
  Match m(std::make_unique<LineWorld>(), std::make_unique<DistanceReward>(),
          std::make_unique<ScriptedPolicy>(0), std::make_unique<ScriptedPolicy>(1),
          rules(100, 4, 3));
  m.reset(11);
  std::vector<int> lost;
  while (!m.done()) lost.push_back(m.step().lost_steps);
  EXPECT_EQ(lost, (std::vector<int>{0, 0, 1, 2, 3, 4}));
  EXPECT_TRUE(m.stats().terminated);
  EXPECT_FALSE(m.stats().truncated);
  EXPECT_FALSE(m.stats().success);
  EXPECT_EQ(m.stats().length, 6);
}

TEST(Match, LostCounterResetsWhenTargetComesBack) {
  // Target: away, away, back, back ... via a 4-step cycle; lost_steps never reached.
  class Cycle : public Policy {
   public:
    int act(const PolicyInput& in, Rng&) override { return (in.t % 4) < 2 ? 1 : 2; }
  };
  Match m(std::make_unique<LineWorld>(), std::make_unique<DistanceReward>(),
          std::make_unique<ScriptedPolicy>(0), std::make_unique<Cycle>(), rules(40, 2, 2));
  EpisodeStats e = m.play_episode(5);
  EXPECT_EQ(e.length, 40);
  EXPECT_TRUE(e.truncated);
}

TEST(Match, RewardRuleCountsLowTrackerRewardAsLost) {
  EpisodeRules r = rules(100, 2, 1e9);
  r.lost_rule = EpisodeRules::LostRule::kReward;
  r.lost_reward = 0.0;  // r1 <= 0 once rho >= 2
  Match m(std::make_unique<LineWorld>(), std::make_unique<DistanceReward>(),
          std::make_unique<ScriptedPolicy>(0), std::make_unique<ScriptedPolicy>(1), r);
  EpisodeStats e = m.play_episode(2);
  EXPECT_TRUE(e.terminated);
  EXPECT_EQ(e.length, 2);  // rho 2 then 3: two lost steps
}

TEST(Match, SameSeedSameEpisodeAndAgentsHaveSeparateStreams) {
  auto play = [](uint64_t seed) {
    Match m(std::make_unique<LineWorld>(), std::make_unique<DistanceReward>(),
            std::make_unique<RandomPolicy>(), std::make_unique<RandomPolicy>(),
            rules(200, 1000, 1e9));
    m.reset(seed);
    std::vector<int> a;
    while (!m.done()) {
      const Transition& t = m.step();
      a.push_back(t.action.tracker * 3 + t.action.target);
    }
    return a;
  };
  EXPECT_EQ(play(17), play(17));
  EXPECT_NE(play(17), play(18));
}

TEST(Match, OutOfRangeActionIsAClearError) {
  Match m(std::make_unique<LineWorld>(), std::make_unique<DistanceReward>(),
          std::make_unique<ScriptedPolicy>(9), std::make_unique<ScriptedPolicy>(0), rules(5, 5, 5));
  m.reset(1);
  try {
    m.step();
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("tracker policy chose action 9"), std::string::npos);
  }
}

TEST(Match, ExternalActionsReplayThePoliciesEpisode) {
  // step(a) with the actions step() chose, and act() asking the policies one role at a time,
  // give the same episode: the Python env and the CLI share one path.
  auto match = [] {
    return Match(std::make_unique<LineWorld>(), std::make_unique<DistanceReward>(),
                 std::make_unique<RandomPolicy>(), std::make_unique<RandomPolicy>(),
                 rules(60, 1000, 1e9));
  };
  Match a = match(), b = match();
  a.reset(23);
  b.reset(23);
  while (!a.done()) {
    const Transition& ta = a.step();
    JointAction ext;
    ext.tracker = b.act(Role::kTracker);
    ext.target = b.act(Role::kTarget, ext.tracker);
    const Transition& tb = b.step(ext);
    EXPECT_EQ(tb.action.tracker, ta.action.tracker);
    EXPECT_EQ(tb.action.target, ta.action.target);
    EXPECT_EQ(tb.pose.tracker.x, ta.pose.tracker.x);
    EXPECT_EQ(tb.pose.target.x, ta.pose.target.x);
    EXPECT_EQ(tb.reward.tracker, ta.reward.tracker);
    EXPECT_EQ(*b.observation(Role::kTarget), *a.observation(Role::kTarget));
  }
  EXPECT_TRUE(b.done());
  EXPECT_EQ(b.stats().length, 60);
  EXPECT_DOUBLE_EQ(b.stats().tracker_return, a.stats().tracker_return);
}

TEST(Match, ActShowsTheTargetTheGivenTrackerAction) {
  auto target = std::make_unique<ScriptedPolicy>(0);
  ScriptedPolicy* tp = target.get();
  Match m(std::make_unique<LineWorld>(), std::make_unique<DistanceReward>(),
          std::make_unique<ScriptedPolicy>(1), std::move(target), rules(5, 10, 100));
  m.reset(1);
  EXPECT_EQ(m.act(Role::kTarget, 2), 0);
  EXPECT_EQ(tp->seen_tracker_action, 2);
  m.step(JointAction{2, 1});
  EXPECT_EQ(m.last().action.tracker, 2);
  EXPECT_EQ(m.act(Role::kTarget, 1), 0);
  EXPECT_EQ(tp->seen_t, 1);
}

TEST(Match, OutOfRangeExternalActionIsAClearError) {
  Match m(std::make_unique<LineWorld>(), std::make_unique<DistanceReward>(),
          std::make_unique<ScriptedPolicy>(0), std::make_unique<ScriptedPolicy>(0), rules(5, 5, 5));
  m.reset(1);
  EXPECT_THROW(m.step(JointAction{0, 3}), Error);
  EXPECT_THROW(m.step(JointAction{-1, 0}), Error);
  EXPECT_EQ(m.step(JointAction{0, 0}).t, 0);  // a rejected action does not advance the episode
}

TEST(Match, AReplacedPolicyPlaysTheNextEpisodesAndOnlyBetweenEpisodes) {
  Match m(std::make_unique<LineWorld>(), std::make_unique<DistanceReward>(),
          std::make_unique<ScriptedPolicy>(1), std::make_unique<ScriptedPolicy>(1), rules(5, 9, 100));
  m.play_episode(3);
  EXPECT_EQ(m.last().action.tracker, 1);
  std::unique_ptr<Policy> old = m.replace_policy(Role::kTracker, std::make_unique<ScriptedPolicy>(2));
  ASSERT_NE(dynamic_cast<ScriptedPolicy*>(old.get()), nullptr);
  EXPECT_EQ(dynamic_cast<ScriptedPolicy*>(old.get())->action_, 1);
  m.play_episode(3);
  EXPECT_EQ(m.last().action.tracker, 2);
  EXPECT_EQ(m.last().action.target, 1);  // the other seat is untouched
  m.reset(4);
  EXPECT_THROW(m.replace_policy(Role::kTarget, std::make_unique<ScriptedPolicy>(0)), Error);
  EXPECT_THROW(m.replace_policy(Role::kTarget, nullptr), Error);
}

TEST(EpisodeRules, FamilyDefaultsFollowThePaper) {
  EpisodeRules grid =
      EpisodeRules::from(Params::defaults(EpisodeRules::specs(WorldFamily::kGrid2d), "episode"));
  EXPECT_EQ(grid.max_steps, 500);
  EXPECT_EQ(grid.lost_steps, 10);
  EXPECT_EQ(grid.lost_rule, EpisodeRules::LostRule::kDistance);
  EXPECT_DOUBLE_EQ(grid.lost_distance, 6.0);
  EpisodeRules three =
      EpisodeRules::from(Params::defaults(EpisodeRules::specs(WorldFamily::kPhysics3d), "episode"));
  EXPECT_EQ(three.lost_rule, EpisodeRules::LostRule::kReward);
  EXPECT_EQ(three.lost_steps, 20);
}

}  // namespace
}  // namespace advat

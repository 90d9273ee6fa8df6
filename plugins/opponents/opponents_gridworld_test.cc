// The scripted policies on the real 2D world, through the registry and the game loop: the
// oracle tracker never loses a navigator, a random tracker nearly always does.
#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "advat/match.h"
#include "advat/metrics.h"
#include "advat/registry.h"
#include "gridworld/gridworld.h"
#include "opponents/opponents.h"

namespace advat::opponents {
namespace {

template <typename Entry>
Params defaults_for(const Entry& e, const WorldSpec& ws, const std::string& owner) {
  ParamSpecs specs = e.params;
  if (e.adapt_defaults) e.adapt_defaults(ws, specs);
  return Params::defaults(specs, owner);
}

std::unique_ptr<Match> gridworld_match(const std::string& map, const std::string& tracker,
                                       const std::string& target) {
  const Registry& reg = Registry::global();
  const WorldEntry& we = reg.worlds.get("gridworld");
  Params wp = Params::defaults(we.params, "world 'gridworld'");
  wp.set("map", map);
  std::unique_ptr<World> world = we.make(wp);
  const WorldSpec& ws = world->spec();
  const RewardEntry& re = reg.rewards.get("pzr");
  auto reward = re.make(defaults_for(re, ws, "reward 'pzr'"));
  PerRole<std::unique_ptr<Policy>> agent;
  for (Role r : kRoles) {
    const std::string& name = r == Role::kTracker ? tracker : target;
    const PolicyEntry& pe = reg.policies.get(name);
    agent[r] = pe.make(defaults_for(pe, ws, "policy '" + name + "'"), PolicyContext{&ws, r});
  }
  EpisodeRules rules =
      EpisodeRules::from(Params::defaults(EpisodeRules::specs(ws.family), "episode"));
  return std::make_unique<Match>(std::move(world), std::move(reward), std::move(agent.tracker),
                                 std::move(agent.target), rules);
}

TEST(OpponentsOnGridworld, OracleNeverLosesANavigator) {
  for (const char* map : {"block", "maze"}) {
    auto m = gridworld_match(map, "oracle", "navigator");
    EvalSummary s;
    for (uint64_t ep = 0; ep < 8; ++ep) {
      EpisodeStats e = m->play_episode(1000 + ep);
      s.add(e);
      EXPECT_EQ(e.length, 500) << map << " episode " << ep;
      EXPECT_TRUE(e.truncated);
      // Path distance stays <= 2 once caught, so rho <= 2 and r1 >= 1 - 2 * 2 / 6.
      EXPECT_GT(e.tracker_return, 500.0 / 3) << map << " episode " << ep;
    }
    // Measured about 295 (block) and 294 (maze) over 100 episodes: a chaser as fast as its
    // target stays about one cell behind it (r1 = 2/3 per step), and closes in only when the
    // target turns or bumps.
    EXPECT_GT(s.ar.mean(), 250) << map;
  }
}

// On the target's cell the oracle holds by bumping a wall, so it stays while the target stays
// (action_toward alone would step off, as a hold aimed at the blocked cell once did).
TEST(OpponentsOnGridworld, OracleOnTheTargetsCellStaysThere) {
  gridworld::GridWorld w;
  // (2, 2) with only the cell below blocked, then a dead end open only upwards.
  const std::vector<gridworld::GridMap> maps = {
      gridworld::GridMap::from_rows({"#####", "##.##", "#...#", "#####"}),
      gridworld::GridMap::from_rows({"#####", "##.##", "##.##", "#####"})};
  for (size_t k = 0; k < maps.size(); ++k) {
    const gridworld::GridMap& map = maps[k];
    const Cell at{2, 2};
    w.set_state(map, at, at);
    OraclePolicy oracle(4);
    PolicyInput in;
    in.role = Role::kTracker;
    in.world = &w;
    Rng rng(5);
    for (int t = 0; t < 20; ++t) {
      JointAction a;
      a.tracker = oracle.act(in, rng);
      a.target = gridworld::kDown;  // into the wall below: the target stays
      w.step(a);
      ASSERT_EQ(w.cell(Role::kTracker), at) << "step " << t << ", map " << k;
      ASSERT_EQ(w.cell(Role::kTarget), at);
    }
  }
}

TEST(OpponentsOnGridworld, RandomTrackerLosesANavigator) {
  auto m = gridworld_match("block", "random", "navigator");
  int lost = 0;
  for (uint64_t ep = 0; ep < 20; ++ep) lost += m->play_episode(2000 + ep).terminated;
  EXPECT_GE(lost, 18);
}

TEST(OpponentsOnGridworld, SameSeedSameEpisode) {
  auto a = gridworld_match("maze", "rambler", "navigator");
  auto b = gridworld_match("maze", "rambler", "navigator");
  for (uint64_t ep = 0; ep < 3; ++ep) {
    EpisodeStats x = a->play_episode(77 + ep), y = b->play_episode(77 + ep);
    EXPECT_EQ(x.length, y.length);
    EXPECT_EQ(x.tracker_return, y.tracker_return);
    EXPECT_EQ(x.target_return, y.target_return);
  }
}

}  // namespace
}  // namespace advat::opponents

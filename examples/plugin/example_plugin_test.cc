// The example plugin's tests, built against an installed advat: the built example_plugin.so
// is loaded as advat would load it, its world passes the same conformance harness as the
// built-in worlds (advat::conformance), and its policies do what their summaries say.
#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "advat/config.h"
#include "advat/error.h"
#include "advat/plugin.h"
#include "advat/registry.h"
#include "advat/rng.h"
#include "allocation_counter.h"
#include "world_conformance.h"

namespace {

// open_field from the registry, the way a scenario builds it, with some parameters changed.
std::unique_ptr<advat::World> make_open_field(int size, int view) {
  advat::load_plugin(EXAMPLE_PLUGIN);  // a no-op after the first call
  const advat::WorldEntry& e = advat::Registry::global().worlds.get("open_field");
  advat::Params p = advat::Params::defaults(e.params, "world 'open_field'");
  p.set("size", int64_t(size));
  p.set("view", int64_t(view));
  return e.make(p);
}

void run_conformance(int size, int view) {
  auto make_world = [=] { return make_open_field(size, view); };
  auto make_reward = [&] { return advat::registered_reward("gaussian", make_world()->spec()); };
  advat::check_world_conformance(make_world, make_reward);
}

TEST(OpenField, ConformanceDefaultSize) { ASSERT_NO_FATAL_FAILURE(run_conformance(20, 5)); }
TEST(OpenField, ConformanceSmallestField) { ASSERT_NO_FATAL_FAILURE(run_conformance(3, 1)); }
TEST(OpenField, ConformanceWindowLargerThanField) {
  ASSERT_NO_FATAL_FAILURE(run_conformance(4, 9));
}

TEST(OpenField, StepAndObserveNeverAllocate) {
  auto w = make_open_field(20, 5);
  advat::Rng rng(7);
  w->reset(rng);
  std::vector<float> obs(w->spec().observation.tracker.size());
  const long before = advat::testing::allocations();
  for (int t = 0; t < 100; ++t) {
    w->step({t % 5, (t + 2) % 5});
    w->observe(advat::Role::kTracker, obs.data());
    w->observe(advat::Role::kTarget, obs.data());
  }
  EXPECT_EQ(advat::testing::allocations(), before);
}

TEST(OpenField, EvenViewIsAUserError) {
  try {
    make_open_field(20, 4);
    FAIL() << "no error";
  } catch (const advat::Error& e) {
    EXPECT_EQ(std::string(e.what()), "view must be odd, got 4");
  }
}

// The scenario shipped with the example (copied next to the .so by the build).
std::unique_ptr<advat::Match> scenario_match(const std::vector<std::string>& overrides = {}) {
  return advat::make_match(advat::load_scenario(EXAMPLE_SCENARIO, overrides));
}

TEST(ExampleScenario, ZigzagPlaysItsLegs) {
  auto m = scenario_match({"target.leg=3", "target.first=left", "target.second=up"});
  m->reset(1);
  const std::vector<int> expected = {2, 2, 2, 0, 0, 0, 2, 2, 2};  // left x3, up x3, left x3
  std::vector<int> played;
  for (size_t i = 0; i < expected.size(); ++i) played.push_back(m->step().action.target);
  EXPECT_EQ(played, expected);
}

TEST(ExampleScenario, ChaserNeverLosesTheZigzagTarget) {
  auto m = scenario_match();
  for (uint64_t seed = 0; seed < 5; ++seed) {
    const advat::EpisodeStats st = m->play_episode(seed);
    EXPECT_TRUE(st.success) << "seed " << seed << ": lost after " << st.length << " steps";
    EXPECT_EQ(st.length, m->rules().max_steps);
  }
}

TEST(ExampleScenario, ZigzagWithAnUnknownActionNamesTheChoices) {
  try {
    scenario_match({"target.first=rihgt"});
    FAIL() << "no error";
  } catch (const advat::Error& e) {
    EXPECT_EQ(std::string(e.what()),
              "target policy 'zigzag': world 'open_field' has no action 'rihgt' (did you mean "
              "'right'?); its actions: up, down, left, right, stay");
  }
}

}  // namespace

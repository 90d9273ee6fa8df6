// Grid-world throughput: joint steps per second, each including both agents' observations
// (step + observe(tracker) + observe(target)) and a reset every 500 steps, called through the
// World interface as the game loop does. Target: >= 2M joint steps/s on one core.
#include <benchmark/benchmark.h>

#include <memory>
#include <vector>

#include "gridworld/gridworld.h"

namespace advat::gridworld {
namespace {

constexpr int kResetEvery = 500;
constexpr int kActionTable = 4096;  // power of two

GridWorldConfig config_of(const benchmark::State& state) {
  GridWorldConfig c;
  c.map = state.range(0) ? GridWorldConfig::MapKind::kMaze : GridWorldConfig::MapKind::kBlock;
  c.encoding =
      state.range(1) ? GridWorldConfig::Encoding::kOnehot : GridWorldConfig::Encoding::kRaw;
  return c;
}

void BM_GridJointStep(benchmark::State& state) {
  std::unique_ptr<World> world = std::make_unique<GridWorld>(config_of(state));
  const WorldSpec& spec = world->spec();
  Rng rng(1);
  std::vector<JointAction> actions(kActionTable);
  for (auto& a : actions) {
    a.tracker = static_cast<int>(rng.uniform_int(uint64_t(spec.num_actions.tracker)));
    a.target = static_cast<int>(rng.uniform_int(uint64_t(spec.num_actions.target)));
  }
  std::vector<float> obs_tracker(spec.observation.tracker.size());
  std::vector<float> obs_target(spec.observation.target.size());
  world->reset(rng);
  int64_t i = 0;
  int since_reset = 0;
  for (auto _ : state) {
    world->step(actions[i++ & (kActionTable - 1)]);
    world->observe(Role::kTracker, obs_tracker.data());
    world->observe(Role::kTarget, obs_target.data());
    benchmark::DoNotOptimize(obs_tracker.data());
    benchmark::DoNotOptimize(obs_target.data());
    benchmark::ClobberMemory();
    if (++since_reset == kResetEvery) {
      world->reset(rng);
      since_reset = 0;
    }
  }
  state.counters["joint_steps/s"] =
      benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_GridJointStep)
    ->ArgNames({"maze", "onehot"})
    ->Args({0, 0})
    ->Args({1, 0})
    ->Args({0, 1})
    ->Args({1, 1});

// A reset alone (new map + start cells), to see its share of the number above.
void BM_GridReset(benchmark::State& state) {
  GridWorld world(config_of(state));
  Rng rng(2);
  for (auto _ : state) {
    world.reset(rng);
    benchmark::DoNotOptimize(world.cell(Role::kTarget));
  }
  state.counters["resets/s"] =
      benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_GridReset)->ArgNames({"maze", "onehot"})->Args({0, 0})->Args({1, 0});

}  // namespace
}  // namespace advat::gridworld

BENCHMARK_MAIN();

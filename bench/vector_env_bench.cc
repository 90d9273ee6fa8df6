// The core's vector of episodes (advat/vector_env.h): env steps per second (wall clock) of
// B grid-world matches (block map), both roles' actions from the caller as in a batched learner,
// for 1 and 2 threads. Goal: 2 threads at B = 256 >= 1.7x one thread.
//   ./build/bench/vector_env_bench   (from the source root: it reads scenarios/)
#include <benchmark/benchmark.h>

#include <vector>

#include "advat/config.h"
#include "advat/rng.h"
#include "advat/vector_env.h"

namespace advat {
namespace {

constexpr int kActionTable = 64;  // steps of pre-drawn actions, cycled

void BM_VectorEnvStep(benchmark::State& state) {
  const int num_envs = int(state.range(0)), threads = int(state.range(1));
  // 500-step episodes (as grid_bench): random actions would otherwise lose the target
  // within ~45 steps and time mostly resets.
  const Scenario s = load_scenario("scenarios/grid_block_ram.yaml",
                                   {"episode.lost_steps=100000", "episode.max_steps=500"});
  VectorEnv v(s, num_envs, threads, std::nullopt, "random");
  Rng rng(1);
  std::vector<int64_t> actions(size_t(kActionTable) * 2 * num_envs);
  for (auto& a : actions) a = int64_t(rng.uniform_int(uint64_t(4)));
  v.reset(1);
  int64_t k = 0;
  for (auto _ : state) {
    v.step(actions.data() + size_t(k++ % kActionTable) * 2 * num_envs);
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * num_envs);
  state.counters["threads"] = v.threads();
}
BENCHMARK(BM_VectorEnvStep)
    ->ArgNames({"B", "threads"})
    ->Args({256, 1})
    ->Args({256, 2})
    ->Args({32, 1})
    ->Args({32, 2})
    ->UseRealTime();

}  // namespace
}  // namespace advat

BENCHMARK_MAIN();

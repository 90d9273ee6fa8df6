// Whole-training throughput of the A3C learner on the 2D grid: env steps per second of
// wall time with 1 and 2 workers, for AD-VAT (both agents learn) and for a tracker that
// learns against the scripted Nav target. Run from the source root:
//   ./build/bench/train_bench
#include <benchmark/benchmark.h>

#include <filesystem>

#include "advat/csv.h"
#include "advat/learner.h"
#include "advat/registry.h"

namespace {
namespace fs = std::filesystem;

void BM_Train(benchmark::State& state, const char* config) {
  const int workers = int(state.range(0));
  const int64_t updates = 3000;
  int64_t steps = 0;
  for (auto _ : state) {
    const fs::path out = fs::temp_directory_path() / "advat_train_bench";
    fs::remove_all(out);
    fs::create_directories(out);
    advat::TrainRun run = advat::load_train_config(
        config, {"learner.workers=" + std::to_string(workers),
                 "learner.global_updates=" + std::to_string(updates),
                 "learner.progress_seconds=3600", "validation.every=1000000000",
                 "validation.episodes=1", "validation.scenario=../scenarios/grid_block_ram.yaml"});
    run.out_dir = out.string();
    advat::Registry::global().learners.get(run.learner_name).make(run.learner)->train(run);
    auto rows = advat::read_csv((out / "metrics.csv").string());
    steps += std::stoll(rows.back()[1]);
    fs::remove_all(out);
  }
  state.counters["env_steps_per_s"] =
      benchmark::Counter(double(steps), benchmark::Counter::kIsRate);
}

BENCHMARK_CAPTURE(BM_Train, advat_2d, "configs/advat_2d.yaml")
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kSecond)
    ->UseRealTime()
    ->Iterations(1);
BENCHMARK_CAPTURE(BM_Train, tracker_vs_nav_2d, "configs/nav_2d.yaml")
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kSecond)
    ->UseRealTime()
    ->Iterations(1);

}  // namespace

BENCHMARK_MAIN();

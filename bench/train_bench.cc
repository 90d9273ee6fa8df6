// Whole-training throughput of the learners, 2D grid and 3D DR room: env steps per second
// of wall time with 1 and 2 workers (threads), for AD-VAT (both agents learn) and for a
// tracker that learns against the scripted Nav target; advat_2d_a2c is AD-VAT by the
// batched a2c learner, right after advat_2d by a3c. Validation runs once, at the end (one
// episode). Run from the source root:
//   ./build/bench/train_bench                          # all, about 4 minutes
//   ./build/bench/train_bench --benchmark_filter=3d    # the 3D ones
//   ./build/bench/train_bench --benchmark_filter='advat_2d(_a2c)?/2'   # a2c vs a3c
#include <benchmark/benchmark.h>

#include <filesystem>

#include "advat/csv.h"
#include "advat/learner.h"
#include "advat/registry.h"

namespace {
namespace fs = std::filesystem;

void BM_Train(benchmark::State& state, const char* config, const char* validation,
              int64_t updates) {
  const int workers = int(state.range(0));
  int64_t steps = 0;
  for (auto _ : state) {
    const fs::path out = fs::temp_directory_path() / "advat_train_bench";
    fs::remove_all(out);
    fs::create_directories(out);
    advat::TrainRun run = advat::load_train_config(
        config, {"learner.workers=" + std::to_string(workers),
                 "learner.global_updates=" + std::to_string(updates),
                 "learner.progress_seconds=3600", "validation.every=1000000000",
                 "validation.episodes=1", std::string("validation.scenario=") + validation});
    run.out_dir = out.string();
    advat::Registry::global().learners.get(run.learner_name).make(run.learner)->train(run);
    auto rows = advat::read_csv((out / "metrics.csv").string());
    steps += std::stoll(rows.back()[1]);
    fs::remove_all(out);
  }
  state.counters["env_steps_per_s"] =
      benchmark::Counter(double(steps), benchmark::Counter::kIsRate);
}

struct TrainCase {
  const char* name;
  const char* config;
  const char* validation;  // relative to the config, as the configs name scenarios
  int64_t updates;
};
constexpr TrainCase kCases[] = {
    {"advat_2d", "configs/advat_2d.yaml", "../scenarios/grid_block_ram.yaml", 3000},
    // 24 rollouts of 128 x 20 steps: about the 60k env steps of the a3c case.
    {"advat_2d_a2c", "configs/advat_2d_a2c.yaml", "../scenarios/grid_block_ram.yaml", 24},
    {"tracker_vs_nav_2d", "configs/nav_2d.yaml", "../scenarios/grid_block_ram.yaml", 3000},
    {"advat_3d", "configs/advat_3d.yaml", "../scenarios/ode_dr_room.yaml", 150},
    {"tracker_vs_nav_3d", "configs/nav_3d.yaml", "../scenarios/ode_dr_room.yaml", 300},
};

}  // namespace

int main(int argc, char** argv) {
  for (const TrainCase& c : kCases)
    benchmark::RegisterBenchmark(c.name, BM_Train, c.config, c.validation, c.updates)
        ->Arg(1)
        ->Arg(2)
        ->Unit(benchmark::kSecond)
        ->UseRealTime()
        ->Iterations(1);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  return 0;
}

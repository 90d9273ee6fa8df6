// Meta-game solver cost: one certified zero-sum solution (both LPs, polish if needed) of a
// random m x (m + 2) game, and one general-sum multi-start search of a random m x m game.
// What matters is that a bootstrap of hundreds of resamples of a population of tens of
// agents stays interactive.
#include <benchmark/benchmark.h>

#include "advat/rng.h"
#include "advat/lab/nash.h"

namespace advat::lab {
namespace {

Eigen::MatrixXd random_game(Eigen::Index m, Eigen::Index n, uint64_t seed) {
  Rng rng(seed);
  Eigen::MatrixXd a(m, n);
  for (Eigen::Index i = 0; i < a.size(); ++i) a.data()[i] = rng.uniform(-300, 300);
  return a;
}

void BM_ZeroSum(benchmark::State& state) {
  const auto m = state.range(0);
  std::vector<Eigen::MatrixXd> games;
  for (uint64_t k = 0; k < 16; ++k) games.push_back(random_game(m, m + 2, k));
  size_t k = 0, uncertified = 0;
  for (auto _ : state) uncertified += !solve_zero_sum(games[k++ % games.size()]).certified;
  state.counters["uncertified"] = double(uncertified);
}
BENCHMARK(BM_ZeroSum)->Arg(3)->Arg(10)->Arg(25)->Arg(50)->Unit(benchmark::kMillisecond);

void BM_GeneralSum(benchmark::State& state) {
  const auto m = state.range(0);
  const auto a = random_game(m, m, 1), b = random_game(m, m, 2);
  size_t found = 0;
  for (auto _ : state) found = solve_general_sum(a, b).size();
  state.counters["equilibria"] = double(found);
}
BENCHMARK(BM_GeneralSum)->Arg(2)->Arg(4)->Arg(8)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace advat::lab

BENCHMARK_MAIN();

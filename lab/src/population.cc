#include "advat/lab/population.h"

#include <fmt/format.h>

#include <cmath>

#include "advat/error.h"

namespace advat::lab {

std::vector<ZeroSumSolution> nash_of_prefixes(const Eigen::MatrixXd& a, const SolverOptions& o) {
  std::vector<ZeroSumSolution> out;
  const Eigen::Index n = std::min(a.rows(), a.cols());
  for (Eigen::Index k = 1; k <= n; ++k) out.push_back(solve_zero_sum(a.topLeftCorner(k, k), o));
  return out;
}

CyclingTest cycling_test(const EpisodeGame& g, double z) {
  const int n = int(g.trackers.size());
  if (n != int(g.targets.size()))
    throw Error(
        fmt::format("the cycling test needs the same snapshots on both sides; got {} "
                    "trackers and {} targets",
                    n, g.targets.size()));
  const int episodes = int(g.episodes.size());
  if (episodes < 2)
    throw Error(
        fmt::format("the cycling test needs at least 2 episodes per cell (got {}): the "
                    "standard error of a paired difference is undefined with one",
                    episodes));
  CyclingTest t;
  t.z = z;
  t.episodes = episodes;
  for (int i = 1; i < n; ++i)
    for (int j = 0; j < i; ++j) {
      CyclingPair p;
      p.later = i, p.earlier = j;
      double sum = 0, sum_later = 0, sum_earlier = 0;
      for (const auto& e : g.episodes) {
        sum_later += e(i, j), sum_earlier += e(j, j);
        sum += e(i, j) - e(j, j);
      }
      p.later_ar = sum_later / episodes, p.earlier_ar = sum_earlier / episodes;
      p.difference = sum / episodes;
      double ss = 0;
      for (const auto& e : g.episodes) ss += std::pow(e(i, j) - e(j, j) - p.difference, 2);
      p.se = std::sqrt(ss / (episodes - 1) / episodes);
      p.cycles = p.difference < -z * p.se;
      t.pairs.push_back(p);
    }
  return t;
}

int CyclingTest::cycling() const {
  int c = 0;
  for (const auto& p : pairs) c += p.cycles;
  return c;
}

std::string CyclingTest::verdict(const std::vector<std::string>& trackers,
                                 const std::vector<std::string>& targets) const {
  const int m = int(pairs.size()), c = cycling();
  // One-sided normal tail beyond z: how many pairs would cross by chance alone.
  const double chance = 0.5 * std::erfc(z / std::sqrt(2.0)) * m;
  const std::string rule = fmt::format(
      "a later tracker losing to an earlier target by more than {:g} se of the paired "
      "difference over {} episodes; about {:.1f} expected by chance",
      z, episodes, chance);
  if (c == 0) return fmt::format("no cycling detected: 0 of {} pairs has {}", m, rule);
  const CyclingPair* worst = nullptr;
  for (const auto& p : pairs)
    if (p.cycles && (!worst || p.difference / p.se < worst->difference / worst->se)) worst = &p;
  auto name = [](const std::vector<std::string>& names, int k) {
    return k < int(names.size()) ? names[k] : std::to_string(k);
  };
  return fmt::format(
      "cycling: {} of {} pairs have {}; strongest: tracker {} vs target {}, {:.4g} ± {:.3g} "
      "below tracker {}",
      c, m, rule, name(trackers, worst->later), name(targets, worst->earlier), -worst->difference,
      worst->se, name(trackers, worst->earlier));
}

}  // namespace advat::lab

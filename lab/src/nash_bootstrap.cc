#include "advat/lab/nash_bootstrap.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "advat/error.h"
#include "advat/lab/stats.h"
#include "advat/rng.h"

namespace advat::lab {

BootstrapResult bootstrap_zero_sum(const EpisodeGame& g, int resamples, uint64_t seed,
                                   const SolverOptions& o, double confidence) {
  if (resamples < 1) throw Error("--bootstrap needs at least one resample");
  const size_t k = g.episodes.size();
  BootstrapResult r;
  r.resamples = resamples;
  r.tracker_support = Eigen::VectorXd::Zero(Eigen::Index(g.trackers.size()));
  r.target_support = Eigen::VectorXd::Zero(Eigen::Index(g.targets.size()));
  std::vector<double> values;
  for (int b = 0; b < resamples; ++b) {
    Rng rng(derive_seed(seed, uint64_t(b)));
    Eigen::MatrixXd a = Eigen::MatrixXd::Zero(g.episodes[0].rows(), g.episodes[0].cols());
    for (size_t e = 0; e < k; ++e) a += g.episodes[rng.uniform_int(uint64_t(k))];
    const ZeroSumSolution s = solve_zero_sum(a / double(k), o);
    values.push_back(s.value);
    r.uncertified += !s.certified;
    r.tracker_support += (s.x.array() > 1e-6).cast<double>().matrix();
    r.target_support += (s.y.array() > 1e-6).cast<double>().matrix();
  }
  std::sort(values.begin(), values.end());
  r.value_low = percentile(values, 0.5 * (1 - confidence));
  r.value_high = percentile(values, 1 - 0.5 * (1 - confidence));
  r.tracker_support /= double(resamples);
  r.target_support /= double(resamples);
  return r;
}

}  // namespace advat::lab

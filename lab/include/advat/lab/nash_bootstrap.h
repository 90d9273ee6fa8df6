// Sampling uncertainty of a zero-sum meta-game's solution: the episodes are resampled with
// replacement, the same episode indices in every cell (so common random numbers stay paired),
// and the game solved again for each resample.
#pragma once

#include <Eigen/Dense>
#include <cstdint>

#include "advat/lab/meta_game.h"
#include "advat/lab/nash.h"

namespace advat::lab {

struct BootstrapResult {
  int resamples = 0;
  double value_low = 0, value_high = 0;             // percentile interval of the value
  Eigen::VectorXd tracker_support, target_support;  // fraction of resamples with p > 1e-6
  int uncertified = 0;  // resamples whose solution missed the gap tolerance
};

// `confidence` 0.95 gives the 2.5% and 97.5% percentiles. Resample b draws its episode
// indices from Rng(derive_seed(seed, b)), so the result depends on the seed only.
BootstrapResult bootstrap_zero_sum(const EpisodeGame& g, int resamples, uint64_t seed,
                                   const SolverOptions& o = {}, double confidence = 0.95);

}  // namespace advat::lab

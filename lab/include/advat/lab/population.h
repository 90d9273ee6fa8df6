// One training run's snapshots as a meta-game over time (`advat population`): the zero-sum
// meta-Nash of the first k snapshots of each side as k grows, and a paired test of whether
// the adversary cycles (a later tracker losing to an earlier target).
#pragma once

#include <Eigen/Dense>
#include <string>
#include <vector>

#include "advat/lab/meta_game.h"
#include "advat/lab/nash.h"

namespace advat::lab {

// solutions[k - 1] is the zero-sum solution of a's leading k x k block (the first k tracker
// and target snapshots), k = 1 .. min(rows, cols).
std::vector<ZeroSumSolution> nash_of_prefixes(const Eigen::MatrixXd& a,
                                              const SolverOptions& o = {});

// One tested pair: the later tracker i against the earlier target j (j < i), compared with
// tracker j, the target's contemporary, against the same target over the same episodes.
struct CyclingPair {
  int later = 0, earlier = 0;           // i, j: snapshot indices, training order
  double later_ar = 0, earlier_ar = 0;  // mean AR(t_i, g_j), AR(t_j, g_j)
  double difference = 0;                // mean over episodes e of AR_e(t_i,g_j) - AR_e(t_j,g_j)
  double se = 0;        // its standard error: sample sd of the paired differences / sqrt(n)
  bool cycles = false;  // difference < -z se
};

struct CyclingTest {
  double z = 2;
  int episodes = 0;
  std::vector<CyclingPair> pairs;  // every j < i, ordered by i then j
  int cycling() const;
  // "cycling: N of M pairs ..." or "no cycling detected: ...", one line.
  std::string verdict(const std::vector<std::string>& trackers,
                      const std::vector<std::string>& targets) const;
};

// The test on a per-episode game whose k-th tracker and k-th target are the same training
// snapshot (a square game in training order). A pair cycles when the later tracker does
// worse against the earlier target than that target's contemporary by more than z standard
// errors of the paired difference. Needs at least 2 episodes (else the se is undefined) and
// throws advat::Error otherwise or when the game is not square.
CyclingTest cycling_test(const EpisodeGame& g, double z = 2);

}  // namespace advat::lab

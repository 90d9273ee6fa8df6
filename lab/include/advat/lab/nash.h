// Nash equilibria of a two-player meta-game in mixed strategies, solved with NLopt and
// certified independently of the solver (zero-sum: the duality gap; general-sum: NashConv).
#pragma once

#include <Eigen/Dense>
#include <cstdint>
#include <string>
#include <vector>

namespace advat::lab {

struct SolverOptions {
  // An answer is certified when its gap (NashConv) is at most tolerance x the payoff range.
  double tolerance = 1e-9;
  uint64_t seed = 1;        // general-sum multi-start points (and nlopt::srand)
  int starts = 0;           // general-sum random starts; 0: max(64, 16 (m + n))
  int max_evaluations = 0;  // per NLopt run; 0: 400 per variable + 2000
};

// The zero-sum game A (row player maximises x^T A y): maximin x, minimax y.
struct ZeroSumSolution {
  Eigen::VectorXd x, y;  // on the simplex (clipped and renormalised)
  double lower = 0;      // min_j (A^T x)_j: what x guarantees
  double upper = 0;      // max_i (A y)_i: what y concedes at most
  double value = 0;      // (lower + upper) / 2
  double gap = 0;        // upper - lower >= 0
  std::string solver;    // the steps that produced the answer, e.g. "LD_SLSQP+support"
  bool certified = false;
  std::string status;  // "optimal", or why not
};
ZeroSumSolution solve_zero_sum(const Eigen::MatrixXd& a, const SolverOptions& o = {});

// An equilibrium of the bimatrix game (A for the row player, B for the column player).
struct Equilibrium {
  Eigen::VectorXd x, y;
  double row_value = 0, column_value = 0;  // x^T A y, x^T B y
  double nash_conv = 0;  // sum over both players of (best-response payoff - payoff)
  std::string solver;
  bool certified = false;
  std::string status;
};
// Equilibria found by the Mangasarian-Stone program from the uniform profile, every pure
// profile (up to 1024 cells; then every pure equilibrium is found) and seeded random starts,
// de-duplicated, certified ones only (an empty result means none was found), ordered by
// row_value, then column_value, both descending.
std::vector<Equilibrium> solve_general_sum(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                                           const SolverOptions& o = {});

// The certificates, computed from the matrices alone.
double zero_sum_gap(const Eigen::MatrixXd& a, const Eigen::VectorXd& x, const Eigen::VectorXd& y);
double nash_conv(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, const Eigen::VectorXd& x,
                 const Eigen::VectorXd& y);
// Negative entries set to 0, then scaled to sum 1 (uniform if nothing is left).
Eigen::VectorXd to_simplex(const Eigen::VectorXd& v);

}  // namespace advat::lab

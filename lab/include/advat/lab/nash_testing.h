// Known-answer games for the meta-game solvers and the checks every answer must pass,
// whichever way it was produced: from the library, or from `advat nash` read back from its
// CSV files. Failures are reported through gtest with the game's name.
#pragma once

#include <Eigen/Dense>
#include <string>
#include <utility>
#include <vector>

#include "advat/lab/nash.h"

namespace advat::lab {

struct KnownZeroSum {
  std::string name;
  Eigen::MatrixXd a;  // the row player (tracker) maximises
  double value = 0;
  Eigen::VectorXd x, y;        // the optimal mixtures when unique; empty when not
  std::vector<int> zero_rows;  // rows every optimal mixture leaves out (dominated)
};
const std::vector<KnownZeroSum>& known_zero_sum_games();

struct KnownGeneralSum {
  std::string name;
  Eigen::MatrixXd a, b;  // row and column player's payoffs
  std::vector<std::pair<Eigen::VectorXd, Eigen::VectorXd>> equilibria;  // all of them
};
const std::vector<KnownGeneralSum>& known_general_sum_games();

// Mixtures on the simplex; the gap recomputed from the matrix, and the reported one, within
// `tol` of 0; the value within `tol`; the unique mixtures, dominated rows; status "optimal".
void check_zero_sum_answer(const KnownZeroSum& g, const ZeroSumSolution& s, double tol = 1e-6);
// Exactly the known equilibria, each certified (NashConv recomputed and reported <= tol).
void check_general_sum_answer(const KnownGeneralSum& g, const std::vector<Equilibrium>& found,
                              double tol = 1e-6);

// For the CLI: the game as a payoff table (trackers T0.., targets G0..; columns tracker,
// target, ar_mean and, with b, target_return_mean), and the answer read back from
// DIR/nash.csv and DIR/value.csv as docs/csv.md describes them.
void write_payoff_csv(const std::string& path, const Eigen::MatrixXd& a,
                      const Eigen::MatrixXd& b = {});
ZeroSumSolution read_zero_sum_answer(const std::string& dir);
std::vector<Equilibrium> read_general_sum_answer(const std::string& dir);

}  // namespace advat::lab

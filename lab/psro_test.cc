// The PSRO loop on small games with known answers, driven by an enumeration oracle (the
// best existing pure strategy of a fixed game stands in for a deep-RL training), and the
// meta solvers on hand-computed games.
#include "advat/lab/psro.h"

#include <gtest/gtest.h>

#include <map>

namespace advat::lab {
namespace {

// Strategies are the rows and columns of `game`; each cell's episodes are its payoff plus
// one noise value per episode shared by every cell (common random numbers).
class EnumerationOracle : public PsroOracle {
 public:
  EnumerationOracle(Eigen::MatrixXd game, std::vector<std::string> names)
      : game_(std::move(game)), names_(std::move(names)) {}

  std::vector<std::vector<double>> play(const std::string&, const std::vector<CellRef>& cells,
                                        const std::vector<std::string>& trackers,
                                        const std::vector<std::string>& targets) override {
    std::vector<std::vector<double>> out;
    for (const auto& c : cells) {
      const double v = game_(pure(trackers[c.tracker]), pure(targets[c.target]));
      out.push_back({});
      for (double noise : kNoise) out.back().push_back(v + noise);
    }
    ++plays_;
    return out;
  }

  BestResponses best_responses(int k, const MetaStrategies& mix,
                               const std::vector<std::string>& trackers,
                               const std::vector<std::string>& targets) override {
    // The mixtures as distributions over the game's pure strategies.
    Eigen::VectorXd x = Eigen::VectorXd::Zero(game_.rows()),
                    y = Eigen::VectorXd::Zero(game_.cols());
    for (size_t i = 0; i < trackers.size(); ++i)
      x(pure(trackers[i])) += mix.tracker(Eigen::Index(i));
    for (size_t j = 0; j < targets.size(); ++j) y(pure(targets[j])) += mix.target(Eigen::Index(j));
    Eigen::Index row = 0, column = 0;
    (game_ * y).maxCoeff(&row);  // ties: the first
    (game_.transpose() * x).minCoeff(&column);
    return {names_[size_t(row)] + "#" + std::to_string(k),
            names_[size_t(column)] + "#" + std::to_string(k), 100.0};
  }

  // "P#3" -> the index of P.
  Eigen::Index pure(const std::string& label) const {
    const std::string name = label.substr(0, label.find('#'));
    return Eigen::Index(std::find(names_.begin(), names_.end(), name) - names_.begin());
  }
  int plays() const { return plays_; }

  static constexpr double kNoise[4] = {-1.0, 0.5, 1.5, -1.0};

 private:
  Eigen::MatrixXd game_;
  std::vector<std::string> names_;
  int plays_ = 0;
};

Eigen::MatrixXd rock_paper_scissors() {
  Eigen::MatrixXd a(3, 3);
  a << 0, -1, 1,  //
      1, 0, -1,   //
      -1, 1, 0;
  return a;
}

// Probability mass of each pure strategy in a mixture over labels.
std::map<std::string, double> mass(const std::vector<std::string>& labels,
                                   const Eigen::VectorXd& p) {
  std::map<std::string, double> m;
  for (size_t i = 0; i < labels.size(); ++i)
    m[labels[i].substr(0, labels[i].find('#'))] += p(Eigen::Index(i));
  return m;
}

PsroLoopOptions options(MetaSolver solver, int iterations) {
  PsroLoopOptions o;
  o.solver = solver;
  o.iterations = iterations;
  o.bootstrap.samples = 200;
  return o;
}

TEST(Psro, NashMetaSolverFindsTheRockPaperScissorsEquilibrium) {
  EnumerationOracle oracle(rock_paper_scissors(), {"R", "P", "S"});
  std::vector<int> seen;
  PsroLoopOptions o = options(MetaSolver::kNash, 4);
  o.on_iteration = [&](const PsroIteration& it) { seen.push_back(it.iteration); };
  const PsroLoopResult r = run_psro_loop(oracle, {"R"}, {"R"}, o);
  ASSERT_EQ(r.iterations.size(), 4u);
  EXPECT_EQ(seen, (std::vector<int>{1, 2, 3, 4}));
  EXPECT_EQ(oracle.plays(), 5);  // the initial table, then one row and column per iteration

  // R vs R: paper beats it for both sides, a gain of 1 each.
  const PsroIteration& first = r.iterations[0];
  EXPECT_EQ(first.trackers, 1);
  EXPECT_NEAR(first.meta_value.mean, 0, 1e-12);
  EXPECT_NEAR(first.br_tracker_value, 1, 1e-12);
  EXPECT_NEAR(first.br_target_value, -1, 1e-12);
  EXPECT_NEAR(first.nash_conv.mean, 2, 1e-12);
  // Common noise cancels in NashConv: every episode gives the same value.
  EXPECT_NEAR(first.nash_conv.lo, 2, 1e-12);
  EXPECT_NEAR(first.nash_conv.hi, 2, 1e-12);
  // ... but not in the value, whose episodes differ.
  EXPECT_LT(first.meta_value.lo, first.meta_value.hi);
  EXPECT_DOUBLE_EQ(r.iterations[1].env_steps, 200);

  // Once R, P and S are in, the meta-Nash is uniform and nothing gains against it.
  const PsroIteration& last = r.iterations.back();
  EXPECT_NEAR(last.nash_conv.mean, 0, 1e-6);
  EXPECT_NEAR(last.meta_value.mean, 0, 1e-6);
  for (const auto& [name, p] : mass(last.tracker_labels, last.mix.tracker))
    EXPECT_NEAR(p, 1.0 / 3, 1e-6) << name;
  for (const auto& [name, p] : mass(r.targets, r.final_nash.target))
    EXPECT_NEAR(p, 1.0 / 3, 1e-6) << name;
  EXPECT_EQ(r.trackers.size(), 5u);
  EXPECT_EQ(r.final_payoff.rows(), 5);
}

TEST(Psro, IteratedBestResponseCyclesOnRockPaperScissors) {
  // `last` answers only the newest strategy: R -> P -> S -> R ..., never converging.
  EnumerationOracle oracle(rock_paper_scissors(), {"R", "P", "S"});
  const PsroLoopResult r = run_psro_loop(oracle, {"R"}, {"R"}, options(MetaSolver::kLast, 6));
  for (const auto& it : r.iterations) EXPECT_NEAR(it.nash_conv.mean, 2, 1e-12) << it.iteration;
  EXPECT_EQ(r.trackers[3], "R#3");
  EXPECT_EQ(r.targets[6], "R#6");
}

TEST(Psro, FictitiousPlayDrivesNashConvDownOnRockPaperScissors) {
  EnumerationOracle oracle(rock_paper_scissors(), {"R", "P", "S"});
  const PsroLoopResult r = run_psro_loop(oracle, {"R"}, {"R"}, options(MetaSolver::kUniform, 30));
  EXPECT_NEAR(r.iterations[0].nash_conv.mean, 2, 1e-12);
  EXPECT_LT(r.iterations.back().nash_conv.mean, 0.5);
  for (const auto& [name, p] : mass(r.trackers, r.final_nash.tracker))
    EXPECT_NEAR(p, 1.0 / 3, 1e-6) << name;
}

// A = [[4, 0], [1, 2]], both strategies in the population from the start.
Eigen::MatrixXd two_by_two() {
  Eigen::MatrixXd a(2, 2);
  a << 4, 0, 1, 2;
  return a;
}

TEST(Psro, UniformAndLastMetaSolversOnAHandComputedGame) {
  const Eigen::MatrixXd a = two_by_two();
  const MetaStrategies u = solve_meta_game(MetaSolver::kUniform, a);
  EXPECT_DOUBLE_EQ(u.tracker.transpose() * a * u.target, 1.75);
  const MetaStrategies l = solve_meta_game(MetaSolver::kLast, a);
  EXPECT_DOUBLE_EQ(l.tracker.transpose() * a * l.target, 2);
  // Nash: x = (1/5, 4/5), y = (2/5, 3/5), value 8/5.
  const MetaStrategies n = solve_meta_game(MetaSolver::kNash, a);
  EXPECT_NEAR(n.tracker(0), 0.2, 1e-7);
  EXPECT_NEAR(n.target(0), 0.4, 1e-7);

  // One iteration of the loop. Uniform: rows earn (2, 1.5) against y, so the tracker answers
  // with a (2); columns concede (2.5, 1) to x, so the target answers with b (1): NashConv 1.
  for (const auto& [solver, value, br_tracker, br_target] :
       {std::tuple{MetaSolver::kUniform, 1.75, 2.0, 1.0},
        // Last: (b, b) is worth 2; a tracker answers with b (2), a target with a (1).
        std::tuple{MetaSolver::kLast, 2.0, 2.0, 1.0},
        std::tuple{MetaSolver::kNash, 1.6, 1.6, 1.6}}) {
    EnumerationOracle oracle(a, {"a", "b"});
    const PsroLoopResult r = run_psro_loop(oracle, {"a", "b"}, {"a", "b"}, options(solver, 1));
    const PsroIteration& it = r.iterations.at(0);
    SCOPED_TRACE(meta_solver_names()[size_t(solver)]);
    EXPECT_NEAR(it.meta_value.mean, value, 1e-7);
    EXPECT_NEAR(it.br_tracker_value, br_tracker, 1e-7);
    EXPECT_NEAR(it.br_target_value, br_target, 1e-7);
    EXPECT_NEAR(it.nash_conv.mean, br_tracker - br_target, 1e-7);
  }
}

TEST(Prd, AverageOfRockPaperScissorsIsUniform) {
  const MetaStrategies p = projected_replicator_dynamics(rock_paper_scissors());
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(p.tracker(i), 1.0 / 3, 0.02) << i;
    EXPECT_NEAR(p.target(i), 1.0 / 3, 0.02) << i;
  }
  EXPECT_NEAR(p.tracker.sum(), 1, 1e-12);
}

TEST(Prd, ConvergesToTheEquilibriumOfAGameWithADominantStrategy) {
  // Row 1 dominates; against it the target's column 2 is best: the pure equilibrium (1, 2).
  Eigen::MatrixXd a(3, 3);
  a << 1, 2, 0,  //
      3, 4, 2,   //
      0, 1, -1;
  const MetaStrategies p = projected_replicator_dynamics(a);
  EXPECT_GT(p.tracker(1), 0.95);
  EXPECT_GT(p.target(2), 0.95);
  // Scale does not matter: payoffs are normalised first.
  const MetaStrategies q = projected_replicator_dynamics(100 * a.array() + 7);
  EXPECT_NEAR((p.tracker - q.tracker).norm(), 0, 1e-9);
}

TEST(Prd, MatchesTheMixedEquilibriumOfAHandComputedGame) {
  const MetaStrategies p = projected_replicator_dynamics(two_by_two(), {.iterations = 100000});
  EXPECT_NEAR(p.tracker(0), 0.2, 0.03);
  EXPECT_NEAR(p.target(0), 0.4, 0.03);
}

TEST(MetaSolver, NamesRoundTripAndUnknownOnesAreRefused) {
  for (const auto& n : meta_solver_names())
    EXPECT_EQ(meta_solver_names()[size_t(meta_solver_from_name(n))], n);
  EXPECT_THROW(meta_solver_from_name("fp"), Error);
}

}  // namespace
}  // namespace advat::lab

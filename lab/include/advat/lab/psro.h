// `advat psro`: Policy-Space Response Oracles. Starting from given populations of trackers
// and targets, each iteration solves the meta-game of the payoff table so far (the
// tracker's AR, zero-sum), trains a deep-RL best response of each role against the other
// role's meta-mixture, and adds both, filling only their new row and column by cross-play.
// The loop is separate from its oracle, so a known-answer game can drive it in tests.
#pragma once

#include <Eigen/Dense>
#include <cstdint>
#include <functional>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "advat/lab/runner.h"
#include "advat/lab/stats.h"
#include "advat/types.h"

namespace advat::lab {

// How a meta-strategy is chosen from the payoff table (rows: trackers, maximising).
enum class MetaSolver {
  kNash,     // the certified zero-sum solution of solve_zero_sum
  kUniform,  // uniform over each population: fictitious play
  kPrd,      // projected replicator dynamics, the average of its iterates
  kLast,     // the newest strategy of each role: iterated best response
};
// "nash", "uniform", "prd", "last".
const std::vector<std::string>& meta_solver_names();
MetaSolver meta_solver_from_name(const std::string& name);  // one of the names above

struct MetaStrategies {
  Eigen::VectorXd tracker, target;  // on the simplex, in population order
};

// Projected replicator dynamics (Lanctot et al. 2017): Euler steps of the replicator
// equation for both players at once, each step's probabilities clipped at gamma / n and
// renormalised, started at uniform; the answer is the mean of the iterates.
// Payoffs are mapped affinely onto [0, 1] first, so `dt` means the same for any scale.
struct PrdOptions {
  int iterations = 20000;
  double dt = 1e-2;
  double gamma = 1e-6;
};
MetaStrategies projected_replicator_dynamics(const Eigen::MatrixXd& a, const PrdOptions& o = {});

MetaStrategies solve_meta_game(MetaSolver solver, const Eigen::MatrixXd& a);

// What the loop needs from the world: payoffs of cells and best responses.
class PsroOracle {
 public:
  virtual ~PsroOracle() = default;
  struct CellRef {
    size_t tracker, target;
  };
  // The tracker's payoff of each cell, one value per episode (the same episode count and
  // seeds in every cell: common random numbers). `tracker_labels`/`target_labels` are the
  // populations at the time of the call; `batch` names the call ("init", "iter1", ...).
  virtual std::vector<std::vector<double>> play(const std::string& batch,
                                                const std::vector<CellRef>& cells,
                                                const std::vector<std::string>& tracker_labels,
                                                const std::vector<std::string>& target_labels) = 0;
  struct BestResponses {
    std::string tracker, target;  // labels of the new strategies
    double env_steps = 0;         // spent training both
  };
  // Trains a tracker against the target meta-mixture and a target against the tracker
  // meta-mixture of `iteration` (from 1); the strategies become playable under the labels.
  virtual BestResponses best_responses(int iteration, const MetaStrategies& mix,
                                       const std::vector<std::string>& tracker_labels,
                                       const std::vector<std::string>& target_labels) = 0;
};

// One row of psro.csv.
struct PsroIteration {
  int iteration = 0;
  int trackers = 0, targets = 0;  // the populations the meta-game was solved over
  double env_steps = 0;           // of every best response so far, this iteration's included
  double wall_seconds = 0;
  Interval meta_value;          // x^T A y of the meta-strategies, interval over episodes
  double br_tracker_value = 0;  // the new tracker against the target mixture
  double br_target_value = 0;   // the tracker mixture against the new target
  Interval nash_conv;           // br_tracker_value - br_target_value, interval over episodes
  MetaStrategies mix;
  std::vector<std::string> tracker_labels, target_labels;  // populations of the meta-game
};

struct PsroLoopOptions {
  int iterations = 1;
  MetaSolver solver = MetaSolver::kNash;
  BootstrapOptions bootstrap;
  // Called as each iteration ends (psro.csv is written there).
  std::function<void(const PsroIteration&)> on_iteration;
};
struct PsroLoopResult {
  std::vector<PsroIteration> iterations;
  std::vector<std::string> trackers, targets;  // the final populations
  Eigen::MatrixXd final_payoff;                // the mean payoffs of the final table
  MetaStrategies final_nash;                   // its zero-sum Nash, whatever the meta solver
};
// Plays the initial table (every tracker x every target), then runs the iterations.
PsroLoopResult run_psro_loop(PsroOracle& oracle, std::vector<std::string> trackers,
                             std::vector<std::string> targets, const PsroLoopOptions& o);

struct PsroOptions {
  std::string config;                  // a PSRO config
  std::vector<std::string> overrides;  // key.path=value, applied to it
  std::string out = "runs/psro";
  int iterations = 0;  // > 0: overrides the config's `iterations`
  PoolOptions pool;    // the best-response trainings (budget: global updates of each)
  // Called once the tables are written, with the run directory, psro.png, psro.ipynb and
  // what they show (the program draws them through the Python exporter); may be empty.
  std::function<void(const std::string& dir, const std::string& png, const std::string& notebook,
                     const std::string& what)>
      draw_plots;
};
// Every check run_psro makes of its config before it trains or plays, with the same errors:
// the config and o.overrides read, the initial population built and loaded (every scenario,
// every agent, each initial agent playing its role), `best_response:` (both roles' first
// trainings against uniform mixtures must train their role) and `statistics:`. Creates and
// writes nothing (it reads the files the config names); a command-line key only some
// trainings accept is said on `log`. Whether o.out holds a run of another config is
// run_psro's own check. Throws advat::Error.
void check_psro_config(const PsroOptions& o, std::ostream& log);
// The first iteration's best-response trainings of both roles (against uniform mixtures of
// the initial population; later iterations differ in their opponent, seed and warm start
// only), the config checked as check_psro_config does: what a best response is trained
// with. o.pool.budget, when set, comes on top (the runner's --budget).
PerRole<Trial> psro_first_best_response_trials(const PsroOptions& o, std::ostream& log);
// `advat psro`: resumable (finished cells and best responses are kept; an interrupted best
// response is trained again from its start, so a one-worker run's psro.csv does not depend
// on interruptions). Writes psro.csv, meta_strategies.csv, tracker_mixture.yaml and
// target_mixture.yaml into o.out, then has o.draw_plots draw psro.png; prints on `log`.
void run_psro(const PsroOptions& o, std::ostream& log);

}  // namespace advat::lab

// The PSRO loop and its meta solvers, apart from how cells are played and best responses
// trained (PsroOracle), so that the loop can be tested on a game with a known answer.
#include <fmt/format.h>

#include <algorithm>
#include <chrono>

#include "advat/error.h"
#include "advat/lab/nash.h"
#include "advat/lab/psro.h"

namespace advat::lab {

const std::vector<std::string>& meta_solver_names() {
  static const std::vector<std::string> names = {"nash", "uniform", "prd", "last"};
  return names;
}

MetaSolver meta_solver_from_name(const std::string& name) {
  const auto& names = meta_solver_names();
  const auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end())
    throw Error(
        fmt::format("unknown meta solver '{}'; expected one of {}", name, fmt::join(names, ", ")));
  return MetaSolver(it - names.begin());
}

namespace {

// Every entry at least `floor`, then scaled to sum 1.
Eigen::VectorXd floor_and_normalise(Eigen::VectorXd p, double floor) {
  p = p.cwiseMax(floor);
  return p / p.sum();
}

}  // namespace

MetaStrategies projected_replicator_dynamics(const Eigen::MatrixXd& a, const PrdOptions& o) {
  const Eigen::Index m = a.rows(), n = a.cols();
  MetaStrategies mean{Eigen::VectorXd::Zero(m), Eigen::VectorXd::Zero(n)};
  Eigen::VectorXd x = Eigen::VectorXd::Constant(m, 1.0 / double(m));
  Eigen::VectorXd y = Eigen::VectorXd::Constant(n, 1.0 / double(n));
  const double lo = a.minCoeff(), range = a.maxCoeff() - lo;
  if (!(range > 0)) return {x, y};  // a constant game: every mixture is an equilibrium
  const Eigen::MatrixXd u = (a.array() - lo) / range;  // the tracker's payoff, in [0, 1]
  for (int t = 0; t < o.iterations; ++t) {
    const Eigen::VectorXd fx = u * y;                 // each tracker's payoff against y
    const Eigen::VectorXd fy = -(u.transpose() * x);  // each target's payoff against x
    const Eigen::VectorXd nx = x.array() * (1 + o.dt * (fx.array() - x.dot(fx)));
    const Eigen::VectorXd ny = y.array() * (1 + o.dt * (fy.array() - y.dot(fy)));
    x = floor_and_normalise(nx, o.gamma / double(m));
    y = floor_and_normalise(ny, o.gamma / double(n));
    mean.tracker += x;
    mean.target += y;
  }
  mean.tracker /= double(std::max(1, o.iterations));
  mean.target /= double(std::max(1, o.iterations));
  return mean;
}

MetaStrategies solve_meta_game(MetaSolver solver, const Eigen::MatrixXd& a) {
  const Eigen::Index m = a.rows(), n = a.cols();
  switch (solver) {
    case MetaSolver::kNash: {
      if (m * n == 1) return {Eigen::VectorXd::Ones(1), Eigen::VectorXd::Ones(1)};
      const ZeroSumSolution s = solve_zero_sum(a);
      return {s.x, s.y};
    }
    case MetaSolver::kUniform:
      return {Eigen::VectorXd::Constant(m, 1.0 / double(m)),
              Eigen::VectorXd::Constant(n, 1.0 / double(n))};
    case MetaSolver::kPrd:
      return projected_replicator_dynamics(a);
    case MetaSolver::kLast:
      break;
  }
  MetaStrategies last{Eigen::VectorXd::Zero(m), Eigen::VectorXd::Zero(n)};
  last.tracker(m - 1) = 1;
  last.target(n - 1) = 1;
  return last;
}

namespace {

// The per-episode payoffs of every cell played so far: cells[i][j][episode].
class EpisodeTable {
 public:
  void resize(size_t m, size_t n) {
    cells_.resize(m);
    for (auto& row : cells_) row.resize(n);
  }
  void set(size_t i, size_t j, std::vector<double> episodes) {
    if (episodes.empty() || (episodes_ != 0 && episodes.size() != episodes_))
      throw Error(fmt::format("psro: cell {} x {} has {} episodes, expected {}", i, j,
                              episodes.size(), episodes_));
    episodes_ = episodes.size();
    cells_[i][j] = std::move(episodes);
  }
  size_t episodes() const { return episodes_; }
  const std::vector<double>& cell(size_t i, size_t j) const { return cells_[i][j]; }
  Eigen::MatrixXd mean(size_t m, size_t n) const {
    Eigen::MatrixXd a(m, n);
    for (size_t i = 0; i < m; ++i)
      for (size_t j = 0; j < n; ++j) {
        double s = 0;
        for (double v : cells_[i][j]) s += v;
        a(Eigen::Index(i), Eigen::Index(j)) = s / double(cells_[i][j].size());
      }
    return a;
  }

 private:
  std::vector<std::vector<std::vector<double>>> cells_;
  size_t episodes_ = 0;
};

double mean_of(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return s / double(v.size());
}

}  // namespace

PsroLoopResult run_psro_loop(PsroOracle& oracle, std::vector<std::string> trackers,
                             std::vector<std::string> targets, const PsroLoopOptions& o) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  EpisodeTable table;
  auto play = [&](const std::string& batch, const std::vector<PsroOracle::CellRef>& refs) {
    table.resize(trackers.size(), targets.size());
    auto results = oracle.play(batch, refs, trackers, targets);
    if (results.size() != refs.size())
      throw Error(fmt::format("psro: {} cells played, {} asked", results.size(), refs.size()));
    for (size_t c = 0; c < refs.size(); ++c)
      table.set(refs[c].tracker, refs[c].target, std::move(results[c]));
  };
  std::vector<PsroOracle::CellRef> all;
  for (size_t i = 0; i < trackers.size(); ++i)
    for (size_t j = 0; j < targets.size(); ++j) all.push_back({i, j});
  play("init", all);

  PsroLoopResult result;
  double env_steps = 0;
  for (int k = 1; k <= o.iterations; ++k) {
    const size_t m = trackers.size(), n = targets.size();
    PsroIteration it;
    it.iteration = k;
    it.trackers = int(m), it.targets = int(n);
    it.tracker_labels = trackers, it.target_labels = targets;
    it.mix = solve_meta_game(o.solver, table.mean(m, n));
    const Eigen::VectorXd &x = it.mix.tracker, &y = it.mix.target;

    const PsroOracle::BestResponses br = oracle.best_responses(k, it.mix, trackers, targets);
    env_steps += br.env_steps;
    trackers.push_back(br.tracker);
    targets.push_back(br.target);
    // Only the new row and column are new cells.
    std::vector<PsroOracle::CellRef> fresh;
    for (size_t j = 0; j <= n; ++j) fresh.push_back({m, j});
    for (size_t i = 0; i < m; ++i) fresh.push_back({i, n});
    play(fmt::format("iter{}", k), fresh);

    // Per episode, so that the intervals resample episodes with their common seeds.
    const size_t e_count = table.episodes();
    std::vector<double> value(e_count, 0), br_tracker(e_count, 0), br_target(e_count, 0),
        conv(e_count);
    for (size_t e = 0; e < e_count; ++e) {
      for (size_t i = 0; i < m; ++i)
        for (size_t j = 0; j < n; ++j)
          value[e] += x(Eigen::Index(i)) * y(Eigen::Index(j)) * table.cell(i, j)[e];
      for (size_t j = 0; j < n; ++j) br_tracker[e] += y(Eigen::Index(j)) * table.cell(m, j)[e];
      for (size_t i = 0; i < m; ++i) br_target[e] += x(Eigen::Index(i)) * table.cell(i, n)[e];
      conv[e] = br_tracker[e] - br_target[e];
    }
    it.env_steps = env_steps;
    it.meta_value = bootstrap_mean(value, o.bootstrap);
    it.br_tracker_value = mean_of(br_tracker);
    it.br_target_value = mean_of(br_target);
    it.nash_conv = bootstrap_mean(conv, o.bootstrap);
    it.wall_seconds = std::chrono::duration<double>(Clock::now() - start).count();
    if (o.on_iteration) o.on_iteration(it);
    result.iterations.push_back(std::move(it));
  }
  result.final_payoff = table.mean(trackers.size(), targets.size());
  result.final_nash = solve_meta_game(MetaSolver::kNash, result.final_payoff);
  result.trackers = std::move(trackers);
  result.targets = std::move(targets);
  return result;
}

}  // namespace advat::lab

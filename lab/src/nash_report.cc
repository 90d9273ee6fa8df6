#include "advat/lab/nash_report.h"

#include <fmt/format.h>
#include <fmt/ostream.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <optional>

#include "advat/csv.h"
#include "advat/error.h"
#include "advat/evaluate.h"
#include "advat/lab/meta_game.h"
#include "advat/lab/nash.h"
#include "advat/lab/nash_bootstrap.h"

namespace advat::lab {
namespace fs = std::filesystem;
using Eigen::VectorXd;

namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

TableQuery query_of(const NashOptions& o) {
  TableQuery q;
  q.metric = o.metric;
  if (o.game == "general-sum") q.target_metric = o.target_metric;
  for (const auto& w : o.where) {
    const size_t eq = w.find('=');
    if (eq == std::string::npos || eq == 0)
      throw Error(fmt::format("--where '{}': expected COLUMN=VALUE", w));
    q.where.emplace_back(w.substr(0, eq), w.substr(eq + 1));
  }
  return q;
}

// The per-episode table's matrices, reordered to the payoff table's strategies.
EpisodeGame episodes_for(const MetaGame& g, const NashOptions& o) {
  EpisodeGame e = load_episode_table(o.episodes_csv, query_of(o));
  auto order = [&](const std::vector<std::string>& want, const std::vector<std::string>& have,
                   const char* role) {
    std::vector<std::string> a = want, b = have;
    std::sort(a.begin(), a.end()), std::sort(b.begin(), b.end());
    if (a != b)
      throw Error(fmt::format("{}: its {}s ({}) are not those of {} ({})", o.episodes_csv, role,
                              join_names(have), o.payoff, join_names(want)));
    std::vector<int> idx;
    for (const auto& n : want)
      idx.push_back(int(std::find(have.begin(), have.end(), n) - have.begin()));
    return idx;
  };
  const auto ri = order(g.trackers, e.trackers, "tracker"),
             ci = order(g.targets, e.targets, "target");
  for (auto& m : e.episodes) m = m(ri, ci).eval();
  e.trackers = g.trackers, e.targets = g.targets;
  return e;
}

// One row of nash.csv, and its printed twin.
struct StrategyRow {
  std::string role, strategy;
  double probability, payoff_vs_mix, support_frequency;
  int equilibrium;
};
struct ValueRow {
  std::string game;
  double value, value_low, value_high, gap;
  std::string solver, status;
  int equilibrium;
  double target_value;
};

void add_strategies(std::vector<StrategyRow>& rows, const MetaGame& g, const VectorXd& x,
                    const VectorXd& y, const Eigen::MatrixXd& b, int eq,
                    const std::optional<BootstrapResult>& boot) {
  const VectorXd ay = g.tracker_payoff * y, bx = b.transpose() * x;
  for (size_t i = 0; i < g.trackers.size(); ++i)
    rows.push_back(
        {"tracker", g.trackers[i], x(i), ay(i), boot ? boot->tracker_support(i) : kNan, eq});
  for (size_t j = 0; j < g.targets.size(); ++j)
    rows.push_back(
        {"target", g.targets[j], y(j), bx(j), boot ? boot->target_support(j) : kNan, eq});
}

void write_results(const std::string& out, const std::vector<StrategyRow>& strategies,
                   const std::vector<ValueRow>& values) {
  CsvWriter n(
      (fs::path(out) / "nash.csv").string(),
      {"role", "strategy", "probability", "payoff_vs_mix", "support_frequency", "equilibrium"});
  for (const auto& r : strategies)
    n.row() << r.role << r.strategy << r.probability << r.payoff_vs_mix << r.support_frequency
            << r.equilibrium;
  CsvWriter v((fs::path(out) / "value.csv").string(),
              {"game", "value", "value_low", "value_high", "gap", "solver", "status", "equilibrium",
               "target_value"});
  for (const auto& r : values)
    v.row() << r.game << r.value << r.value_low << r.value_high << r.gap << r.solver << r.status
            << r.equilibrium << r.target_value;
}

void print_results(const std::vector<StrategyRow>& strategies, const std::vector<ValueRow>& values,
                   int bootstrap, std::ostream& log) {
  for (const auto& v : values) {
    fmt::print(log, "\n{} equilibrium {}: value {:.6g} (target {:.6g}), {} {:.3g}, {}, {}\n",
               v.game, v.equilibrium, v.value, v.target_value,
               v.game == "zero-sum" ? "gap" : "NashConv", v.gap, v.solver, v.status);
    if (bootstrap)
      fmt::print(log, "95% bootstrap interval of the value [{:.6g}, {:.6g}] over {} resamples\n",
                 v.value_low, v.value_high, bootstrap);
    fmt::print(log, "  {:<8} {:<20} {:>11} {:>14}{}\n", "role", "strategy", "probability",
               "payoff_vs_mix", bootstrap ? "  support_frequency" : "");
    for (const auto& r : strategies) {
      if (r.equilibrium != v.equilibrium) continue;
      fmt::print(log, "  {:<8} {:<20} {:>11.6f} {:>14.6g}", r.role, r.strategy, r.probability,
                 r.payoff_vs_mix);
      if (bootstrap) fmt::print(log, "  {:>17.3f}", r.support_frequency);
      fmt::print(log, "\n");
    }
  }
}

void write_command(const NashOptions& o) {
  YAML::Emitter y;
  y << YAML::BeginMap << YAML::Key << "payoff" << YAML::Value << o.payoff << YAML::Key << "metric"
    << YAML::Value << o.metric << YAML::Key << "game" << YAML::Value << o.game;
  if (o.game == "general-sum") y << YAML::Key << "target_metric" << YAML::Value << o.target_metric;
  y << YAML::Key << "where" << YAML::Value << YAML::Flow << o.where;
  y << YAML::Key << "bootstrap" << YAML::Value << o.bootstrap;
  if (o.bootstrap) y << YAML::Key << "episodes_csv" << YAML::Value << o.episodes_csv;
  y << YAML::Key << "seed" << YAML::Value << o.seed << YAML::EndMap;
  write_file_atomic((fs::path(o.out) / "command.yaml").string(), std::string(y.c_str()) + "\n");
}

}  // namespace

bool run_nash(const NashOptions& o, std::ostream& log) {
  if (o.bootstrap && o.episodes_csv.empty())
    throw Error("--bootstrap needs --episodes-csv FILE (per-episode results such as eval.csv)");
  if (o.bootstrap && o.game != "zero-sum")
    throw Error("--bootstrap works with --game zero-sum only");
  const MetaGame g = load_payoff_table(o.payoff, query_of(o));
  std::optional<EpisodeGame> episodes;
  if (o.bootstrap) episodes = episodes_for(g, o);

  SolverOptions so;
  so.seed = o.seed;
  std::vector<StrategyRow> strategies;
  std::vector<ValueRow> values;
  if (o.game == "zero-sum") {
    const auto s = solve_zero_sum(g.tracker_payoff, so);
    std::optional<BootstrapResult> boot;
    if (episodes) boot = bootstrap_zero_sum(*episodes, o.bootstrap, o.seed, so);
    add_strategies(strategies, g, s.x, s.y, -g.tracker_payoff, 0, boot);
    std::string status = s.status;
    if (boot && boot->uncertified)
      status += fmt::format("; {} of {} resamples uncertified", boot->uncertified, o.bootstrap);
    values.push_back({"zero-sum", s.value, boot ? boot->value_low : kNan,
                      boot ? boot->value_high : kNan, s.gap, s.solver, status, 0, -s.value});
  } else {
    const auto eqs = solve_general_sum(g.tracker_payoff, g.target_payoff, so);
    for (size_t k = 0; k < eqs.size(); ++k) {
      const auto& e = eqs[k];
      add_strategies(strategies, g, e.x, e.y, g.target_payoff, int(k), std::nullopt);
      values.push_back({"general-sum", e.row_value, kNan, kNan, e.nash_conv, e.solver, e.status,
                        int(k), e.column_value});
    }
  }
  make_dirs(o.out);
  write_command(o);
  write_results(o.out, strategies, values);
  fmt::print(log, "{} meta-game of {}: {} trackers x {} targets, tracker payoff {}\n", o.game,
             o.payoff, g.trackers.size(), g.targets.size(), o.metric);
  print_results(strategies, values, o.bootstrap, log);
  if (values.empty()) {
    fmt::print(log, "no certified equilibrium found; try another --seed\n");
    return false;
  }
  fmt::print(log, "\nresults in {}/nash.csv and {}/value.csv\n", o.out, o.out);
  const bool all_certified = std::all_of(values.begin(), values.end(), [](const ValueRow& v) {
    return v.status.rfind("optimal", 0) == 0 || v.status == "equilibrium";
  });
  return all_certified;
}

}  // namespace advat::lab

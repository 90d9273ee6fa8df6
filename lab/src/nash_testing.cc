#include "advat/lab/nash_testing.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>

#include "advat/csv.h"

namespace advat::lab {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

MatrixXd mat(std::initializer_list<std::initializer_list<double>> rows) {
  MatrixXd m(rows.size(), rows.begin()->size());
  int i = 0;
  for (const auto& r : rows) {
    int j = 0;
    for (double v : r) m(i, j++) = v;
    ++i;
  }
  return m;
}
VectorXd vec(std::initializer_list<double> v) {
  VectorXd out(v.size());
  int i = 0;
  for (double d : v) out(i++) = d;
  return out;
}

void expect_on_simplex(const VectorXd& p, Eigen::Index n, const std::string& what) {
  ASSERT_EQ(p.size(), n) << what;
  EXPECT_GE(p.minCoeff(), 0.0) << what;
  EXPECT_NEAR(p.sum(), 1.0, 1e-9) << what;
}

void expect_mixture(const VectorXd& got, const VectorXd& want, double tol,
                    const std::string& what) {
  EXPECT_LE((got - want).cwiseAbs().maxCoeff(), tol)
      << what << ": got " << got.transpose() << ", want " << want.transpose();
}

std::map<std::string, size_t> columns(const std::vector<std::string>& header) {
  std::map<std::string, size_t> c;
  for (size_t i = 0; i < header.size(); ++i) c[header[i]] = i;
  return c;
}

// Mixtures of one equilibrium from nash.csv rows (strategies T<i> / G<j>).
void fill_mixtures(const std::vector<std::vector<std::string>>& rows, const std::string& eq,
                   VectorXd& x, VectorXd& y) {
  auto c = columns(rows[0]);
  std::vector<std::pair<int, double>> xs, ys;
  for (size_t r = 1; r < rows.size(); ++r) {
    if (rows[r][c.at("equilibrium")] != eq) continue;
    const int k = std::stoi(rows[r][c.at("strategy")].substr(1));
    const double p = std::stod(rows[r][c.at("probability")]);
    (rows[r][c.at("role")] == "tracker" ? xs : ys).emplace_back(k, p);
  }
  x = VectorXd::Zero(Eigen::Index(xs.size()));
  y = VectorXd::Zero(Eigen::Index(ys.size()));
  for (auto [k, p] : xs) x(k) = p;
  for (auto [k, p] : ys) y(k) = p;
}

}  // namespace

const std::vector<KnownZeroSum>& known_zero_sum_games() {
  const double t = 1.0 / 3;
  static const std::vector<KnownZeroSum> games = {
      {"matching_pennies", mat({{1, -1}, {-1, 1}}), 0, vec({0.5, 0.5}), vec({0.5, 0.5}), {}},
      {"rock_paper_scissors",
       mat({{0, -1, 1}, {1, 0, -1}, {-1, 1, 0}}),
       0,
       vec({t, t, t}),
       vec({t, t, t}),
       {}},
      // Scissors beat paper twice as hard; shifted by 10 so the value is not 0.
      {"weighted_rps",
       mat({{10, 9, 12}, {11, 10, 9}, {8, 11, 10}}),
       10,
       vec({0.25, 0.5, 0.25}),
       vec({0.25, 0.5, 0.25}),
       {}},
      // Only columns 0 and 1 are played: x = (1/2, 1/2), y = (1/4, 3/4, 0, 0), v = 3/2.
      {"rectangular_2x4",
       mat({{3, 1, 4, 0}, {0, 2, 1, 4}}),
       1.5,
       vec({0.5, 0.5}),
       vec({0.25, 0.75, 0, 0}),
       {}},
      // Row 3 is rock-paper-scissors' rock minus 1/2: strictly dominated.
      {"dominated_row",
       mat({{0, -1, 1}, {1, 0, -1}, {-1, 1, 0}, {-0.5, -1.5, 0.5}}),
       0,
       vec({t, t, t, 0}),
       vec({t, t, t}),
       {3}},
      // Every mixture of (1/2, 1/2, 0) and (0, 0, 1) is optimal; the value and y are unique.
      {"many_optimal_mixtures", mat({{2, 0}, {0, 2}, {1, 1}}), 1, {}, vec({0.5, 0.5}), {}},
      // The tracker has no choice; the target picks its best column.
      {"one_tracker", mat({{3, 1, 2, 5}}), 1, vec({1}), vec({0, 1, 0, 0}), {}},
      {"one_target", mat({{3}, {1}, {2}}), 3, vec({1, 0, 0}), vec({1}), {1, 2}},
  };
  return games;
}

const std::vector<KnownGeneralSum>& known_general_sum_games() {
  static const std::vector<KnownGeneralSum> games = {
      // Strategies (cooperate, defect); defecting strictly dominates.
      {"prisoners_dilemma",
       mat({{3, 0}, {5, 1}}),
       mat({{3, 5}, {0, 1}}),
       {{vec({0, 1}), vec({0, 1})}}},
      {"battle_of_the_sexes",
       mat({{2, 0}, {0, 1}}),
       mat({{1, 0}, {0, 2}}),
       {{vec({1, 0}), vec({1, 0})},
        {vec({0, 1}), vec({0, 1})},
        {vec({2.0 / 3, 1.0 / 3}), vec({1.0 / 3, 2.0 / 3})}}},
      // A zero-sum game solved as a general-sum one: its only equilibrium is the minimax one.
      {"matching_pennies",
       mat({{1, -1}, {-1, 1}}),
       mat({{-1, 1}, {1, -1}}),
       {{vec({0.5, 0.5}), vec({0.5, 0.5})}}},
  };
  return games;
}

void check_zero_sum_answer(const KnownZeroSum& g, const ZeroSumSolution& s, double tol) {
  SCOPED_TRACE(g.name);
  ASSERT_NO_FATAL_FAILURE(expect_on_simplex(s.x, g.a.rows(), "tracker mixture"));
  ASSERT_NO_FATAL_FAILURE(expect_on_simplex(s.y, g.a.cols(), "target mixture"));
  const double gap = zero_sum_gap(g.a, s.x, s.y);
  EXPECT_GE(gap, -1e-12);
  EXPECT_LE(gap, tol) << "recomputed duality gap";
  EXPECT_NEAR(s.gap, gap, tol) << "reported gap";
  EXPECT_NEAR(s.value, g.value, tol);
  EXPECT_GE((g.a.transpose() * s.x).minCoeff(), g.value - tol) << "x guarantees the value";
  EXPECT_LE((g.a * s.y).maxCoeff(), g.value + tol) << "y concedes at most the value";
  if (g.x.size()) expect_mixture(s.x, g.x, 1e-6, "tracker mixture");
  if (g.y.size()) expect_mixture(s.y, g.y, 1e-6, "target mixture");
  for (int i : g.zero_rows) EXPECT_LE(s.x(i), tol) << "dominated row " << i;
  EXPECT_EQ(s.status, "optimal");
}

void check_general_sum_answer(const KnownGeneralSum& g, const std::vector<Equilibrium>& found,
                              double tol) {
  SCOPED_TRACE(g.name);
  EXPECT_EQ(found.size(), g.equilibria.size()) << "equilibria found";
  for (const auto& e : found) {
    ASSERT_NO_FATAL_FAILURE(expect_on_simplex(e.x, g.a.rows(), "tracker mixture"));
    ASSERT_NO_FATAL_FAILURE(expect_on_simplex(e.y, g.a.cols(), "target mixture"));
    const double conv = nash_conv(g.a, g.b, e.x, e.y);
    EXPECT_LE(conv, tol) << "recomputed NashConv";
    EXPECT_NEAR(e.nash_conv, conv, tol) << "reported NashConv";
    EXPECT_NEAR(e.row_value, e.x.dot(g.a * e.y), tol);
    EXPECT_NEAR(e.column_value, e.x.dot(g.b * e.y), tol);
    EXPECT_TRUE(e.certified);
  }
  for (const auto& [x, y] : g.equilibria) {
    const bool hit = std::any_of(found.begin(), found.end(), [&](const Equilibrium& e) {
      return (e.x - x).cwiseAbs().maxCoeff() <= 1e-6 && (e.y - y).cwiseAbs().maxCoeff() <= 1e-6;
    });
    EXPECT_TRUE(hit) << "missing equilibrium x = " << x.transpose() << ", y = " << y.transpose();
  }
}

void write_payoff_csv(const std::string& path, const MatrixXd& a, const MatrixXd& b) {
  std::vector<std::string> header = {"tracker", "target", "ar_mean"};
  if (b.size()) header.push_back("target_return_mean");
  CsvWriter w(path, header);
  for (Eigen::Index i = 0; i < a.rows(); ++i)
    for (Eigen::Index j = 0; j < a.cols(); ++j) {
      std::vector<std::string> f = {"T" + std::to_string(i), "G" + std::to_string(j),
                                    format_number(a(i, j))};
      if (b.size()) f.push_back(format_number(b(i, j)));
      w.write(f);
    }
}

ZeroSumSolution read_zero_sum_answer(const std::string& dir) {
  namespace fs = std::filesystem;
  ZeroSumSolution s;
  const auto values = read_csv((fs::path(dir) / "value.csv").string());
  EXPECT_EQ(values.size(), 2u) << "one value row";
  if (values.size() < 2) return s;
  auto c = columns(values[0]);
  EXPECT_EQ(values[1][c.at("game")], "zero-sum");
  s.value = std::stod(values[1][c.at("value")]);
  s.gap = std::stod(values[1][c.at("gap")]);
  s.solver = values[1][c.at("solver")];
  s.status = values[1][c.at("status")];
  s.certified = s.status == "optimal";
  fill_mixtures(read_csv((fs::path(dir) / "nash.csv").string()), "0", s.x, s.y);
  return s;
}

std::vector<Equilibrium> read_general_sum_answer(const std::string& dir) {
  namespace fs = std::filesystem;
  const auto values = read_csv((fs::path(dir) / "value.csv").string());
  const auto nash = read_csv((fs::path(dir) / "nash.csv").string());
  auto c = columns(values[0]);
  std::vector<Equilibrium> out;
  for (size_t r = 1; r < values.size(); ++r) {
    Equilibrium e;
    EXPECT_EQ(values[r][c.at("game")], "general-sum");
    e.row_value = std::stod(values[r][c.at("value")]);
    e.column_value = std::stod(values[r][c.at("target_value")]);
    e.nash_conv = std::stod(values[r][c.at("gap")]);
    e.solver = values[r][c.at("solver")];
    e.status = values[r][c.at("status")];
    e.certified = e.status == "equilibrium";
    fill_mixtures(nash, values[r][c.at("equilibrium")], e.x, e.y);
    out.push_back(e);
  }
  return out;
}

}  // namespace advat::lab

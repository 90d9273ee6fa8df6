// The meta-game solvers against games with known answers, their invariances, and the
// payoff-table loader's errors.
#include "advat/lab/nash.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "advat/error.h"
#include "advat/lab/meta_game.h"
#include "advat/lab/nash_bootstrap.h"
#include "advat/lab/nash_testing.h"
#include "advat/rng.h"

namespace advat::lab {
namespace {

namespace fs = std::filesystem;
using Eigen::MatrixXd;
using Eigen::VectorXd;

TEST(ZeroSum, KnownGames) {
  for (const auto& g : known_zero_sum_games()) check_zero_sum_answer(g, solve_zero_sum(g.a));
}

// Scaling, shifting and reordering the strategies moves the answer accordingly.
TEST(ZeroSum, AffineAndPermutationInvariant) {
  for (const auto& g : known_zero_sum_games()) {
    const Eigen::Index m = g.a.rows(), n = g.a.cols();
    KnownZeroSum t = g;
    t.name += " x 250 - 40, reversed";
    t.a = (250 * g.a.array() - 40).matrix().colwise().reverse().rowwise().reverse();
    t.value = 250 * g.value - 40;
    if (g.x.size()) t.x = g.x.reverse();
    if (g.y.size()) t.y = g.y.reverse();
    for (int& i : t.zero_rows) i = int(m) - 1 - i;
    check_zero_sum_answer(t, solve_zero_sum(t.a), 250e-6);
    EXPECT_EQ(t.a.cols(), n);
  }
}

TEST(ZeroSum, RandomGamesAreCertifiedAndMatchTheirTranspose) {
  Rng rng(7);
  for (int k = 0; k < 30; ++k) {
    const int m = 2 + int(rng.uniform_int(uint64_t(6))), n = 2 + int(rng.uniform_int(uint64_t(6)));
    MatrixXd a(m, n);
    for (int i = 0; i < m; ++i)
      for (int j = 0; j < n; ++j) a(i, j) = rng.uniform(-300, 300);
    const auto s = solve_zero_sum(a);
    EXPECT_TRUE(s.certified) << "game " << k << ": " << s.status;
    EXPECT_LE(s.gap, 1e-6);
    // The target's problem is the tracker's problem of -A^T.
    const auto t = solve_zero_sum(-a.transpose());
    EXPECT_NEAR(t.value, -s.value, 1e-6) << "game " << k;
  }
}

// SLSQP cut short after a few evaluations: the polishing steps must finish the job, or the
// answer must say honestly that it is not certified; either way its gap is the true one.
TEST(ZeroSum, CutShortSolverIsPolishedOrHonest) {
  Rng rng(9);
  int certified = 0;
  for (int k = 0; k < 20; ++k) {
    MatrixXd a(5, 7);
    for (Eigen::Index i = 0; i < a.size(); ++i) a.data()[i] = rng.uniform(0, 100);
    const auto s = solve_zero_sum(a, {.max_evaluations = 3});
    EXPECT_NEAR(s.gap, zero_sum_gap(a, s.x, s.y), 1e-12);
    EXPECT_NEAR(s.value, 0.5 * (s.lower + s.upper), 1e-12);
    EXPECT_LE(s.lower, s.upper + 1e-12);
    if (s.certified) {
      ++certified;
      EXPECT_LE(s.gap, 1e-9 * (a.maxCoeff() - a.minCoeff()));
      EXPECT_NE(s.solver, "LD_SLSQP") << "3 evaluations cannot be enough without polishing";
    } else {
      EXPECT_EQ(s.status.rfind("gap ", 0), 0u) << s.status;
    }
  }
  EXPECT_GT(certified, 0);
}

TEST(ZeroSum, ConstantGame) {
  const auto s = solve_zero_sum(MatrixXd::Constant(2, 3, 4.5));
  EXPECT_EQ(s.value, 4.5);
  EXPECT_EQ(s.gap, 0);
  EXPECT_TRUE(s.certified);
}

TEST(GeneralSum, KnownGames) {
  for (const auto& g : known_general_sum_games())
    check_general_sum_answer(g, solve_general_sum(g.a, g.b));
}

TEST(GeneralSum, SameSeedSameAnswer) {
  const auto& g = known_general_sum_games()[1];
  const auto a = solve_general_sum(g.a, g.b, {.seed = 3}),
             b = solve_general_sum(g.a, g.b, {.seed = 3});
  ASSERT_EQ(a.size(), b.size());
  for (size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].x, b[k].x);
    EXPECT_EQ(a[k].y, b[k].y);
  }
}

// A 5 x 5 coordination game (both get 1 on the diagonal) has 2^5 - 1 equilibria; the search
// must return at least its five pure ones, every one certified.
TEST(GeneralSum, EveryPureEquilibriumIsFound) {
  const MatrixXd a = MatrixXd::Identity(5, 5);
  const auto eqs = solve_general_sum(a, a);
  for (int k = 0; k < 5; ++k)
    EXPECT_TRUE(std::any_of(eqs.begin(), eqs.end(),
                            [&](const Equilibrium& e) { return e.x(k) == 1 && e.y(k) == 1; }))
        << "pure equilibrium " << k;
  for (const auto& e : eqs) EXPECT_LE(nash_conv(a, a, e.x, e.y), 1e-9);
}

TEST(GeneralSum, ZeroSumGamesAgreeWithTheLp) {
  for (const auto& g : known_zero_sum_games()) {
    const auto eqs = solve_general_sum(g.a, -g.a);
    ASSERT_FALSE(eqs.empty()) << g.name;
    for (const auto& e : eqs) EXPECT_NEAR(e.row_value, g.value, 1e-6) << g.name;
  }
}

// ---- tables -----------------------------------------------------------------------------

class Tables : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("advat_analysis_test_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string file(const std::string& name, const std::string& text) {
    const std::string p = (dir_ / name).string();
    std::ofstream(p) << text;
    return p;
  }
  static void expect_error(const std::function<void()>& f, const std::vector<std::string>& parts) {
    try {
      f();
      ADD_FAILURE() << "no error";
    } catch (const Error& e) {
      const std::string m = e.what();
      EXPECT_EQ(m.find('\n'), std::string::npos) << m;
      for (const auto& p : parts) EXPECT_NE(m.find(p), std::string::npos) << m;
    }
  }
  fs::path dir_;
};

TEST_F(Tables, ReadsCellsByColumnNameInFirstSeenOrder) {
  const auto p = file("p.csv",
                      "scenario,target,tracker,n,ar_mean,target_return_mean\n"
                      "s,Nav,B,5,1,-1\ns,Ram,B,5,2,-2\ns,Nav,A,5,3,-3\ns,Ram,A,5,4,-4\n"
                      "other,Nav,A,5,99,0\n");
  const MetaGame g =
      load_payoff_table(p, {.target_metric = "target_return", .where = {{"scenario", "s"}}});
  EXPECT_EQ(g.trackers, (std::vector<std::string>{"B", "A"}));
  EXPECT_EQ(g.targets, (std::vector<std::string>{"Nav", "Ram"}));
  EXPECT_EQ(g.tracker_payoff, (MatrixXd(2, 2) << 1, 2, 3, 4).finished());
  EXPECT_EQ(g.target_payoff, (MatrixXd(2, 2) << -1, -2, -3, -4).finished());
}

TEST_F(Tables, BadTablesAreOneLineErrors) {
  const std::string h = "tracker,target,ar_mean\n";
  auto load = [](const std::string& p) { return [p] { load_payoff_table(p, {}); }; };
  expect_error(load(file("a.csv", h + "A,X,1\nA,Y,2\nB,X,3\n")),
               {"a.csv", "missing cell", "'B'", "'Y'"});
  expect_error(load(file("b.csv", h + "A,X,1\nA,Y,nan\n")), {"b.csv:3", "'nan'", "finite"});
  expect_error(load(file("c.csv", h + "A,X,1\nA,Y,2\nA,X,3\n")), {"c.csv:4", "duplicated cell"});
  expect_error(load(file("d.csv", h + "A,X,1\n")), {"d.csv", "one strategy only"});
  expect_error(load(file("e.csv", "tracker,target,ar_men\nA,X,1\nA,Y,2\n")),
               {"e.csv", "no column 'ar_mean'", "did you mean 'ar_men'"});
  expect_error(load((dir_ / "none.csv").string()), {"none.csv", "cannot read"});
  TableQuery by_map;
  by_map.where = {{"map", "x"}};
  expect_error([&] { load_payoff_table(file("f.csv", h + "A,X,1\nA,Y,2\n"), by_map); },
               {"f.csv", "no column 'map'"});
}

TEST_F(Tables, EpisodeTablesNeedTheSameEpisodesEverywhere) {
  const std::string h = "tracker,target,episode,ar\n";
  const auto good = file("e.csv", h + "A,X,0,1\nA,X,1,3\nA,Y,0,0\nA,Y,1,0\n");
  const EpisodeGame g = load_episode_table(good, {});
  EXPECT_EQ(g.episode_ids, (std::vector<long long>{0, 1}));
  EXPECT_EQ(g.mean(), (MatrixXd(1, 2) << 2, 0).finished());
  expect_error(
      [&] { load_episode_table(file("f.csv", h + "A,X,0,1\nA,X,1,3\nA,Y,0,0\nA,Y,2,0\n"), {}); },
      {"f.csv", "same episodes"});
  // crossplay.csv names the tracker's return tracker_return.
  const auto cp = file("c.csv", "tracker,target,episode,tracker_return\nA,X,0,1\nA,Y,0,2\n");
  EXPECT_EQ(load_episode_table(cp, {}).mean(), (MatrixXd(1, 2) << 1, 2).finished());
}

// ---- bootstrap --------------------------------------------------------------------------

// Episodes of rock-paper-scissors plus noise, and a dominated fourth tracker.
EpisodeGame noisy_rps(int episodes, double noise) {
  const auto& g = known_zero_sum_games()[4];  // dominated_row
  EpisodeGame e{{"R", "P", "S", "D"}, {"R", "P", "S"}, {}, {}};
  Rng rng(11);
  for (int k = 0; k < episodes; ++k) {
    e.episode_ids.push_back(k);
    MatrixXd m = g.a;
    for (Eigen::Index i = 0; i < m.size(); ++i) m.data()[i] += noise * rng.normal();
    e.episodes.push_back(m);
  }
  return e;
}

TEST(Bootstrap, IntervalCoversTheValueAndDominatedRowsStayOut) {
  const EpisodeGame g = noisy_rps(200, 0.3);
  const auto point = solve_zero_sum(g.mean());
  const auto b = bootstrap_zero_sum(g, 100, 5);
  EXPECT_EQ(b.uncertified, 0);
  EXPECT_LT(b.value_low, point.value);
  EXPECT_GT(b.value_high, point.value);
  EXPECT_LT(b.value_high - b.value_low, 0.2);
  EXPECT_EQ(b.tracker_support(3), 0.0) << "the dominated row";
  EXPECT_GT(b.tracker_support.head(3).minCoeff(), 0.9);
  const auto again = bootstrap_zero_sum(g, 100, 5);
  EXPECT_EQ(again.value_low, b.value_low);
  EXPECT_EQ(again.value_high, b.value_high);
}

TEST(Bootstrap, NoNoiseNoWidth) {
  const EpisodeGame g = noisy_rps(20, 0.0);
  const auto b = bootstrap_zero_sum(g, 20, 1);
  EXPECT_NEAR(b.value_low, 0, 1e-9);
  EXPECT_NEAR(b.value_high, 0, 1e-9);
}

}  // namespace
}  // namespace advat::lab

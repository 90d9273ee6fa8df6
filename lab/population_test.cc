// The population-over-time analysis on hand-made games with known answers: the meta-Nash of
// growing prefixes, and the paired cycling test (one table that cycles, one that does not).
#include "advat/lab/population.h"

#include <gtest/gtest.h>

#include "advat/error.h"

namespace advat::lab {
namespace {

using Eigen::MatrixXd;

// n snapshots a side, `episodes` episodes; cell(i, j, e) gives AR_e(t_i, g_j).
template <class F>
EpisodeGame game(int n, int episodes, F cell) {
  EpisodeGame g;
  for (int k = 0; k < n; ++k) {
    g.trackers.push_back("t" + std::to_string(k));
    g.targets.push_back("g" + std::to_string(k));
  }
  for (int e = 0; e < episodes; ++e) {
    g.episode_ids.push_back(e);
    MatrixXd m(n, n);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) m(i, j) = cell(i, j, e);
    g.episodes.push_back(m);
  }
  return g;
}

TEST(NashOfPrefixes, RockPaperScissorsGrows) {
  MatrixXd rps(3, 3);
  rps << 0, -1, 1, 1, 0, -1, -1, 1, 0;
  const auto s = nash_of_prefixes(rps);
  ASSERT_EQ(s.size(), 3u);
  // k = 1: the single cell; k = 2: paper beats rock, a pure saddle at (1, 1) of value 0;
  // k = 3: uniform, value 0.
  EXPECT_NEAR(s[0].value, 0, 1e-9);
  EXPECT_NEAR(s[1].x(1), 1, 1e-6);
  EXPECT_NEAR(s[1].y(1), 1, 1e-6);
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(s[2].x(k), 1.0 / 3, 1e-6);
    EXPECT_NEAR(s[2].y(k), 1.0 / 3, 1e-6);
  }
  for (const auto& z : s) {
    EXPECT_NEAR(z.value, 0, 1e-6);
    EXPECT_LE(z.gap, 1e-6);
    EXPECT_NEAR(z.x.sum(), 1, 1e-12);
  }
  MatrixXd rect(2, 4);
  rect << 1, 2, 3, 4, 5, 6, 7, 8;
  EXPECT_EQ(nash_of_prefixes(rect).size(), 2u) << "k runs to the smaller side";
}

// Tracker 1 is 5 worse than tracker 0 against target 0 in every episode, give or take 1
// (difference -5, sd sqrt(4/3), se 0.577: cycles). Tracker 2 beats tracker 0 against target
// 0 by 3, and loses to tracker 1 against target 1 by 0.5 with noise 2 (se 1.155: not
// significant).
TEST(CyclingTest, FindsTheOnePairThatCycles) {
  const double alt[] = {-1, 1, -1, 1};
  const EpisodeGame g = game(3, 4, [&](int i, int j, int e) {
    const double own = 10 + e;  // AR_e(t_j, g_j)
    if (i == j) return own;
    if (i == 1 && j == 0) return own - 5 + alt[e];
    if (i == 2 && j == 0) return own + 3;
    if (i == 2 && j == 1) return own - 0.5 + 2 * alt[e];
    return 0.0;  // earlier tracker vs later target: not tested
  });
  const CyclingTest t = cycling_test(g, 2);
  ASSERT_EQ(t.pairs.size(), 3u);
  EXPECT_EQ(t.cycling(), 1);
  const CyclingPair& p = t.pairs[0];
  EXPECT_EQ(p.later, 1);
  EXPECT_EQ(p.earlier, 0);
  EXPECT_NEAR(p.difference, -5, 1e-12);
  EXPECT_NEAR(p.se, std::sqrt(4.0 / 3) / 2, 1e-12);
  EXPECT_NEAR(p.later_ar, 6.5, 1e-12);
  EXPECT_NEAR(p.earlier_ar, 11.5, 1e-12);
  EXPECT_TRUE(p.cycles);
  EXPECT_EQ(t.pairs[1].later * 10 + t.pairs[1].earlier, 20);
  EXPECT_FALSE(t.pairs[1].cycles);
  EXPECT_NEAR(t.pairs[2].difference, -0.5, 1e-12);
  EXPECT_NEAR(t.pairs[2].se, std::sqrt(16.0 / 3) / 2, 1e-12);
  EXPECT_FALSE(t.pairs[2].cycles);
  const std::string v = t.verdict(g.trackers, g.targets);
  EXPECT_EQ(v.rfind("cycling: 1 of 3 pairs", 0), 0u) << v;
  EXPECT_NE(v.find("tracker t1 vs target g0"), std::string::npos) << v;
  // A stricter threshold than the pair's 8.7 se clears it.
  EXPECT_EQ(cycling_test(g, 9).cycling(), 0);
}

// Later trackers are never worse; and a loss that is small against noisy cells but constant
// across the paired episodes is detected, because the test pairs episodes.
TEST(CyclingTest, SteadyProgressDoesNotCycleAndPairingMatters) {
  const EpisodeGame steady = game(4, 5, [](int i, int j, int e) {
    return 100.0 * (e % 2) + (i >= j ? 2.0 * (i - j) + 0.1 * e : -50.0);
  });
  const CyclingTest t = cycling_test(steady);
  EXPECT_EQ(t.pairs.size(), 6u);
  EXPECT_EQ(t.cycling(), 0);
  EXPECT_EQ(
      t.verdict(steady.trackers, steady.targets).rfind("no cycling detected: 0 of 6 pairs", 0), 0u);

  // Cells swing by 100 between episodes (sd ~55), the later tracker is 1 to 1.2 worse in
  // every one of them: the paired difference has se 0.058.
  const EpisodeGame paired = game(2, 4, [](int i, int j, int e) {
    const double own = 100.0 * (e % 2);
    return i > j ? own - 1 - 0.2 * (e / 2) : (i == j ? own : 0.0);
  });
  const CyclingTest p = cycling_test(paired);
  ASSERT_EQ(p.pairs.size(), 1u);
  EXPECT_NEAR(p.pairs[0].difference, -1.1, 1e-12);
  EXPECT_TRUE(p.pairs[0].cycles);
}

TEST(CyclingTest, NeedsSquareGamesAndTwoEpisodes) {
  EpisodeGame g = game(2, 1, [](int, int, int) { return 1.0; });
  EXPECT_THROW(cycling_test(g), Error);
  g = game(2, 3, [](int, int, int) { return 1.0; });
  g.targets.pop_back();
  EXPECT_THROW(cycling_test(g), Error);
}

}  // namespace
}  // namespace advat::lab

// The NLopt search on functions with known optima, for every algorithm it offers.
#include "advat/lab/tune.h"

#include <gtest/gtest.h>

#include <cmath>

namespace advat::lab {
namespace {

std::vector<TuneField> square(double lo, double hi, double start) {
  return {{.name = "x", .min = lo, .max = hi, .start = start},
          {.name = "y", .min = lo, .max = hi, .start = start}};
}

// Minimum 0 at (1.5, -0.5).
double shifted_quadratic(const TunePoint& p) {
  return std::pow(p.values[0] - 1.5, 2) + std::pow(p.values[1] + 0.5, 2);
}

double rosenbrock(const TunePoint& p) {
  const double x = p.values[0], y = p.values[1];
  return std::pow(1 - x, 2) + 100 * std::pow(y - x * x, 2);
}

class EveryAlgorithm : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryAlgorithm, FindsTheShiftedQuadraticsMinimumWithinBounds) {
  const bool global = GetParam().rfind("GN_", 0) == 0;
  TuneOptions o{.algorithm = GetParam(),
                .max_points = global ? 3000 : 300,
                .maximize = false,
                .xtol_rel = 1e-6};
  int rows = 0;
  const TuneResult r =
      tune(square(-5, 5, 0), o, shifted_quadratic, [&](const TunePoint&) { ++rows; });
  EXPECT_TRUE(r.usable) << r.status;
  EXPECT_EQ(rows, int(r.points.size()));  // every point reported as it finished
  EXPECT_LE(int(r.points.size()), o.max_points);
  const double tol = GetParam() == "GN_ISRES" ? 0.1 : 0.02;
  EXPECT_NEAR(r.best.values[0], 1.5, tol) << r.status;
  EXPECT_NEAR(r.best.values[1], -0.5, tol) << r.status;
  for (const auto& p : r.points)
    for (double v : p.values) {
      EXPECT_GE(v, -5);
      EXPECT_LE(v, 5);
    }
}

INSTANTIATE_TEST_SUITE_P(Tune, EveryAlgorithm, ::testing::ValuesIn(tune_algorithms()));

TEST(Tune, LocalAlgorithmsFollowRosenbrocksValley) {
  for (const char* a : {"LN_BOBYQA", "LN_SBPLX", "LN_COBYLA"}) {
    TuneOptions o{.algorithm = a, .max_points = 4000, .maximize = false, .xtol_rel = 1e-8};
    auto fields = square(-2, 2, 0);
    fields[0].start = -1.2, fields[1].start = 1;
    const TuneResult r = tune(fields, o, rosenbrock);
    EXPECT_TRUE(r.usable) << a << ": " << r.status;
    EXPECT_NEAR(r.best.values[0], 1, 0.05) << a;
    EXPECT_NEAR(r.best.values[1], 1, 0.1) << a;
  }
}

TEST(Tune, GlobalSearchFindsRosenbrocksMinimumInBounds) {
  TuneOptions o{.algorithm = "GN_DIRECT_L", .max_points = 3000, .maximize = false};
  const TuneResult r = tune(square(-2, 2, 0), o, rosenbrock);
  EXPECT_LT(r.best.objective, 1e-2);
}

TEST(Tune, IntegerFieldsAreRoundedAndLogFieldsSearchedInDecades) {
  std::vector<TuneField> f = {{.name = "n", .min = 0, .max = 20, .start = 2, .integer = true},
                              {.name = "lr", .min = 1e-6, .max = 1, .start = 1e-1, .log = true}};
  // Maximum at n = 7, lr = 1e-3.
  auto g = [](const TunePoint& p) {
    EXPECT_EQ(p.values[0], std::round(p.values[0]));
    return -std::pow(p.values[0] - 7.2, 2) - std::pow(std::log10(p.values[1]) + 3, 2);
  };
  const TuneResult r = tune(f, {.algorithm = "GN_DIRECT_L", .max_points = 400}, g);
  EXPECT_EQ(r.best.values[0], 7);
  EXPECT_NEAR(std::log10(r.best.values[1]), -3, 0.05);
}

TEST(Tune, RandomAlgorithmsRepeatTheirPointsForTheSameSeed) {
  TuneOptions o{.algorithm = "GN_CRS2_LM", .max_points = 60, .seed = 5, .maximize = false};
  const TuneResult a = tune(square(-5, 5, 0), o, shifted_quadratic);
  const TuneResult b = tune(square(-5, 5, 0), o, shifted_quadratic);
  ASSERT_EQ(a.points.size(), b.points.size());
  for (size_t i = 0; i < a.points.size(); ++i) EXPECT_EQ(a.points[i].values, b.points[i].values);
  o.seed = 6;
  const TuneResult c = tune(square(-5, 5, 0), o, shifted_quadratic);
  EXPECT_NE(a.points.back().values, c.points.back().values);
}

TEST(Tune, StopKeepsTheFinishedPointsAndFailuresSayWhy) {
  auto stop_at_5 = [](const TunePoint& p) {
    if (p.index == 5) throw TuneStop("interrupted");
    return shifted_quadratic(p);
  };
  const TuneResult r =
      tune(square(-5, 5, 0), {.algorithm = "LN_SBPLX", .maximize = false}, stop_at_5);
  EXPECT_EQ(r.status, "forced_stop");
  EXPECT_FALSE(r.usable);
  EXPECT_EQ(r.points.size(), 5u);
  EXPECT_GE(r.best.index, 0);
  auto fail = [](const TunePoint& p) -> double {
    if (p.index == 2) throw Error("trial p2 failed: see its train.log");
    return 1;
  };
  const TuneResult f = tune(square(-5, 5, 0), {.algorithm = "LN_BOBYQA"}, fail);
  EXPECT_EQ(f.status, "failure: trial p2 failed: see its train.log");
  EXPECT_EQ(f.points.size(), 2u);
}

TEST(Tune, BadFieldsAndAlgorithmsAreUserErrors) {
  auto one = [](const TunePoint&) { return 0.0; };
  EXPECT_THROW(tune({{.name = "x", .min = 1, .max = 1}}, {}, one), Error);
  EXPECT_THROW(tune({{.name = "x", .min = 0, .max = 1, .start = 0.5, .log = true}}, {}, one),
               Error);
  EXPECT_THROW(tune({{.name = "x", .min = 0, .max = 1, .start = 2}}, {}, one), Error);
  try {
    tune(square(0, 1, 0.5), {.algorithm = "LN_BOBYQ"}, one);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("did you mean 'LN_BOBYQA'"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace advat::lab

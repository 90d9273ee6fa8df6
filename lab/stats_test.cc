// Statistics of sweeps: the validation-curve summary and the bootstrap intervals.
#include "advat/lab/stats.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "advat/error.h"

namespace advat::lab {
namespace {

std::vector<CurvePoint> curve(const std::vector<std::pair<double, double>>& steps_ar) {
  std::vector<CurvePoint> c;
  double u = 0;
  for (auto [s, a] : steps_ar) c.push_back({u += 100, s, s / 1000, a, a + 1});
  return c;
}

TEST(Stats, AreaIsTheTrapezoidMeanHeightOverTheEnvStepSpan) {
  EXPECT_DOUBLE_EQ(normalised_area(curve({{0, 0}, {100, 100}})), 50);
  EXPECT_DOUBLE_EQ(normalised_area(curve({{5, 7}, {50, 7}, {90, 7}})), 7);
  // Uneven spacing: (10 * 10 / 2 + 20 * 10) / 30.
  EXPECT_DOUBLE_EQ(normalised_area(curve({{0, 0}, {10, 10}, {30, 10}})), 250.0 / 30);
  // A faster learner scores higher although both end at the same level.
  EXPECT_GT(normalised_area(curve({{0, 0}, {10, 300}, {100, 300}})),
            normalised_area(curve({{0, 0}, {90, 0}, {100, 300}})));
  EXPECT_DOUBLE_EQ(normalised_area(curve({{40, -3}})), -3);
  EXPECT_TRUE(std::isnan(normalised_area({})));
}

TEST(Stats, CurveSummaryBestFinalAndFirstReach) {
  const auto c = curve({{1000, 100}, {2000, 260}, {3000, 260}, {4000, 240}});
  const CurveSummary s = summarize_curve(c, {250, 300});
  EXPECT_EQ(s.validations, 4);
  EXPECT_EQ(s.best_ar, 260);
  EXPECT_EQ(s.best_el, 261);  // the EL of the first best row
  EXPECT_EQ(s.final_ar, 240);
  EXPECT_EQ(s.final_el, 241);
  EXPECT_EQ(s.env_steps, 4000);
  EXPECT_EQ(s.global_updates, 400);
  ASSERT_EQ(s.reach.size(), 2u);
  EXPECT_EQ(s.reach[0].env_steps, 2000);
  EXPECT_DOUBLE_EQ(s.reach[0].wall_seconds, 2);
  EXPECT_TRUE(std::isnan(s.reach[1].env_steps));  // never reached 300
  EXPECT_TRUE(std::isnan(summarize_curve({}, {250}).best_ar));
}

TEST(Stats, BootstrapIntervalOfTheMean) {
  const BootstrapOptions o{.samples = 20000, .seed = 3, .level = 0.95};
  std::vector<double> x;
  for (int i = 0; i < 10; ++i) x.push_back(i);
  const Interval iv = bootstrap_mean(x, o);
  EXPECT_EQ(iv.n, 10);
  EXPECT_DOUBLE_EQ(iv.mean, 4.5);
  // Close to the normal interval mean +- 1.96 * sd / sqrt(n) = 4.5 +- 1.78.
  EXPECT_NEAR(iv.lo, 4.5 - 1.78, 0.15);
  EXPECT_NEAR(iv.hi, 4.5 + 1.78, 0.15);
  EXPECT_TRUE(iv.resolved());
  // Reproducible from its seed, and another seed gives another draw.
  const Interval again = bootstrap_mean(x, o);
  EXPECT_EQ(again.lo, iv.lo);
  EXPECT_EQ(again.hi, iv.hi);
  const std::vector<double> y = {0.11, 1.93, 2.47, 3.05, 4.71, 7.3};
  EXPECT_NE(bootstrap_mean(y, {.samples = 999, .seed = 3}).lo,
            bootstrap_mean(y, {.samples = 999, .seed = 4}).lo);
  // A wider level gives a wider interval.
  const Interval wide = bootstrap_mean(x, {.samples = 20000, .seed = 3, .level = 0.99});
  EXPECT_LT(wide.lo, iv.lo);
  EXPECT_GT(wide.hi, iv.hi);
}

TEST(Stats, BootstrapSkipsNaNAndNeedsTwoValues) {
  const double nan = std::nan("");
  const Interval one = bootstrap_mean({nan, 5, nan}, {});
  EXPECT_EQ(one.n, 1);
  EXPECT_EQ(one.mean, 5);
  EXPECT_TRUE(std::isnan(one.lo));
  EXPECT_FALSE(one.resolved());
  const Interval none = bootstrap_mean({nan}, {});
  EXPECT_EQ(none.n, 0);
  EXPECT_TRUE(std::isnan(none.mean));
  const Interval flat = bootstrap_mean({2, 2, 2}, {.samples = 500});
  EXPECT_EQ(flat.lo, 2);
  EXPECT_EQ(flat.hi, 2);
}

TEST(Stats, PairedDifferencesResolveWhatSeparateIntervalsCannot) {
  // Seeds differ a lot, but arm a beats arm b by about 1 on every seed.
  const std::vector<double> b = {10, 50, 90, 130, 170};
  const std::vector<double> a = {11, 51.5, 90.5, 131, 171.2};
  const BootstrapOptions o{.samples = 5000, .seed = 1};
  const Interval ia = bootstrap_mean(a, o), ib = bootstrap_mean(b, o);
  EXPECT_LT(ia.lo, ib.hi);  // the two arms' intervals overlap
  const Interval d = bootstrap_paired_difference(a, b, o);
  EXPECT_EQ(d.n, 5);
  EXPECT_NEAR(d.mean, 1.04, 1e-9);
  EXPECT_GE(d.lo, 0.5);
  EXPECT_LE(d.hi, 1.5);
  EXPECT_TRUE(d.resolved());
  // A pair with a NaN (e.g. never reached a threshold) is left out.
  const double nan = std::nan("");
  EXPECT_EQ(bootstrap_paired_difference({1, nan, 3}, {0, 1, nan}, o).n, 1);
  EXPECT_THROW(bootstrap_paired_difference({1, 2}, {1}, o), Error);
  // No difference: the interval contains 0.
  EXPECT_FALSE(bootstrap_paired_difference({1, 2, 3, 4}, {2, 1, 4, 3}, o).resolved());
}

TEST(Stats, ReadValidationCurveNamesFileAndLine) {
  const auto dir = std::filesystem::temp_directory_path() / "advat_stats_test";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "metrics.csv").string();
  std::ofstream(path) << "global_updates,env_steps,wall_seconds,val_ar_mean,val_el_mean,best\n"
                         "100,1500,0.5,-9.5,14,1\n200,3000,1.25,nan,nan,0\n";
  const auto c = read_validation_curve(path);
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c[1].env_steps, 3000);
  EXPECT_EQ(c[1].wall_seconds, 1.25);
  EXPECT_TRUE(std::isnan(c[1].ar));
  std::ofstream(path) << "global_updates,env_steps,wall_seconds,val_ar_mean,val_el_mean\n"
                         "100,x,0.5,1,2\n";
  try {
    read_validation_curve(path);
    FAIL() << "no error for a bad number";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(path + ":2: env_steps"), std::string::npos) << e.what();
  }
  std::ofstream(path) << "global_updates,env_steps\n1,2\n";
  EXPECT_THROW(read_validation_curve(path), Error);
  std::filesystem::remove_all(dir);
}

// A made-up metrics.csv: 12 validations every 5K updates, read back as a training writes it.
std::vector<CurvePoint> curve_from_metrics(const std::string& name, double (*ar)(int)) {
  const auto dir = std::filesystem::temp_directory_path() / "advat_trend_test";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / (name + ".csv")).string();
  {
    std::ofstream f(path);
    f << "global_updates,env_steps,wall_seconds,val_ar_mean,val_el_mean\n";
    for (int i = 1; i <= 12; ++i) f << i * 5000 << "," << i * 80000 << ",1," << ar(i) << ",100\n";
  }
  auto c = read_validation_curve(path);
  std::filesystem::remove_all(dir);
  return c;
}

TEST(Stats, EndTrendIsTheSlopeOfTheLastQuarterPer10KUpdates) {
  // Falling by 2 AR per validation (5K updates) in the last quarter, after a plateau: -4 per
  // 10K, the plateau before it ignored; a small wobble keeps se above 0.
  const auto falling = curve_from_metrics(
      "falling", [](int i) { return i <= 9 ? 50.0 : 50.0 - 2 * (i - 9) + (i % 2 ? 0.1 : -0.1); });
  const CurveTrend f = end_trend(falling);
  EXPECT_EQ(f.points, 3);
  EXPECT_NEAR(f.slope, -4, 0.15);
  EXPECT_GT(f.se, 0);
  EXPECT_TRUE(f.moving(-1));  // still falling
  EXPECT_FALSE(f.moving(+1));
  // Flat but noisy: a slope near 0 within its error, moving neither way.
  const auto flat = curve_from_metrics("flat", [](int i) { return 30.0 + (i % 2 ? 1.0 : -1.0); });
  const CurveTrend g = end_trend(flat);
  EXPECT_NEAR(g.slope, 0, 4);
  EXPECT_FALSE(g.moving(-1));
  EXPECT_FALSE(g.moving(+1));
  // The quarter is at least 3 validations; below 3 there is no slope. NaN rows are left out.
  EXPECT_EQ(end_trend(curve({{1, 1}, {2, 2}, {3, 3}, {4, 4}})).points, 3);
  EXPECT_NEAR(end_trend(curve({{1, 1}, {2, 2}, {3, 3}, {4, 4}})).slope, 100, 1e-9);  // 1 per 100
  EXPECT_TRUE(std::isnan(end_trend(curve({{1, 1}, {2, 2}})).slope));
  EXPECT_TRUE(std::isnan(end_trend(curve({{1, 1}, {2, 2}, {3, std::nan("")}})).slope));
  EXPECT_FALSE(end_trend(curve({{1, 1}, {2, 2}})).moving(+1));
  std::vector<CurvePoint> sixteen;
  for (int i = 0; i < 16; ++i) sixteen.push_back({double(i) * 100, 0, 0, i < 12 ? 0.0 : i, 0});
  EXPECT_EQ(end_trend(sixteen).points, 4);
}

}  // namespace
}  // namespace advat::lab

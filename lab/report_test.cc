// The experiment's tables on small inputs whose numbers can be worked out by hand: two arms
// of two seeds each, one evaluation setting.
#include "advat/lab/report.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "advat/csv.h"
#include "advat/error.h"

namespace advat::lab {
namespace {
namespace fs = std::filesystem;

using Rows = std::vector<std::vector<std::string>>;

// Rows of a CSV keyed by the values of `key` columns, as column -> field maps.
std::map<std::string, std::map<std::string, std::string>> by_key(const Rows& rows,
                                                                 std::vector<std::string> key) {
  std::map<std::string, std::map<std::string, std::string>> out;
  for (size_t r = 1; r < rows.size(); ++r) {
    std::map<std::string, std::string> row;
    for (size_t c = 0; c < rows[0].size(); ++c) row[rows[0][c]] = rows[r][c];
    std::string k;
    for (const auto& name : key) k += (k.empty() ? "" : "|") + row.at(name);
    out[k] = row;
  }
  return out;
}

class Report : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("advat_report_test_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    const SweepSpec sweep{{1, 2}, {}};
    trials_ = expand_trials({{"a", "a.yaml", {}}, {"b", "b.yaml", {}}}, sweep, dir_.string());
    // Validation AR at updates 10 and 20 (env steps 100 and 200); b's seed 2 also at 30.
    write_metrics(trials_[0], {{10, 100, 1, 5}, {20, 200, 3, 7}});  // a/seed1: auc 2, best 3
    write_metrics(trials_[1], {{10, 120, 3, 5}, {20, 220, 5, 9}});  // a/seed2: auc 4, best 5
    write_metrics(trials_[2], {{10, 100, 0, 5}, {20, 200, 2, 5}});  // b/seed1: auc 1, best 2
    write_metrics(trials_[3], {{10, 100, 2, 5}, {20, 200, 2, 5}, {30, 300, 6, 5}});
    // One setting; trial t's test episodes have AR t, t + 2 and EL 10 t, 10 t + 20.
    results_.resize(1);
    for (size_t t = 0; t < trials_.size(); ++t) {
      SettingResult r;
      for (int k : {0, 2}) {
        EpisodeStats e;
        e.tracker_return = double(t) + k;
        e.length = int(10 * t) + 10 * k;
        r.stats.add(e);
        r.episodes.push_back(e);
      }
      results_[0].push_back(r);
    }
    stats_.bootstrap = {.samples = 2000, .seed = 3, .level = 0.95};
    stats_.thresholds = {3};
  }
  void TearDown() override { fs::remove_all(dir_); }

  static void write_metrics(const Trial& t, const std::vector<std::vector<double>>& rows) {
    fs::create_directories(t.dir);
    std::ofstream f(fs::path(t.dir) / "metrics.csv");
    f << "global_updates,env_steps,wall_seconds,val_ar_mean,val_el_mean\n";
    for (const auto& r : rows)
      f << r[0] << "," << r[1] << "," << r[0] << "," << r[2] << "," << r[3] << "\n";
  }
  Rows table(const std::string& name) { return read_csv((dir_ / name).string()); }
  void write() {
    std::ostringstream log;
    write_sweep_report(trials_, {{"M", "T"}}, results_, stats_, dir_.string(), log);
    log_ = log.str();
  }

  fs::path dir_;
  std::vector<Trial> trials_;
  std::vector<std::vector<SettingResult>> results_;
  StatsOptions stats_;
  std::string log_;
};

TEST_F(Report, TrialsCsvSummarisesEachCurveAndTestResult) {
  write();
  auto t = by_key(table("trials.csv"), {"trial"});
  EXPECT_EQ(t["a/seed1"]["arm"], "a");
  EXPECT_EQ(t["a/seed1"]["seed"], "1");
  EXPECT_EQ(t["a/seed1"]["validations"], "2");
  EXPECT_EQ(t["a/seed1"]["auc_val_ar"], "2");  // (1 + 3) / 2 over the whole span
  EXPECT_EQ(t["a/seed2"]["best_val_ar"], "5");
  EXPECT_EQ(t["a/seed2"]["steps_to_3"], "120");
  EXPECT_EQ(t["b/seed1"]["steps_to_3"], "nan");  // never reached
  EXPECT_EQ(t["b/seed2"]["final_val_ar"], "6");
  EXPECT_EQ(t["b/seed2"]["ar[M/T]"], "4");  // episodes 3 and 5
}

TEST_F(Report, ArmsCsvIsTheMeanOverSeedsWithItsBootstrapInterval) {
  write();
  auto a = by_key(table("arms.csv"), {"arm", "metric"});
  // Two values: resamples have mean min, mid or max with odds 1:2:1, so the 2.5% and 97.5%
  // quantiles are the two values themselves.
  EXPECT_EQ(a["a|auc_val_ar"]["n"], "2");
  EXPECT_EQ(a["a|auc_val_ar"]["mean"], "3");
  EXPECT_EQ(a["a|auc_val_ar"]["ci_lo"], "2");
  EXPECT_EQ(a["a|auc_val_ar"]["ci_hi"], "4");
  EXPECT_EQ(a["b|final_val_ar"]["mean"], "4");
  EXPECT_EQ(a["a|steps_to_3"]["n"], "2");
  EXPECT_EQ(a["b|steps_to_3"]["n"], "1");  // one seed never reached 3: left out
  EXPECT_EQ(a["b|steps_to_3"]["ci_lo"], "nan");
  EXPECT_EQ(a["a|auc_val_ar"]["bootstrap_samples"], "2000");
  EXPECT_EQ(a["a|auc_val_ar"]["bootstrap_seed"], "3");
}

TEST_F(Report, PairedCsvComparesArmsSeedBySeed) {
  write();
  auto p = by_key(table("paired.csv"), {"arm_a", "arm_b", "metric"});
  // a - b per seed: best 3 - 2 and 5 - 6: mean 0, the interval [-1, 1] holds 0.
  EXPECT_EQ(p["a|b|best_val_ar"]["n"], "2");
  EXPECT_EQ(p["a|b|best_val_ar"]["mean_diff"], "0");
  EXPECT_EQ(p["a|b|best_val_ar"]["resolved"], "0");
  // The test AR: a's trials 0 and 1 against b's 2 and 3, 2 less on both seeds.
  EXPECT_EQ(p["a|b|ar[M/T]"]["mean_diff"], "-2");
  EXPECT_EQ(p["a|b|ar[M/T]"]["ci_lo"], "-2");
  EXPECT_EQ(p["a|b|ar[M/T]"]["ci_hi"], "-2");
  EXPECT_EQ(p["a|b|ar[M/T]"]["resolved"], "1");
  EXPECT_NE(log_.find("a - b"), std::string::npos) << log_;
}

TEST_F(Report, EvaluationCsvIsOverSeedsAndTableCsvPoolsEpisodes) {
  write();
  auto e = by_key(table("evaluation.csv"), {"arm", "metric"});
  EXPECT_EQ(e["a|ar"]["over"], "seeds");
  EXPECT_EQ(e["a|ar"]["n"], "2");
  EXPECT_EQ(e["a|ar"]["mean"], "1.5");  // trial means 1 and 2
  EXPECT_EQ(e["b|el"]["mean"], "35");   // trial means 30 and 40
  const Rows t = table("table.csv");
  ASSERT_EQ(t.size(), 2u);
  EXPECT_EQ(t[0][2], "ar_mean_a");
  EXPECT_EQ(t[1][2], "1.5");  // episodes 0, 2, 1, 3
  EXPECT_EQ(t[1][3], format_number(std::sqrt(1.25)));
  // With seeds, no arm is of one trial: nothing to compare episode by episode.
  EXPECT_EQ(table("evaluation_paired.csv").size(), 1u);
}

TEST_F(Report, CurvesCsvHasTheUpdatesEveryTrialOfTheArmHas) {
  write();
  const Rows c = table("curves.csv");
  EXPECT_EQ(c[0], (std::vector<std::string>{"arm", "global_updates", "env_steps", "n",
                                            "val_ar_mean", "ci_lo", "ci_hi", "level",
                                            "bootstrap_samples", "bootstrap_seed"}));
  ASSERT_EQ(c.size(), 5u);  // b's update 30 is in one trial only
  EXPECT_EQ(c[1],
            (std::vector<std::string>{"a", "10", "110", "2", "2", "1", "3", "0.95", "2000", "3"}));
  EXPECT_EQ(c[2][0], "a");
  EXPECT_EQ(c[2][1], "20");
  EXPECT_EQ(c[2][2], "210");
  EXPECT_EQ(c[2][4], "4");
  EXPECT_EQ(c[4][0], "b");
  EXPECT_EQ(c[4][1], "20");
  EXPECT_EQ(c[4][4], "2");
  EXPECT_EQ(c[4][5], "2");  // both trials at 2: no spread
}

TEST_F(Report, CurvesOfAnArmOfOneTrialHaveNoInterval) {
  const std::vector<Trial> one(trials_.begin(), trials_.begin() + 1);
  write_learning_curves(one,
                        {read_validation_curve((fs::path(one[0].dir) / "metrics.csv").string())},
                        stats_.bootstrap, (dir_ / "one.csv").string());
  const Rows c = table("one.csv");
  ASSERT_EQ(c.size(), 3u);
  EXPECT_EQ(c[1][3], "1");
  EXPECT_EQ(c[1][4], "1");
  EXPECT_EQ(c[1][5], "nan");
  EXPECT_EQ(c[1][6], "nan");
}

TEST_F(Report, EvaluationPairedComparesTheSameEpisodes) {
  fs::create_directories(dir_);
  const std::vector<ArmEpisodes> arms = {{"x", {{3, 4, 5}}, {{10, 10, 10}}},
                                         {"y", {{1, 2, 3}}, {{10, 10, 10}}}};
  std::ostringstream log;
  const std::string path = (dir_ / "evaluation_paired.csv").string();
  write_evaluation_paired(arms, {{"M", "T"}}, stats_.bootstrap, path, log);
  auto p = by_key(read_csv(path), {"arm_a", "arm_b", "metric"});
  EXPECT_EQ(p["x|y|ar"]["n"], "3");
  EXPECT_EQ(p["x|y|ar"]["mean_diff"], "2");
  EXPECT_EQ(p["x|y|ar"]["ci_lo"], "2");
  EXPECT_EQ(p["x|y|ar"]["resolved"], "1");
  EXPECT_EQ(p["x|y|el"]["mean_diff"], "0");
  EXPECT_EQ(p["x|y|el"]["resolved"], "0");
  EXPECT_NE(log.str().find("x - y  M/T: +2.0 [+2.0, +2.0], 3 episodes"), std::string::npos)
      << log.str();
  // Different episode counts cannot be paired.
  const std::vector<ArmEpisodes> uneven = {{"x", {{3, 4}}, {{1, 1}}},
                                           {"y", {{1, 2, 3}}, {{1, 1, 1}}}};
  EXPECT_THROW(write_evaluation_paired(uneven, {{"M", "T"}}, stats_.bootstrap, path, log), Error);
}

}  // namespace
}  // namespace advat::lab

// `advat nash` end to end: the known-answer games written as payoff tables, solved by the
// built program, and its nash.csv / value.csv put through the same checks as the library's
// answers; the bootstrap from an eval.csv-shaped table; bad tables as one-line errors.
// `advat crossplay`: common random numbers, parallel = serial, resume, and its tables
// feeding `advat nash`.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "advat/csv.h"
#include "advat/lab/nash_testing.h"
#include "advat/rng.h"
#include "csv_docs.h"
#include "e2e_support.h"

namespace advat::lab {
namespace {
namespace fs = std::filesystem;
using e2e::Result;
using e2e::run_advat;
using e2e::slurp;

class AnalysisCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("advat_analysis_cli_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  Result advat(const std::string& args) { return run_advat(args, dir_); }
  std::string file(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return (dir_ / name).string();
  }
  void expect_user_error(const std::string& args, const std::vector<std::string>& parts) {
    const Result r = advat(args);
    EXPECT_EQ(r.code, 2) << args << "\n" << r.out;
    EXPECT_EQ(r.err.rfind("advat: error: ", 0), 0u) << r.err;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "not one line:\n" << r.err;
    for (const auto& p : parts) EXPECT_NE(r.err.find(p), std::string::npos) << r.err;
  }
  fs::path dir_;
};

TEST_F(AnalysisCli, ZeroSumKnownGames) {
  for (const auto& g : known_zero_sum_games()) {
    const fs::path p = dir_ / (g.name + ".csv"), out = dir_ / g.name;
    write_payoff_csv(p.string(), g.a);
    const Result r = advat("nash " + p.string() + " --out " + out.string());
    ASSERT_EQ(r.code, 0) << g.name << ": " << r.err;
    EXPECT_NE(r.out.find("value"), std::string::npos) << r.out;
    check_zero_sum_answer(g, read_zero_sum_answer(out.string()));
  }
}

TEST_F(AnalysisCli, GeneralSumKnownGames) {
  for (const auto& g : known_general_sum_games()) {
    const fs::path p = dir_ / (g.name + ".csv"), out = dir_ / g.name;
    write_payoff_csv(p.string(), g.a, g.b);
    const Result r =
        advat("nash " + p.string() + " --game general-sum --seed 4 --out " + out.string());
    ASSERT_EQ(r.code, 0) << g.name << ": " << r.err;
    check_general_sum_answer(g, read_general_sum_answer(out.string()));
  }
}

// Rock-paper-scissors with noise, plus a dominated tracker D, in eval.csv's columns; the
// payoff table is its summary.csv-style mean.
TEST_F(AnalysisCli, BootstrapFromAnEvalCsv) {
  const auto& g = known_zero_sum_games()[4];  // dominated_row
  std::string episodes = "scenario,tracker,target,episode,ar\n";
  std::vector<std::vector<double>> sum(4, std::vector<double>(3, 0));
  Rng rng(2);
  const int k = 60;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 3; ++j)
      for (int e = 0; e < k; ++e) {
        const double v = g.a(i, j) + 0.2 * rng.normal();
        sum[i][j] += v;
        episodes += "s,T" + std::to_string(i) + ",G" + std::to_string(j) + "," + std::to_string(e) +
                    "," + format_number(v) + "\n";
      }
  Eigen::MatrixXd mean(4, 3);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 3; ++j) mean(i, j) = sum[i][j] / k;
  const std::string ep = file("eval.csv", episodes), pay = (dir_ / "summary.csv").string();
  write_payoff_csv(pay, mean);
  const std::string args = "nash " + pay + " --bootstrap 40 --episodes-csv " + ep + " --out ";
  const Result r = advat(args + (dir_ / "b1").string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("bootstrap interval"), std::string::npos) << r.out;
  const auto value = read_csv((dir_ / "b1" / "value.csv").string());
  const double v = std::stod(value[1][1]), lo = std::stod(value[1][2]), hi = std::stod(value[1][3]);
  EXPECT_LE(lo, v);
  EXPECT_GE(hi, v);
  EXPECT_LT(hi - lo, 0.3);
  const auto nash = read_csv((dir_ / "b1" / "nash.csv").string());
  ASSERT_EQ(nash.size(), 8u);
  advat::testing::expect_documented_header("value.csv", value[0]);
  advat::testing::expect_documented_header("nash.csv", nash[0]);
  EXPECT_EQ(nash[4][1], "T3");
  EXPECT_EQ(std::stod(nash[4][4]), 0.0) << "the dominated tracker is never in the support";
  EXPECT_GT(std::stod(nash[1][4]), 0.9);
  // Same seed, same files.
  ASSERT_EQ(advat(args + (dir_ / "b2").string()).code, 0);
  EXPECT_EQ(slurp(dir_ / "b1" / "value.csv"), slurp(dir_ / "b2" / "value.csv"));
  EXPECT_EQ(slurp(dir_ / "b1" / "nash.csv"), slurp(dir_ / "b2" / "nash.csv"));
}

TEST_F(AnalysisCli, BadInputIsOneLine) {
  const std::string h = "tracker,target,ar_mean\n", out = " --out " + (dir_ / "bad").string();
  expect_user_error("nash " + file("m.csv", h + "A,X,1\nA,Y,2\nB,X,3\n") + out,
                    {"m.csv", "missing cell"});
  expect_user_error("nash " + file("n.csv", h + "A,X,1\nA,Y,NaN\n") + out, {"n.csv:3", "finite"});
  expect_user_error("nash " + file("d.csv", h + "A,X,1\nA,Y,2\nA,Y,2\n") + out,
                    {"d.csv:4", "duplicated cell"});
  expect_user_error("nash " + file("o.csv", h + "A,X,1\n") + out, {"o.csv", "one strategy only"});
  expect_user_error("nash " + file("c.csv", "tracker,target,el_mean\nA,X,1\nA,Y,2\n") + out,
                    {"c.csv", "no column 'ar_mean'"});
  expect_user_error("nash " + (dir_ / "absent.csv").string() + out, {"absent.csv", "cannot read"});
  expect_user_error("nash " + file("g.csv", h + "A,X,1\nA,Y,2\n") + " --bootstrap 5" + out,
                    {"--episodes-csv"});
  EXPECT_FALSE(fs::exists(dir_ / "bad")) << "a failed nash must not write its output directory";
}

// ---- crossplay --------------------------------------------------------------------------

constexpr const char* kCrossplay = R"(episodes: 4
seed: 3
scenarios:
  - {label: Block, scenario: SRC/scenarios/grid_block_nav.yaml}
trackers:
  - {label: Oracle, policy: oracle}
  - {label: Random, policy: random}
  - {label: Ram, policy: rambler}
targets:
  - {label: Nav, policy: navigator}
  - {label: Ram, policy: rambler}
)";

std::string with_source_root(std::string text) {
  const std::string root = fs::current_path().string();
  for (size_t p; (p = text.find("SRC")) != std::string::npos;) text.replace(p, 3, root);
  return text;
}

TEST_F(AnalysisCli, CrossplayTablesParallelResumeAndNash) {
  const std::string cfg = file("cp.yaml", with_source_root(kCrossplay));
  const fs::path a = dir_ / "cp_a", b = dir_ / "cp_b";
  const Result r = advat("crossplay " + cfg + " --jobs 2 --out " + a.string());
  ASSERT_EQ(r.code, 0) << r.err;
  const auto rows = read_csv((a / "crossplay.csv").string());
  ASSERT_EQ(rows.size(), 1u + 6 * 4);
  advat::testing::expect_documented_header("crossplay.csv", rows[0]);
  // Common random numbers: the Oracle-Nav cell is `advat eval`'s episodes, same seed.
  ASSERT_EQ(advat("eval scenarios/grid_block_nav.yaml --episodes 4 --seed 3 --out " +
                  (dir_ / "ev").string())
                .code,
            0);
  const auto ev = read_csv((dir_ / "ev" / "eval.csv").string());
  for (int e = 0; e < 4; ++e) {
    EXPECT_EQ(rows[1 + e][0] + rows[1 + e][1], "OracleNav");
    EXPECT_EQ(rows[1 + e][4], ev[1 + e][7]) << "episode " << e;
  }
  // payoff.csv: mean, sample sd and standard error of each cell's rows.
  const auto pay = read_csv((a / "payoff.csv").string());
  ASSERT_EQ(pay.size(), 7u);
  advat::testing::expect_documented_header("payoff.csv", pay[0]);
  EXPECT_EQ(pay[0][4], "ar_mean");
  double sum = 0, sq = 0;
  for (int e = 0; e < 4; ++e) sum += std::stod(rows[5 + e][4]);
  const double mean = sum / 4;
  for (int e = 0; e < 4; ++e) sq += std::pow(std::stod(rows[5 + e][4]) - mean, 2);
  EXPECT_NEAR(std::stod(pay[2][4]), mean, 1e-9);
  EXPECT_NEAR(std::stod(pay[2][5]), std::sqrt(sq / 3), 1e-9);
  EXPECT_NEAR(std::stod(pay[2][6]), std::sqrt(sq / 3) / 2, 1e-9);
  // The reward shape's penalty term is averaged like the returns (columns found by name).
  const auto col = [](const std::vector<std::string>& header, const std::string& name) {
    return size_t(std::find(header.begin(), header.end(), name) - header.begin());
  };
  const size_t pen = col(rows[0], "penalty"), pen_mean = col(pay[0], "penalty_mean");
  ASSERT_LT(pen, rows[0].size());
  ASSERT_LT(pen_mean, pay[0].size());
  double pen_sum = 0;
  for (int e = 0; e < 4; ++e) pen_sum += std::stod(rows[5 + e][pen]);
  EXPECT_NEAR(std::stod(pay[2][pen_mean]), pen_sum / 4, 1e-9);
  double pen_all = 0;  // pzr charges the target when it is far or off-centre: never all 0
  for (size_t r = 1; r < rows.size(); ++r) pen_all += std::stod(rows[r][pen]);
  EXPECT_GT(pen_all, 0);
  // One job gives the same files; a resumed crossplay replays only the missing cells.
  ASSERT_EQ(advat("crossplay " + cfg + " --out " + b.string()).code, 0);
  EXPECT_EQ(slurp(a / "crossplay.csv"), slurp(b / "crossplay.csv"));
  fs::remove_all(b / "cells" / "0_1_1");
  fs::remove(b / "cells" / "0_2_0" / "done");
  const Result resumed = advat("crossplay " + cfg + " --out " + b.string());
  ASSERT_EQ(resumed.code, 0) << resumed.err;
  EXPECT_NE(resumed.out.find("4 done before"), std::string::npos) << resumed.out;
  EXPECT_EQ(slurp(a / "crossplay.csv"), slurp(b / "crossplay.csv"));
  EXPECT_EQ(slurp(a / "payoff.csv"), slurp(b / "payoff.csv"));
  expect_user_error("crossplay " + cfg + " episodes=5 --out " + b.string(),
                    {b.string(), "another --out"});
  // The tables are what `advat nash` reads.
  const Result n = advat("nash " + (a / "payoff.csv").string() + " --bootstrap 20 --episodes-csv " +
                         (a / "crossplay.csv").string() + " --out " + (dir_ / "cp_nash").string());
  ASSERT_EQ(n.code, 0) << n.err;
  const auto nash = read_csv((dir_ / "cp_nash" / "nash.csv").string());
  EXPECT_EQ(nash[1][1], "Oracle");
  EXPECT_NEAR(std::stod(nash[1][2]), 1.0, 1e-9) << "the oracle dominates the scripted trackers";
}

TEST_F(AnalysisCli, CrossplayConfigErrors) {
  const std::string head = "episodes: 2\nscenarios: [{scenario: " + fs::current_path().string() +
                           "/scenarios/grid_block_nav.yaml}]\n"
                           "targets: [{label: Nav, policy: navigator}]\ntrackers:\n";
  expect_user_error("crossplay " + file("u.yaml", head + "  - {label: O, polcy: oracle}\n"),
                    {"u.yaml:5:", "unknown key 'polcy'", "did you mean 'policy'"});
  expect_user_error("crossplay " + file("l.yaml", head + "  - {policy: oracle}\n"),
                    {"l.yaml:5:", "label is required"});
  expect_user_error(
      "crossplay " + file("g.yaml", head + "  - {label: S, checkpoint: none/*.ckpt}\n"),
      {"g.yaml:5:", "no checkpoint matches"});
  expect_user_error("crossplay " + file("t.yaml", head), {"t.yaml", "'trackers' must be"});
  const fs::path out = dir_ / "no_ckpt";
  expect_user_error("crossplay " +
                        file("c.yaml", head + "  - {label: L, checkpoint: /no/such.ckpt}\n") +
                        " --out " + out.string(),
                    {"/no/such.ckpt", "no such checkpoint"});
  EXPECT_FALSE(fs::exists(out)) << "a failed crossplay must not write its output directory";
}

// `advat exploit` end to end: a tiny tracker from `advat train`, frozen; two best-response
// targets of 200 updates each; cross-play with the population; tables for `advat nash`.
TEST_F(AnalysisCli, ExploitTrainsBestResponsesAndFeedsNash) {
  const fs::path tracker = dir_ / "tracker";
  const Result t = advat(
      "train configs/ram_2d.yaml --budget 20 --workers 1 episode.max_steps=50 "
      "validation.episodes=2 validation.every=10 --out " +
      tracker.string());
  ASSERT_EQ(t.code, 0) << t.err;
  const std::string ckpt = (tracker / "best.ckpt").string();
  const std::string before = slurp(ckpt);
  const std::string frozen = "'trackers=[{label: Tiny, checkpoint: " + ckpt + "}]'";
  const fs::path out = dir_ / "exploit";
  // A training key on the command line reaches every best response, after the config's
  // own overrides (validation.episodes=3).
  const std::string training = " validation.episodes=2";
  const Result r =
      advat("exploit tests/e2e/tiny_exploit.yaml " + frozen + training + " --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.err << r.out;
  EXPECT_EQ(slurp(ckpt), before) << "the frozen tracker's checkpoint changed";
  for (const char* seed : {"seed1", "seed2"}) {
    EXPECT_TRUE(fs::exists(out / "train" / "Tiny" / seed / "done")) << seed;
    const YAML::Node y = YAML::LoadFile((out / "train" / "Tiny" / seed / "resolved.yaml").string());
    EXPECT_EQ(y["validation"]["episodes"].as<int>(), 2) << seed;
    EXPECT_EQ(y["validation"]["every"].as<int>(), 50) << seed;  // the config's own
  }

  const auto ex = read_csv((out / "exploit.csv").string());
  ASSERT_EQ(ex.size(), 2u);
  advat::testing::expect_documented_header("exploit.csv", ex[0]);
  const auto br = read_csv((out / "best_responses.csv").string());
  ASSERT_EQ(br.size(), 3u);
  advat::testing::expect_documented_header("best_responses.csv", br[0]);
  const auto pay = read_csv((out / "payoff.csv").string());
  ASSERT_EQ(pay.size(), 1u + 4);  // Tiny x {Nav, Ram, BR-Tiny@seed1, BR-Tiny@seed2}
  advat::testing::expect_documented_header("payoff.csv", pay[0]);
  EXPECT_EQ(pay[3][1], "BR-Tiny@seed1");
  EXPECT_EQ(pay[4][1], "BR-Tiny@seed2");
  // exploit.csv from the cells: the mean over seeds of the best-response cells, and the
  // worst case is the lowest AR of any target.
  auto col = [](const std::vector<std::string>& h, const char* name) {
    return size_t(std::find(h.begin(), h.end(), name) - h.begin());
  };
  const double br1 = std::stod(pay[3][4]), br2 = std::stod(pay[4][4]);
  EXPECT_NEAR(std::stod(ex[1][col(ex[0], "br_ar_mean")]), (br1 + br2) / 2, 1e-9);
  EXPECT_LE(std::stod(ex[1][col(ex[0], "br_ar_low")]), std::min(br1, br2) + 1e-9);
  EXPECT_GE(std::stod(ex[1][col(ex[0], "br_ar_high")]), std::max(br1, br2) - 1e-9);
  double lowest = INFINITY, population = INFINITY;
  for (size_t i = 1; i < pay.size(); ++i) {
    lowest = std::min(lowest, std::stod(pay[i][4]));
    if (i <= 2) population = std::min(population, std::stod(pay[i][4]));
  }
  EXPECT_NEAR(std::stod(ex[1][col(ex[0], "overall_worst_ar")]), lowest, 1e-9);
  EXPECT_NEAR(std::stod(ex[1][col(ex[0], "population_worst_ar")]), population, 1e-9);

  const Result n =
      advat("nash " + (out / "payoff.csv").string() + " --bootstrap 20 --episodes-csv " +
            (out / "crossplay.csv").string() + " --out " + (out / "nash").string());
  ASSERT_EQ(n.code, 0) << n.err;
  const auto nash = read_csv((out / "nash" / "nash.csv").string());
  ASSERT_EQ(nash.size(), 1u + 1 + 4);
  EXPECT_EQ(nash[4][1], "BR-Tiny@seed1");

  // Run again: every trial and cell is kept, nothing retrained.
  const Result again =
      advat("exploit tests/e2e/tiny_exploit.yaml " + frozen + training + " --out " + out.string());
  ASSERT_EQ(again.code, 0) << again.err;
  EXPECT_NE(again.out.find("4 done before"), std::string::npos) << again.out;
  EXPECT_EQ(again.out.find("running"), std::string::npos) << again.out;
}

// `advat exploit` of a mixed strategy: a frozen `mixture` entry (a scripted tracker and a
// tiny trained one whose checkpoint is relative to the config) trained against by best
// responses, then cross-played as one agent whose episodes name the member that played.
TEST_F(AnalysisCli, ExploitAttacksAMixture) {
  const fs::path tracker = dir_ / "tracker";
  ASSERT_EQ(advat("train configs/ram_2d.yaml --budget 20 --workers 1 episode.max_steps=50 "
                  "validation.episodes=2 validation.every=10 --out " +
                  tracker.string())
                .code,
            0);
  const std::string root = fs::current_path().string();
  const std::string config = file("mix.yaml", "exploit: tracker\ntrain: " + root +
                                                  "/configs/advat_2d.yaml\n"
                                                  "overrides: [learner.global_updates=200, "
                                                  "learner.workers=1, episode.max_steps=100,\n"
                                                  "  validation.episodes=2, validation.every=50, "
                                                  "\"test.scenarios=[]\"]\n"
                                                  "seeds: 2\nepisodes: 6\nscenarios:\n"
                                                  "  - {label: Block, scenario: " +
                                                  root +
                                                  "/scenarios/grid_block_nav.yaml, overrides: "
                                                  "[episode.max_steps=100]}\n"
                                                  "trackers:\n"
                                                  "  - label: Mix\n"
                                                  "    policy: mixture\n"
                                                  "    weights: [0.5, 0.5]\n"
                                                  "    members:\n"
                                                  "      - {policy: oracle}\n"
                                                  "      - {checkpoint: tracker/best.ckpt, "
                                                  "label: Tiny}\n"
                                                  "targets:\n  - {label: Nav, policy: navigator}\n"
                                                  "statistics: {bootstrap: 200, seed: 3}\n");
  const fs::path out = dir_ / "mix_exploit";
  const Result r = advat("exploit " + config + " --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.err << r.out;

  // Each best response trained against the whole mixture, its checkpoint member found.
  for (const char* seed : {"seed1", "seed2"}) {
    const YAML::Node y =
        YAML::LoadFile((out / "train" / "Mix" / seed / "resolved.yaml").string())["scenario"];
    ASSERT_EQ(y["tracker"]["policy"].as<std::string>(), "mixture") << seed;
    ASSERT_EQ(y["tracker"]["members"].size(), 2u) << seed;
    EXPECT_EQ(y["tracker"]["members"][0]["policy"].as<std::string>(), "oracle");
    EXPECT_EQ(fs::path(y["tracker"]["members"][1]["checkpoint"].as<std::string>()),
              fs::path(dir_ / "tracker" / "best.ckpt"));
    EXPECT_EQ(y["target"]["policy"].as<std::string>(), "a3c") << seed;
  }
  const auto pay = read_csv((out / "payoff.csv").string());
  ASSERT_EQ(pay.size(), 1u + 3);  // Mix x {Nav, BR-Mix@seed1, BR-Mix@seed2}
  EXPECT_EQ(pay[1][0], "Mix");
  EXPECT_EQ(pay[2][1], "BR-Mix@seed1");
  // Both members played some episodes, and eval's member column names them.
  const auto episodes = read_csv((out / "crossplay.csv").string());
  ASSERT_EQ(episodes.size(), 1u + 3 * 6);
  const size_t member = size_t(std::find(episodes[0].begin(), episodes[0].end(), "tracker_member") -
                               episodes[0].begin());
  std::set<std::string> played;
  for (size_t i = 1; i < episodes.size(); ++i) played.insert(episodes[i][member]);
  EXPECT_EQ(played, (std::set<std::string>{"0:oracle", "1:Tiny"}));

  // The worst best response is the lowest of its two cells; each best response's curve
  // slope is over its last 3 validations (4 of them: 50, 100, 150, 200 updates).
  auto col = [](const std::vector<std::string>& h, const char* name) {
    return size_t(std::find(h.begin(), h.end(), name) - h.begin());
  };
  const auto ex = read_csv((out / "exploit.csv").string());
  ASSERT_EQ(ex.size(), 2u);
  advat::testing::expect_documented_header("exploit.csv", ex[0]);
  const double br1 = std::stod(pay[2][4]), br2 = std::stod(pay[3][4]);
  EXPECT_NEAR(std::stod(ex[1][col(ex[0], "br_ar_worst")]), std::min(br1, br2), 1e-9);
  EXPECT_EQ(ex[1][col(ex[0], "br_worst_seed")], br2 < br1 ? "2" : "1");
  const auto br = read_csv((out / "best_responses.csv").string());
  ASSERT_EQ(br.size(), 3u);
  advat::testing::expect_documented_header("best_responses.csv", br[0]);
  int improving = 0;
  for (size_t i = 1; i < br.size(); ++i) {
    EXPECT_EQ(br[i][col(br[0], "curve_points")], "3");
    const double slope = std::stod(br[i][col(br[0], "curve_slope")]);
    const double se = std::stod(br[i][col(br[0], "curve_slope_se")]);
    ASSERT_TRUE(std::isfinite(slope) && std::isfinite(se)) << br[i][col(br[0], "curve_slope")];
    // A best-response target improves while the tracker's AR falls.
    const bool still = -slope > 2 * se;
    EXPECT_EQ(br[i][col(br[0], "still_improving")], still ? "1" : "0");
    improving += still;
  }
  EXPECT_EQ(ex[1][col(ex[0], "br_still_improving")], std::to_string(improving));
  EXPECT_NE(r.out.find("(seed " + ex[1][col(ex[0], "br_worst_seed")] + ")"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("BR-Mix@seed2"), std::string::npos) << r.out;
}

TEST_F(AnalysisCli, ExploitBadInputIsOneLine) {
  const std::string cfg = "tests/e2e/tiny_exploit.yaml ";
  const std::string oracle = "'trackers=[{label: O, policy: oracle}]' ";
  const std::string out = " --out " + (dir_ / "bad").string();
  expect_user_error("exploit " + cfg + "'trackers=[{label: T, checkpoint: /no/such.ckpt}]'" + out,
                    {"/no/such.ckpt", "no such checkpoint"});
  // A tracker-only checkpoint cannot be a frozen target (--target).
  const fs::path tracker = dir_ / "tracker";
  ASSERT_EQ(advat("train configs/ram_2d.yaml --budget 2 --workers 1 episode.max_steps=20 "
                  "validation.episodes=1 validation.every=2 --out " +
                  tracker.string())
                .code,
            0);
  const std::string tracker_only = (tracker / "best.ckpt").string();
  expect_user_error("exploit " + cfg + oracle +
                        "--target 'targets=[{label: T, checkpoint: " + tracker_only + "}]'" + out,
                    {"best.ckpt", "no trained target in this checkpoint", "it holds: tracker"});
  expect_user_error("exploit " + file("u.yaml", "seeds: 2\nepisods: 3\n") + out,
                    {"u.yaml:2:", "unknown key 'episods'", "did you mean 'episodes'"});
  expect_user_error("exploit " + cfg + oracle + "exploited=[Nobody]" + out,
                    {"exploited[0]", "'Nobody' is not one of the trackers"});
  expect_user_error("exploit " + cfg + oracle + "seeds=0" + out, {"seeds", "integer >= 1"});
  // The best responses must be what the training config trains: ram_2d trains a tracker.
  expect_user_error("exploit " + cfg + "'trackers=[{label: T, checkpoint: " + tracker_only +
                        "}]' train=../../configs/ram_2d.yaml overrides=[]" + out,
                    {"ram_2d.yaml", "nothing to train"});
  // A mixture entry's mistakes at its line: weights that do not match its members, a
  // misspelt member policy, a checkpoint on the mixture itself.
  const std::string head = "exploit: tracker\ntrain: " + fs::current_path().string() +
                           "/configs/advat_2d.yaml\nseeds: 1\nscenarios:\n  - {label: B, "
                           "scenario: " +
                           fs::current_path().string() +
                           "/scenarios/grid_block_nav.yaml}\ntargets: [{label: N, policy: "
                           "navigator}]\ntrackers:\n  - ";
  expect_user_error(
      "exploit " +
          file("m1.yaml", head + "{label: M, policy: mixture, weights: [1, 2], members: [{policy: "
                                 "oracle}]}\n") +
          out,
      {"m1.yaml:8:", "trackers[0]", "weights has 2 number(s) for 1 member(s)"});
  expect_user_error("exploit " +
                        file("m2.yaml", head + "{label: M, policy: mixture, weights: [1], "
                                               "members: [{policy: oracl}]}\n") +
                        out,
                    {"m2.yaml:8:", "unknown policy 'oracl'", "did you mean 'oracle'"});
  expect_user_error("exploit " +
                        file("m3.yaml", head + "{label: M, policy: mixture, checkpoint: x.ckpt, "
                                               "weights: [1], members: [{policy: oracle}]}\n") +
                        out,
                    {"m3.yaml:8:", "takes no checkpoint"});
  EXPECT_FALSE(fs::exists(dir_ / "bad")) << "a failed exploit must not write its output";
}

}  // namespace
}  // namespace advat::lab

// `advat nash` end to end: the known-answer games written as payoff tables, solved by the
// built program, and its nash.csv / value.csv put through the same checks as the library's
// answers; the bootstrap from an eval.csv-shaped table; bad tables as one-line errors.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "advat/csv.h"
#include "advat/rng.h"
#include "analysis/analysis_testing.h"

namespace advat::analysis {
namespace {
namespace fs = std::filesystem;

class NashCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("advat_nash_cli_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  struct Result {
    int code = -1;
    std::string out, err;
  };
  Result advat(const std::string& args) {
    const fs::path out = dir_ / "stdout.txt", err = dir_ / "stderr.txt";
    const std::string cmd =
        std::string(ADVAT_BIN) + " " + args + " >" + out.string() + " 2>" + err.string();
    const int status = std::system(cmd.c_str());
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out), slurp(err)};
  }
  static std::string slurp(const fs::path& p) {
    std::stringstream ss;
    ss << std::ifstream(p).rdbuf();
    return ss.str();
  }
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

TEST_F(NashCli, ZeroSumKnownGames) {
  for (const auto& g : known_zero_sum_games()) {
    const fs::path p = dir_ / (g.name + ".csv"), out = dir_ / g.name;
    write_payoff_csv(p.string(), g.a);
    const Result r = advat("nash " + p.string() + " --out " + out.string());
    ASSERT_EQ(r.code, 0) << g.name << ": " << r.err;
    EXPECT_NE(r.out.find("value"), std::string::npos) << r.out;
    check_zero_sum_answer(g, read_zero_sum_answer(out.string()));
  }
}

TEST_F(NashCli, GeneralSumKnownGames) {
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
TEST_F(NashCli, BootstrapFromAnEvalCsv) {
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
  EXPECT_EQ(nash[4][1], "T3");
  EXPECT_EQ(std::stod(nash[4][4]), 0.0) << "the dominated tracker is never in the support";
  EXPECT_GT(std::stod(nash[1][4]), 0.9);
  // Same seed, same files.
  ASSERT_EQ(advat(args + (dir_ / "b2").string()).code, 0);
  EXPECT_EQ(slurp(dir_ / "b1" / "value.csv"), slurp(dir_ / "b2" / "value.csv"));
  EXPECT_EQ(slurp(dir_ / "b1" / "nash.csv"), slurp(dir_ / "b2" / "nash.csv"));
}

TEST_F(NashCli, BadInputIsOneLine) {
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

}  // namespace
}  // namespace advat::analysis

// `advat combine`: the parts' rows in the whole experiment's order, and every refusal of
// directories that are not parts of one experiment.
#include "advat/lab/combine.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "advat/csv.h"
#include "advat/error.h"

namespace advat::lab {
namespace {
namespace fs = std::filesystem;

using Rows = std::vector<std::vector<std::string>>;

void write_rows(const fs::path& path, const Rows& rows) {
  fs::create_directories(path.parent_path());
  std::ofstream f(path);
  for (const auto& r : rows) {
    for (size_t i = 0; i < r.size(); ++i) f << (i ? "," : "") << csv_escape(r[i]);
    f << "\n";
  }
}

class Combine : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("advat_combine_test_" + std::to_string(::getpid()));
    fs::remove_all(root_);
  }
  void TearDown() override { fs::remove_all(root_); }

  // A part with one trial of arm `arm`, two settings (M/A, M/B) of two episodes each.
  fs::path part(const std::string& name, const std::string& arm, const std::string& seed = "7",
                const std::string& level = "0.95") {
    const fs::path d = root_ / name;
    write_rows(d / "trials.csv", {{"trial", "arm", "run", "seed"}, {arm, arm, arm, ""}});
    write_rows(d / "arms.csv",
               {{"arm", "metric", "mean", "level", "bootstrap_samples", "bootstrap_seed"},
                {arm, "best_val_ar", "1", level, "100", "1"}});
    write_rows(d / "paired.csv", {{"arm_a", "arm_b", "metric"}});
    write_rows(d / "evaluation.csv",
               {{"map", "target", "arm", "mean", "level", "bootstrap_samples", "bootstrap_seed"},
                {"M", "A", arm, "1", level, "100", "1"},
                {"M", "B", arm, "2", level, "100", "1"}});
    write_rows(d / "summary.csv",
               {{"scenario", "ar_mean"}, {"M_A_" + arm, "1"}, {"M_B_" + arm, "2"}});
    write_rows(d / "eval.csv", {{"scenario", "episode", "seed", "ar"},
                                {"M_A_" + arm, "0", seed, "1"},
                                {"M_A_" + arm, "1", "8", "1"},
                                {"M_B_" + arm, "0", seed, "2"},
                                {"M_B_" + arm, "1", "8", "2"}});
    write_rows(d / "table.csv", {{"map", "target", "ar_mean_" + arm, "ar_std_" + arm,
                                  "el_mean_" + arm, "el_std_" + arm},
                                 {"M", "A", "1", "0", "10", "0"},
                                 {"M", "B", "2", "0", "20", "0"}});
    write_rows(d / arm / "metrics.csv", {{"global_updates"}, {"1"}});
    std::ofstream(d / ("resolved-M_A_" + arm + ".yaml")) << "world: grid\n";
    return d;
  }
  std::string fails(const std::vector<fs::path>& parts, const std::string& out = "out") {
    std::vector<std::string> dirs;
    for (const auto& p : parts) dirs.push_back(p.string());
    try {
      combine_experiments((root_ / out).string(), dirs);
    } catch (const Error& e) {
      return e.what();
    }
    return "";
  }
  Rows out(const std::string& name) { return read_csv((root_ / "out" / name).string()); }

  fs::path root_;
};

TEST_F(Combine, RowsAreSettingMajorThenPartByPart) {
  const fs::path a = part("a", "X"), b = part("b", "Y");
  EXPECT_EQ(fails({a, b}), "");
  const Rows e = out("evaluation.csv");
  ASSERT_EQ(e.size(), 5u);
  EXPECT_EQ((std::vector<std::string>{e[1][1], e[1][2], e[2][1], e[2][2], e[3][1], e[3][2]}),
            (std::vector<std::string>{"A", "X", "A", "Y", "B", "X"}));
  const Rows ev = out("eval.csv");  // by the setting in the scenario label
  EXPECT_EQ((std::vector<std::string>{ev[1][0], ev[3][0], ev[5][0], ev[7][0]}),
            (std::vector<std::string>{"M_A_X", "M_A_Y", "M_B_X", "M_B_Y"}));
  const Rows t = out("trials.csv");  // no setting: part by part
  EXPECT_EQ(t[1][0], "X");
  EXPECT_EQ(t[2][0], "Y");
  EXPECT_EQ(out("table.csv")[0], (std::vector<std::string>{"map", "target", "ar_mean_X", "ar_std_X",
                                                           "ar_mean_Y", "ar_std_Y", "el_mean_X",
                                                           "el_std_X", "el_mean_Y", "el_std_Y"}));
  EXPECT_EQ(out("table.csv")[2],
            (std::vector<std::string>{"M", "B", "2", "0", "2", "0", "20", "0", "20", "0"}));
  const Rows parts = out("parts.csv");
  EXPECT_EQ(parts[1], (std::vector<std::string>{"X", a.string()}));
  EXPECT_TRUE(fs::exists(root_ / "out" / "Y" / "metrics.csv"));
  EXPECT_TRUE(fs::exists(root_ / "out" / "resolved-M_A_Y.yaml"));
}

TEST_F(Combine, RefusesWhatIsNotOnePartsOfOneExperiment) {
  const fs::path a = part("a", "X");
  EXPECT_NE(fails({a, part("b", "X")}).find("arm X is in both"), std::string::npos);
  EXPECT_NE(fails({a, part("c", "Y", "9")})
                .find("differ in the evaluation episodes and their seeds (eval.csv)"),
            std::string::npos);
  EXPECT_NE(
      fails({a, part("d", "Y", "7", "0.9")}).find("differ in the bootstrap options of arms.csv"),
      std::string::npos);
  const fs::path e = part("e", "Y");
  write_rows(e / "table.csv", {{"map", "target", "ar_mean_Y"}, {"M", "A", "1"}, {"N", "B", "1"}});
  EXPECT_NE(fails({a, e}).find("differ in the evaluation settings"), std::string::npos);
  const fs::path f = part("f", "Y");
  write_rows(f / "summary.csv", {{"scenario", "el_mean"}, {"M_A_Y", "1"}});
  EXPECT_NE(fails({a, f}).find("differ in the columns of summary.csv"), std::string::npos);
  EXPECT_NE(fails({a, root_ / "nothing"}).find("not an experiment directory"), std::string::npos);
  const fs::path g = part("g", "Y");
  fs::remove(g / "eval.csv");
  EXPECT_NE(fails({a, g}).find("cannot read"), std::string::npos);
  // A second combine into the same directory.
  EXPECT_EQ(fails({a, part("h", "Y")}), "");
  EXPECT_NE(fails({a, root_ / "h"}).find("already holds an experiment"), std::string::npos);
}

}  // namespace
}  // namespace advat::lab

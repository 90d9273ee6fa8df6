// `advat combine`: parts of one experiment (arms trained apart, or seeds of one arm trained
// apart) give the tables one run of the whole writes, and every refusal of directories that
// are not parts of one experiment.
#include "advat/lab/combine.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>

#include "advat/csv.h"
#include "advat/error.h"
#include "advat/lab/report.h"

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

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

const std::vector<std::string> kTables = {"trials.csv",  "arms.csv",       "paired.csv",
                                          "curves.csv",  "evaluation.csv", "table.csv",
                                          "summary.csv", "eval.csv",       "evaluation_paired.csv"};

class Combine : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("advat_combine_test_" + std::to_string(::getpid()));
    fs::remove_all(root_);
  }
  void TearDown() override { fs::remove_all(root_); }

  // An experiment directory as the experiment writes it (the lab's report writer): every arm
  // x seed (no seeds: one trial per arm, named as the arm) with a validation curve and 3 test
  // episodes in two settings (M/A, M/B) made from the arm and the seed alone, so that a trial
  // is the same in whatever part it is. `eval_seed` is the evaluation seed of episode 0.
  fs::path experiment(const std::string& name, const std::vector<std::string>& arms,
                      const std::vector<uint64_t>& seeds, const std::string& eval_seed = "7",
                      double level = 0.95) {
    const fs::path d = root_ / name;
    fs::create_directories(d);
    std::vector<Trial> trials;
    for (const auto& arm : arms) {
      const std::vector<std::optional<uint64_t>> of_arm =
          seeds.empty() ? std::vector<std::optional<uint64_t>>{std::nullopt}
                        : std::vector<std::optional<uint64_t>>(seeds.begin(), seeds.end());
      for (const auto& seed : of_arm) {
        Trial t{.name = seed ? arm + "/seed" + std::to_string(*seed) : arm, .arm = arm, .run = arm};
        t.seed = seed;
        t.dir = (d / t.name).string();
        trials.push_back(t);
      }
    }
    const std::vector<SettingLabel> settings = {{"M", "A"}, {"M", "B"}};
    std::vector<std::vector<SettingResult>> results(settings.size());
    CsvWriter eval((d / "eval.csv").string(),
                   {"scenario", "world", "map_kind", "tracker", "target", "seed", "episode", "ar",
                    "el", "terminated", "truncated", "success", "target_return", "penalty",
                    "tracker_member", "target_member"});
    for (const auto& t : trials) {
      const double x = double(t.arm[0] - 'A') + 0.37 * double(t.seed.value_or(0));
      fs::create_directories(t.dir);
      CsvWriter m((fs::path(t.dir) / "metrics.csv").string(),
                  {"global_updates", "env_steps", "wall_seconds", "val_ar_mean", "val_el_mean"});
      for (int k = 1; k <= 3; ++k) m.row() << 10 * k << 200 * k << 0.5 * k << x * k + 240 << 90 + k;
      std::ofstream(fs::path(t.dir) / "resolved.yaml")
          << "learner: {lr: 0.001, seed: " << t.seed.value_or(0) << "}\n";
    }
    for (size_t s = 0; s < settings.size(); ++s)
      for (const auto& t : trials) {
        SettingResult r{fmt_label(settings[s], t), "grid", "block", t.arm, settings[s].target};
        for (int e = 0; e < 3; ++e) {
          EpisodeStats ep;
          ep.tracker_return = 100 * double(s) + 10 * std::sin(3 * double(e) + double(t.arm[0]) +
                                                              double(t.seed.value_or(0)));
          ep.length = 50 + e;
          ep.target_return = -ep.tracker_return;
          r.stats.add(ep);
          r.episodes.push_back(ep);
          eval.row() << r.scenario << r.world << r.map_kind << r.tracker << r.target
                     << (e ? std::to_string(e + 100) : eval_seed) << e << ep.tracker_return
                     << ep.length << ep.terminated << ep.truncated << ep.success << ep.target_return
                     << ep.penalty << ""
                     << "";
        }
        std::ofstream(d / ("resolved-" + replace_slash(r.scenario) + ".yaml"))
            << "# Fully resolved scenario (from " << r.scenario
            << ")\ntracker: {checkpoint: " << t.dir << "/best.ckpt, label: " << t.arm
            << "}\nworld: {name: grid}\n";
        results[s].push_back(r);
      }
    {
      CsvWriter summary((d / "summary.csv").string(), {"scenario", "ar_mean"});
      for (const auto& by_trial : results)
        for (const auto& r : by_trial) summary.row() << r.scenario << r.stats.ar.mean();
    }
    StatsOptions st;
    st.bootstrap = {.samples = 200, .seed = 3, .level = level};
    std::ostringstream log;
    write_sweep_report(trials, settings, results, st, d.string(), log);
    return d;
  }
  static std::string fmt_label(const SettingLabel& s, const Trial& t) {
    return s.map + "_" + s.target + "_" + t.name;
  }
  static std::string replace_slash(std::string s) {
    std::replace(s.begin(), s.end(), '/', '_');
    return s;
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
  // Every table of OUT equals the whole's, byte for byte.
  void expect_tables_of(const fs::path& whole, const std::string& out = "out") {
    for (const auto& t : kTables) {
      SCOPED_TRACE(t);
      ASSERT_TRUE(fs::exists(whole / t));
      EXPECT_EQ(slurp(root_ / out / t), slurp(whole / t));
    }
  }

  fs::path root_;
};

TEST_F(Combine, ArmsTrainedApartGiveTheTablesOfTheWhole) {
  const fs::path whole = experiment("whole", {"X", "Y"}, {});
  const fs::path a = experiment("a", {"X"}, {}), b = experiment("b", {"Y"}, {});
  ASSERT_EQ(fails({a, b}), "");
  expect_tables_of(whole);
  const Rows ev = read_csv((root_ / "out" / "eval.csv").string());  // setting-major
  EXPECT_EQ((std::vector<std::string>{ev[1][0], ev[4][0], ev[7][0], ev[10][0]}),
            (std::vector<std::string>{"M_A_X", "M_A_Y", "M_B_X", "M_B_Y"}));
  const Rows parts = read_csv((root_ / "out" / "parts.csv").string());
  EXPECT_EQ(parts[1], (std::vector<std::string>{"X", a.string()}));
  EXPECT_EQ(parts[2], (std::vector<std::string>{"Y", b.string()}));
  EXPECT_TRUE(fs::exists(root_ / "out" / "Y" / "metrics.csv"));
  EXPECT_TRUE(fs::exists(root_ / "out" / "resolved-M_A_Y.yaml"));
}

// Figure 4's seeds trained in separate output directories: the arms' intervals over seeds and
// the paired differences by seed are those of one run with every seed.
TEST_F(Combine, SeedsOfOneArmTrainedApartGiveTheTablesOfTheWhole) {
  const fs::path whole = experiment("whole", {"X", "Y"}, {1, 2, 3});
  const fs::path p1 = experiment("p1", {"X", "Y"}, {1}),
                 p23 = experiment("p23", {"X", "Y"}, {2, 3});
  ASSERT_EQ(fails({p1, p23}), "");
  expect_tables_of(whole);
  const Rows arms = read_csv((root_ / "out" / "arms.csv").string());
  EXPECT_EQ(arms[1][2], "3");  // n: the arm's three seeds
  // Seeds of one arm next to arms of their own.
  const fs::path y = experiment("y", {"Y"}, {1, 2, 3});
  fs::remove_all(root_ / "out");
  const fs::path x1 = experiment("x1", {"X"}, {1}), x23 = experiment("x23", {"X"}, {2, 3});
  ASSERT_EQ(fails({x1, x23, y}), "");
  expect_tables_of(whole);
}

TEST_F(Combine, RefusesWhatIsNotPartsOfOneExperiment) {
  const fs::path a = experiment("a", {"X"}, {});
  EXPECT_EQ(fails({a, experiment("b", {"X"}, {})}),
            "arm X has its one trial in both " + a.string() + " and " + (root_ / "b").string() +
                ": parts may share an arm only with other seeds");
  const fs::path s1 = experiment("s1", {"X"}, {1}), s12 = experiment("s12", {"X"}, {1, 2});
  EXPECT_EQ(fails({s1, s12}), "arm X has seed 1 in both " + s1.string() + " and " + s12.string() +
                                  ": parts may share an arm only with other seeds");
  // Trained from another checkout by another build: still seeds of one arm.
  const fs::path s2 = experiment("s2", {"X"}, {2});
  std::ofstream(s2 / "X" / "seed2" / "resolved.yaml")
      << "scenario_source: /elsewhere/a.yaml\nlearner: {lr: 0.001, seed: 2}\n"
         "validation: {episodes: 2, scenario_source: /elsewhere/b.yaml}\n"
         "build: {commit: 0123abc}\n";
  std::ofstream(s1 / "X" / "seed1" / "resolved.yaml", std::ios::app)
      << "validation: {episodes: 2, scenario_source: /here/b.yaml}\n";
  EXPECT_EQ(fails({s1, s2}, "out_s12"), "");
  std::ofstream(s1 / "X" / "seed1" / "resolved.yaml") << "learner: {lr: 0.001, seed: 1}\n";
  std::ofstream(s2 / "X" / "seed2" / "resolved.yaml") << "learner: {lr: 0.01, seed: 2}\n";
  EXPECT_EQ(fails({s1, s2}), "arm X differs between " + s1.string() + " and " + s2.string() +
                                 " in its resolved training config (X/seed1/resolved.yaml): "
                                 "they are not seeds of one arm");
  const fs::path s3 = experiment("s3", {"X"}, {3});
  std::ofstream(s3 / "resolved-M_B_X_seed3.yaml", std::ios::app) << "episode: {max_steps: 9}\n";
  EXPECT_EQ(fails({s1, s3}),
            "arm X differs between " + s1.string() + " and " + s3.string() +
                " in its evaluation setting M/B (resolved-M_B_X_seed1.yaml): they are not "
                "seeds of one arm");
  EXPECT_NE(fails({a, experiment("c", {"Y"}, {}, "9")})
                .find("differ in the evaluation episodes and their seeds (eval.csv)"),
            std::string::npos);
  EXPECT_NE(fails({a, experiment("d", {"Y"}, {}, "7", 0.9)})
                .find("differ in the bootstrap options of arms.csv"),
            std::string::npos);
  const fs::path e = experiment("e", {"Y"}, {});
  write_rows(e / "table.csv", {{"map", "target", "ar_mean_Y"}, {"M", "A", "1"}, {"N", "B", "1"}});
  EXPECT_NE(fails({a, e}).find("differ in the evaluation settings"), std::string::npos);
  const fs::path f = experiment("f", {"Y"}, {});
  write_rows(f / "summary.csv", {{"scenario", "el_mean"}, {"M_A_Y", "1"}});
  EXPECT_NE(fails({a, f}).find("differ in the columns of summary.csv"), std::string::npos);
  EXPECT_NE(fails({a, root_ / "nothing"}).find("not an experiment directory"), std::string::npos);
  const fs::path g = experiment("g", {"Y"}, {});
  fs::remove(g / "eval.csv");
  EXPECT_NE(fails({a, g}).find("cannot read"), std::string::npos);
  // A second combine into the same directory.
  const fs::path h = experiment("h", {"Y"}, {});
  EXPECT_EQ(fails({a, h}), "");
  EXPECT_NE(fails({a, h}).find("already holds an experiment"), std::string::npos);
}

}  // namespace
}  // namespace advat::lab

// `advat psro` as a user runs it: configs/psro_2d.yaml shrunk to two iterations of tiny best
// responses writes the documented tables with finite numbers and a tracker mixture that
// `advat eval` plays; a run killed with SIGKILL and rerun gives the same psro.csv; bad
// configs are one-line errors at their file:line.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <thread>

#include "advat/csv.h"
#include "csv_docs.h"
#include "e2e_support.h"

namespace {
namespace fs = std::filesystem;
using namespace advat::e2e;
using Rows = std::vector<std::vector<std::string>>;

// Two iterations, 200 one-worker updates per best response, 3 episodes of 100 steps a cell.
// The validation keys are training keys on the command line: psro sends them to every best
// response, after best_response.overrides.
const std::string kArgs =
    "configs/psro_2d.yaml --iterations 2 --budget 200 --workers 1 episodes=3 "
    "validation.episodes=2 validation.every=100 'best_response.overrides=[episode.max_steps=100]' "
    "'scenarios=[{label: Block, scenario: ../scenarios/grid_block_nav.yaml, overrides: "
    "[episode.max_steps=100]}]'";

std::string psro(const fs::path& out) { return "psro " + kArgs + " --out " + out.string(); }

// The uninterrupted run every other test compares with.
const fs::path& reference() {
  static const fs::path out = [] {
    const fs::path dir = scratch() / "ref";
    fs::create_directories(dir);
    const Result r = run_advat(psro(dir / "run"), dir);
    EXPECT_EQ(r.code, 0) << r.out << r.err;
    return dir / "run";
  }();
  return out;
}

// psro.csv without its one wall-time column.
Rows without_wall_time(const fs::path& csv) {
  Rows rows = advat::read_csv(csv.string());
  if (rows.empty()) return rows;
  const auto w = std::find(rows[0].begin(), rows[0].end(), "wall_seconds") - rows[0].begin();
  for (auto& r : rows) r.erase(r.begin() + w);
  return rows;
}

TEST(Psro, TwoIterationsWriteTheDocumentedTablesAndAMixtureEvalPlays) {
  const fs::path& out = reference();
  const Rows rows = advat::read_csv((out / "psro.csv").string());
  ASSERT_EQ(rows.size(), 3u);
  advat::testing::expect_documented_header("psro.csv", rows[0]);
  for (size_t r = 1; r < rows.size(); ++r) {
    EXPECT_EQ(rows[r][0], std::to_string(r));
    for (size_t c = 0; c < rows[r].size(); ++c)
      EXPECT_TRUE(std::isfinite(std::stod(rows[r][c]))) << rows[0][c] << " = " << rows[r][c];
  }
  // The populations grow by one per role per iteration: 1 tracker x 2 targets, then 2 x 3.
  EXPECT_EQ(rows[2][1], "2");
  EXPECT_EQ(rows[2][2], "3");
  const Rows meta = advat::read_csv((out / "meta_strategies.csv").string());
  advat::testing::expect_documented_header("meta_strategies.csv", meta[0]);
  EXPECT_EQ(meta.size(), 1u + (1 + 2) + (2 + 3));
  EXPECT_TRUE(fs::exists(out / "resolved.yaml"));
  for (const char* f : {"train/iter1/tracker/done", "train/iter2/target/done"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  // The command line's training keys reached every best response.
  for (const char* role : {"tracker", "target"}) {
    const std::string resolved = slurp(out / "train/iter2" / role / "resolved.yaml");
    EXPECT_NE(resolved.find("episodes: 2"), std::string::npos) << role << resolved;
    EXPECT_NE(resolved.find("every: 100"), std::string::npos) << role << resolved;
  }

  // The final tracker mixture is a policy block `advat eval` plays as it is.
  const fs::path dir = scratch() / "eval";
  fs::create_directories(dir);
  const Result r = run_advat(
      "eval scenarios/grid_block_nav.yaml episode.max_steps=50 "
      "\"tracker=$(cat " +
          (out / "tracker_mixture.yaml").string() + ")\" --episodes 4 --out " +
          (dir / "run").string(),
      dir);
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  const Rows eval = advat::read_csv((dir / "run" / "eval.csv").string());
  ASSERT_EQ(eval.size(), 5u);
  const auto member = std::find(eval[0].begin(), eval[0].end(), "tracker_member") - eval[0].begin();
  for (size_t e = 1; e < eval.size(); ++e) EXPECT_FALSE(eval[e][size_t(member)].empty());
}

TEST(Psro, KilledRunResumesToTheTableOfAnUninterruptedOne) {
  const fs::path& ref = reference();
  const fs::path out = scratch() / "killed", log = scratch() / "killed.log";
  // In a process group of its own, so that SIGKILL reaches its trainings too.
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    setpgid(0, 0);
    const std::string cmd =
        std::string(ADVAT_BIN) + " " + psro(out) + " >" + log.string() + " 2>&1";
    execl("/bin/sh", "sh", "-c", ("exec " + cmd).c_str(), nullptr);
    _exit(127);
  }
  setpgid(pid, pid);
  // Mid-iteration: the first iteration's tracker best response has started training.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(5);
  while (!fs::exists(out / "train/iter1/tracker/metrics.csv") &&
         std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  ASSERT_EQ(::kill(-pid, SIGKILL), 0);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << slurp(log);
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  EXPECT_FALSE(fs::exists(out / "tracker_mixture.yaml")) << "the run ended before the kill";

  const fs::path dir = scratch() / "resumed";
  fs::create_directories(dir);
  const Result r = run_advat(psro(out), dir);
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_EQ(without_wall_time(out / "psro.csv"), without_wall_time(ref / "psro.csv"));
  EXPECT_EQ(slurp(out / "meta_strategies.csv"), slurp(ref / "meta_strategies.csv"));

  // Run again: everything is done, nothing is trained or played, and the table stays byte
  // for byte (wall_seconds of finished iterations included).
  const std::string table = slurp(out / "psro.csv");
  const Result again = run_advat(psro(out), dir);
  ASSERT_EQ(again.code, 0) << again.out << again.err;
  EXPECT_EQ(again.out.find("trial iter"), std::string::npos) << again.out;
  EXPECT_EQ(again.out.find("done before, 1 jobs\ncell"), std::string::npos) << again.out;
  EXPECT_EQ(slurp(out / "psro.csv"), table);
}

TEST(Psro, WarmStartPreviousStartsABestResponseFromThePreviousOne) {
  const fs::path dir = scratch() / "warm";
  fs::create_directories(dir);
  const fs::path out = dir / "run";
  const Result r = run_advat(psro(out) + " best_response.warm_start=previous", dir);
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  // The first best responses start from the seed, the second from the first's weights.
  const std::string first = slurp(out / "train/iter1/target/train.log");
  EXPECT_EQ(first.find("learner.warm_start="), std::string::npos) << first;
  for (const char* role : {"tracker", "target"}) {
    const std::string log = slurp(out / "train/iter2" / role / "train.log");
    const std::string from = (out / "train/iter1" / role / "best.ckpt").string();
    EXPECT_NE(log.find("learner.warm_start=" + from), std::string::npos) << log;
  }
  EXPECT_EQ(advat::read_csv((out / "psro.csv").string()).size(), 3u);
}

TEST(Psro, ATrainingKeyNoBestResponseAcceptsIsOneLine) {
  const fs::path dir = scratch() / "badkey";
  fs::create_directories(dir);
  const Result r = run_advat(psro(dir / "run") + " learner.bogus=1", dir);
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find("command line 'learner.bogus=1': no run accepts it"), std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(dir / "run"));
}

TEST(Psro, BadConfigsAreOneLineErrorsAtTheirLine) {
  const fs::path dir = scratch() / "bad";
  fs::create_directories(dir);
  const std::string src = fs::absolute(".").string();
  const std::string base =
      "episodes: 3\n"
      "scenarios:\n"
      "  - {label: Block, scenario: " +
      src +
      "/scenarios/grid_block_nav.yaml}\n"
      "trackers:\n"
      "  - {label: Scratch, policy: random}\n"
      "targets:\n"
      "  - TARGET\n"
      "best_response: {tracker: " +
      src + "/configs/nav_2d.yaml, target: " + src + "/configs/TRAINS.yaml}\n";
  auto config = [&](const std::string& name, const std::string& target, const std::string& extra,
                    const std::string& trains = "advat_2d") {
    std::string text = base;
    text.replace(text.find("TARGET"), 6, target);
    text.replace(text.find("TRAINS"), 6, trains);
    const fs::path p = dir / (name + ".yaml");
    std::ofstream(p) << text << extra;
    return p;
  };
  struct Case {
    fs::path config;
    std::string line, message;
  };
  const std::vector<Case> cases = {
      {config("solver", "{label: Ram, policy: rambler}", "meta_solver: fictitious\n"),
       ":9:", "'meta_solver' must be one of nash, uniform, prd, last, got 'fictitious'"},
      {config("role", "{label: O, policy: oracle}", ""), ":7:",
       "target 'O' cannot play in Block: command line 'target.policy=oracle': policy 'oracle' "
       "cannot play the target"},
      {config("weights",
              "{label: M, policy: mixture, overrides: [\"weights=[0, 0]\", \"members=[{policy: "
              "rambler}, {policy: navigator}]\"]}",
              ""),
       ":7:", "weights sum to 0; expected a positive sum"},
      {config("warm", "{label: Ram, policy: rambler}", "best_response: {}\n"),
       ":9:", "duplicate key 'best_response'"},
      // The target's training config must train the target: nav_2d.yaml's target is scripted.
      {config("trains", "{label: Ram, policy: rambler}", "", "nav_2d"),
       ":8:", "best_response.target: trial iter1/target of "},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.config.string());
    const Result r =
        run_advat("psro " + c.config.string() + " --out " + (dir / "out").string(), dir);
    EXPECT_EQ(r.code, 2);
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_EQ(r.err.rfind("advat: error: " + c.config.string() + c.line, 0), 0u) << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir / "out")) << "nothing is written before the config is checked";
  }
}

}  // namespace

// End-to-end tests of sweeps (`advat experiment` with seeds): a sweep split over MPI ranks or
// --shard processes writes the same tables as one process, and a sweep killed with SIGKILL
// keeps every finished trial byte for byte and completes the rest when rerun.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <thread>

#include "advat/csv.h"
#include "csv_docs.h"
#include "e2e_support.h"

namespace {
namespace fs = std::filesystem;
using namespace advat::e2e;
using Rows = std::vector<std::vector<std::string>>;

const std::string kSweep = "tests/e2e/tiny_sweep.yaml";
const std::string kArgs = " --budget 100 --workers 1";
const std::vector<std::string> kTrials = {"zero_sum/seed1", "zero_sum/seed2", "PZR/seed1",
                                          "PZR/seed2"};

// Runs a shell command from the source root; returns its exit code, output in `log`.
int sh(const std::string& cmd, const fs::path& log) {
  const int status = std::system(("{ " + cmd + "; } >" + log.string() + " 2>&1").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string experiment(const fs::path& out, const std::string& extra = "") {
  return std::string(ADVAT_BIN) + " experiment " + kSweep + kArgs + " --out " + out.string() +
         extra;
}

bool wall_time(const std::string& name) {
  return name == "wall_seconds" || name.rfind("seconds_to_", 0) == 0;
}

// A result table without what may differ between two runs: wall-time columns (trials.csv,
// metrics.csv) and wall-time rows (arms.csv, paired.csv, keyed by their metric column).
Rows deterministic_part(const fs::path& csv) {
  Rows rows = advat::read_csv(csv.string());
  if (rows.empty()) return rows;
  const auto& h = rows[0];
  const auto metric = std::find(h.begin(), h.end(), "metric");
  Rows out;
  for (const auto& r : rows) {
    if (metric != h.end() && wall_time(r[size_t(metric - h.begin())])) continue;
    std::vector<std::string> kept;
    for (size_t c = 0; c < r.size(); ++c)
      if (!wall_time(h[c])) kept.push_back(r[c]);
    out.push_back(kept);
  }
  return out;
}

void expect_same_tables(const fs::path& a, const fs::path& b) {
  for (const char* f : {"table.csv", "trials.csv", "arms.csv", "paired.csv", "evaluation.csv",
                        "summary.csv", "eval.csv"}) {
    SCOPED_TRACE(f);
    const Rows ra = deterministic_part(a / f);
    ASSERT_GT(ra.size(), 1u);
    EXPECT_EQ(ra, deterministic_part(b / f));
  }
  // Each trial trained alongside another equals the same trial trained alone.
  for (const auto& t : kTrials) {
    SCOPED_TRACE(t);
    EXPECT_EQ(deterministic_part(a / t / "metrics.csv"), deterministic_part(b / t / "metrics.csv"));
  }
}

// One process, one trial at a time: the reference every split must reproduce.
fs::path reference() {
  const fs::path out = scratch() / "ref";
  if (!fs::exists(out / "table.csv")) {
    EXPECT_EQ(sh(experiment(out, " --jobs 1"), scratch() / "ref.log"), 0)
        << slurp(scratch() / "ref.log");
  }
  return out;
}

TEST(Sweep, ShardsAndMpiRanksWriteTheTablesOfOneProcess) {
  const fs::path out = scratch() / "shards", log = scratch() / "shards.log";
  // Nothing trained yet: a merge says which trials are missing.
  ASSERT_EQ(sh(experiment(out, " --merge"), log), 2);
  EXPECT_NE(slurp(log).find("4 trial(s) not trained yet"), std::string::npos) << slurp(log);
  // Two shard processes at once, each writing only its own trials' directories.
  ASSERT_EQ(sh(experiment(out, " --shard 1/2") + " & " + experiment(out, " --shard 2/2 --jobs 2") +
                   "; s2=$?; wait $!; s1=$?; exit $((s1 | s2))",
               log),
            0)
      << slurp(log);
  EXPECT_NE(slurp(log).find("--merge"), std::string::npos) << slurp(log);
  EXPECT_FALSE(fs::exists(out / "table.csv"));  // shards never write the tables
  ASSERT_EQ(sh(experiment(out, " --merge"), log), 0) << slurp(log);
  EXPECT_NE(slurp(log).find("paired differences"), std::string::npos);
  expect_same_tables(reference(), out);
  for (const char* t : {"trials.csv", "arms.csv", "curves.csv", "paired.csv", "table.csv",
                        "evaluation.csv", "evaluation_paired.csv"})
    advat::testing::expect_documented_header(t, advat::read_csv((out / t).string())[0]);
#ifdef ADVAT_TEST_MPI
  // Under mpirun every rank takes its share by itself; rank 0 waits and writes the tables.
  const fs::path mpi = scratch() / "mpi";
  ASSERT_EQ(sh("mpirun -n 2 --allow-run-as-root --oversubscribe " + experiment(mpi), log), 0)
      << slurp(log);
  EXPECT_NE(slurp(log).find("MPI: share 2 of 2, 2 of 4 trials"), std::string::npos) << slurp(log);
  expect_same_tables(reference(), mpi);
#else
  GTEST_LOG_(INFO) << "built without MPI: the mpirun half of this test did not run";
#endif
}

TEST(Sweep, ShardFlagIsChecked) {
  const fs::path log = scratch() / "bad_shard.log";
  EXPECT_EQ(sh(experiment(scratch() / "bad", " --shard 3/2"), log), 2);
  EXPECT_NE(slurp(log).find("expected K/N with 1 <= K <= N"), std::string::npos) << slurp(log);
}

std::map<fs::path, std::string> files_of(const fs::path& dir) {
  std::map<fs::path, std::string> m;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) m[e.path()] = slurp(e.path());
  return m;
}

TEST(Sweep, KilledSweepKeepsFinishedTrialsAndCompletesTheRest) {
  const fs::path out = scratch() / "killed", log = scratch() / "killed.log";
  // The sweep in a process group of its own, so that SIGKILL reaches it and its trainings.
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    setpgid(0, 0);
    const std::string cmd = experiment(out, " --jobs 1") + " >" + log.string() + " 2>&1";
    execl("/bin/sh", "sh", "-c", ("exec " + cmd).c_str(), nullptr);
    _exit(127);
  }
  setpgid(pid, pid);
  // Wait until the first trial is done and the second has started.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(5);
  while (!(fs::exists(out / kTrials[0] / "done") && fs::exists(out / kTrials[1] / "train.log")) &&
         std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  std::this_thread::sleep_for(std::chrono::milliseconds(500));  // mid-training
  ASSERT_EQ(::kill(-pid, SIGKILL), 0);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << slurp(log);
  std::this_thread::sleep_for(std::chrono::milliseconds(200));  // the group's children die

  std::vector<std::string> finished;
  std::map<std::string, std::map<fs::path, std::string>> before;
  for (const auto& t : kTrials)
    if (fs::exists(out / t / "done")) {
      finished.push_back(t);
      before[t] = files_of(out / t);
    }
  ASSERT_FALSE(finished.empty());
  ASSERT_LT(finished.size(), kTrials.size()) << "the sweep ended before the kill";
  EXPECT_FALSE(fs::exists(out / "table.csv"));

  ASSERT_EQ(sh(experiment(out, " --jobs 2"), log), 0) << slurp(log);
  for (const auto& t : finished) {
    const auto after = files_of(out / t);
    EXPECT_EQ(after.size(), before[t].size()) << t;
    for (const auto& [path, bytes] : after) {
      ASSERT_TRUE(before[t].count(path)) << path << " is new";
      EXPECT_TRUE(before[t].at(path) == bytes) << path << " changed";
    }
  }
  for (const auto& t : kTrials) EXPECT_TRUE(fs::exists(out / t / "done")) << t;
  EXPECT_EQ(advat::read_csv((out / "trials.csv").string()).size(), 5u);
  // The finished trials were not trained again.
  const std::string rerun = slurp(log);
  for (const auto& t : finished)
    EXPECT_EQ(rerun.find("trial " + t + " done"), std::string::npos) << rerun;
}

// Replaces every `from` in `text` with `to`.
std::string replace_all(std::string text, const std::string& from, const std::string& to) {
  for (size_t p = text.find(from); p != std::string::npos; p = text.find(from, p + to.size()))
    text.replace(p, from.size(), to);
  return text;
}

// Parts of an experiment trained and evaluated on their own (--only), then put together by
// `advat combine`, give the tables of the whole: an experiment too long for one
// sitting can be run in parts, on machines that share no file system.
TEST(Sweep, PartsRunWithOnlyCombineIntoTheTablesOfTheWhole) {
  const fs::path dir = scratch() / "parts", log = scratch() / "parts.log";
  fs::create_directories(dir);
  // The tiny sweep with a Maze/Ram setting in place of its target_from one, so that each arm
  // can be a part alone.
  std::string text = replace_all(slurp(kSweep), "../../", fs::absolute(".").string() + "/");
  const size_t cut = text.find("    - {map: Block, target: PZR");
  ASSERT_NE(cut, std::string::npos);
  text.replace(cut, text.find('\n', cut) + 1 - cut,
               "    - {map: Maze, target: Ram, scenario: " +
                   fs::absolute("scenarios/grid_maze_ram.yaml").string() + "}\n");
  const fs::path config = dir / "exp.yaml";
  std::ofstream(config) << text;
  auto experiment_of = [&](const fs::path& out, const std::string& extra) {
    return std::string(ADVAT_BIN) + " experiment " + config.string() + kArgs + " --jobs 2 --out " +
           out.string() + extra;
  };
  ASSERT_EQ(sh(experiment_of(dir / "whole", ""), log), 0) << slurp(log);
  ASSERT_EQ(sh(experiment_of(dir / "a", " --only zero_sum"), log), 0) << slurp(log);
  EXPECT_FALSE(fs::exists(dir / "a" / "PZR"));
  EXPECT_EQ(advat::read_csv((dir / "a" / "trials.csv").string()).size(), 3u);
  ASSERT_EQ(sh(experiment_of(dir / "b", " --only PZR"), log), 0) << slurp(log);

  const std::string combine = std::string(ADVAT_BIN) + " combine ";
  const std::string parts = " " + (dir / "a").string() + " " + (dir / "b").string();
  ASSERT_EQ(sh(combine + (dir / "combined").string() + parts, log), 0) << slurp(log);
  for (const char* f :
       {"table.csv", "trials.csv", "arms.csv", "evaluation.csv", "summary.csv", "eval.csv"}) {
    SCOPED_TRACE(f);
    const Rows whole = deterministic_part(dir / "whole" / f);
    ASSERT_GT(whole.size(), 1u);
    EXPECT_EQ(deterministic_part(dir / "combined" / f), whole);
  }
  for (const auto& t : kTrials)
    EXPECT_EQ(deterministic_part(dir / "combined" / t / "metrics.csv"),
              deterministic_part(dir / "whole" / t / "metrics.csv"))
        << t;
  // Arms of different parts are paired by seed, as in the whole.
  EXPECT_GT(advat::read_csv((dir / "whole" / "paired.csv").string()).size(), 1u);
  EXPECT_EQ(deterministic_part(dir / "combined" / "paired.csv"),
            deterministic_part(dir / "whole" / "paired.csv"));
  EXPECT_GT(fs::file_size(dir / "combined" / "evaluation.png"), 10000u);

  // Figure 4's way: the seeds of every arm trained in output directories of their own, then
  // combined, give the tables of the run with every seed.
  ASSERT_EQ(sh(experiment_of(dir / "seed1", " 'seeds=[1]'"), log), 0) << slurp(log);
  ASSERT_EQ(sh(experiment_of(dir / "seed2", " 'seeds=[2]'"), log), 0) << slurp(log);
  ASSERT_EQ(sh(combine + (dir / "by_seed").string() + " " + (dir / "seed1").string() + " " +
                   (dir / "seed2").string(),
               log),
            0)
      << slurp(log);
  for (const char* f : {"table.csv", "trials.csv", "arms.csv", "paired.csv", "curves.csv",
                        "evaluation.csv", "evaluation_paired.csv", "summary.csv", "eval.csv"}) {
    SCOPED_TRACE(f);
    const Rows whole = deterministic_part(dir / "whole" / f);
    // Arms with seeds are compared over seeds: evaluation_paired.csv has its header only.
    if (std::string(f) != "evaluation_paired.csv") ASSERT_GT(whole.size(), 1u);
    EXPECT_EQ(deterministic_part(dir / "by_seed" / f), whole);
  }
  EXPECT_EQ(sh(combine + (dir / "seed_twice").string() + " " + (dir / "seed1").string() + " " +
                   (dir / "a").string(),
               log),
            2);
  EXPECT_NE(slurp(log).find("arm zero_sum has seed 1 in both " + (dir / "seed1").string() +
                            " and " + (dir / "a").string()),
            std::string::npos)
      << slurp(log);

  EXPECT_EQ(sh(combine + (dir / "combined").string() + parts, log), 2);
  EXPECT_NE(slurp(log).find("already holds an experiment"), std::string::npos) << slurp(log);
  EXPECT_EQ(sh(combine + (dir / "twice").string() + " " + (dir / "a").string() + parts, log), 2);
  EXPECT_NE(slurp(log).find("arm zero_sum has seed 1 in both"), std::string::npos) << slurp(log);
  // A part evaluated with other episode seeds is not a part of the same experiment.
  fs::copy(dir / "b", dir / "b_other", fs::copy_options::recursive);
  auto eval = advat::read_csv((dir / "b_other" / "eval.csv").string());
  const size_t seed = size_t(std::find(eval[0].begin(), eval[0].end(), "seed") - eval[0].begin());
  ASSERT_LT(seed, eval[0].size());
  eval[1][seed] = "12345";
  {
    advat::CsvWriter w((dir / "b_other" / "eval.csv").string(), eval[0]);
    for (size_t r = 1; r < eval.size(); ++r) w.write(eval[r]);
  }
  EXPECT_EQ(sh(combine + (dir / "other").string() + " " + (dir / "a").string() + " " +
                   (dir / "b_other").string(),
               log),
            2);
  EXPECT_NE(slurp(log).find("differ in the evaluation episodes and their seeds"), std::string::npos)
      << slurp(log);

  // A part must name the run whose target a setting plays, and names are checked.
  EXPECT_EQ(sh(experiment(dir / "bad", " --only zero_sum"), log), 2);
  EXPECT_NE(slurp(log).find("setting Block/PZR plays the target of run 'PZR'; name it too"),
            std::string::npos)
      << slurp(log);
  EXPECT_EQ(sh(experiment(dir / "bad", " --only PZX"), log), 2);
  EXPECT_NE(slurp(log).find("--only: 'PZX' is not a run of the config (runs: zero_sum, PZR) "
                            "(did you mean 'PZR'?)"),
            std::string::npos)
      << slurp(log);
  EXPECT_FALSE(fs::exists(dir / "bad"));
}

// Counts the lines of `text` that contain `what`.
size_t lines_with(const std::string& text, const std::string& what) {
  std::istringstream in(text);
  size_t n = 0;
  for (std::string line; std::getline(in, line);) n += line.find(what) != std::string::npos;
  return n;
}

TEST(Sweep, RerunEvaluatesOnlyTheSettingsNotDone) {
  const fs::path ref = reference(), out = scratch() / "reeval", log = scratch() / "reeval.log";
  fs::remove_all(out);
  fs::copy(ref, out, fs::copy_options::recursive);
  // Copied, the trials are done, but every setting names other checkpoint paths: all 8
  // (2 settings x 4 trials) are played again, with the same results.
  ASSERT_EQ(sh(experiment(out, " --jobs 2"), log), 0) << slurp(log);
  EXPECT_EQ(lines_with(slurp(log), "evaluated "), 8u) << slurp(log);
  EXPECT_EQ(lines_with(slurp(log), "done before"), 0u) << slurp(log);
  EXPECT_EQ(slurp(log).find("trial "), std::string::npos) << "a done trial was trained again";
  const std::string eval = slurp(ref / "eval.csv");
  EXPECT_EQ(slurp(out / "eval.csv"), eval);

  // One setting not done: only it is played; the others are read back (an edit of one of
  // their rows shows in eval.csv).
  fs::remove(out / "settings" / "3" / "done");
  const fs::path rows = out / "settings" / "0" / "episodes.csv";
  auto csv = advat::read_csv(rows.string());
  csv[1][7] = "12345";
  {
    advat::CsvWriter w(rows.string(), csv[0]);
    for (size_t r = 1; r < csv.size(); ++r) w.write(csv[r]);
  }
  ASSERT_EQ(sh(experiment(out), log), 0) << slurp(log);
  EXPECT_EQ(lines_with(slurp(log), "done before"), 7u) << slurp(log);
  EXPECT_EQ(advat::read_csv((out / "eval.csv").string())[1][7], "12345");
  auto expected = advat::read_csv((ref / "eval.csv").string());
  expected[1][7] = "12345";
  EXPECT_EQ(advat::read_csv((out / "eval.csv").string()), expected);
}

}  // namespace

namespace {

// `advat tune` on a tiny config: a row per point, integer values, and a rerun that reads every
// finished point back instead of training it again.
TEST(Tune, TinyTuneWritesARowPerPointAndRerunsFromItsPoints) {
  const fs::path out = scratch() / "tune", log = scratch() / "tune.log";
  // Training keys on the command line reach every point after the run's own overrides
  // (validation.episodes=3); a tuned field's value still wins over one (rollout_steps).
  const std::string cmd = std::string(ADVAT_BIN) +
                          " tune tests/e2e/tiny_tune.yaml validation.episodes=2 "
                          "learner.rollout_steps=7 --budget 60 --workers 1 --out " +
                          out.string();
  ASSERT_EQ(sh(cmd, log), 0) << slurp(log);
  EXPECT_NE(slurp(log).find("NLopt ended: max_points"), std::string::npos) << slurp(log);
  const Rows rows = advat::read_csv((out / "trials.csv").string());
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[0], (std::vector<std::string>{"point", "learner.rollout_steps", "objective",
                                               "ci_lo", "ci_hi", "n", "seconds", "best"}));
  advat::testing::expect_documented_header("trials.csv", rows[0], "docs/tune.md");
  for (size_t r = 1; r < rows.size(); ++r) {
    EXPECT_EQ(rows[r][0], "p000" + std::to_string(r - 1));
    const int steps = std::stoi(rows[r][1]);
    EXPECT_EQ(rows[r][1], std::to_string(steps));  // rounded
    EXPECT_GE(steps, 5);
    EXPECT_LE(steps, 40);
    EXPECT_TRUE(fs::exists(out / "points" / rows[r][0] / "seed1" / "done"));
    const std::string resolved = slurp(out / "points" / rows[r][0] / "seed1" / "resolved.yaml");
    EXPECT_NE(resolved.find("rollout_steps: " + rows[r][1]), std::string::npos);
    EXPECT_EQ(YAML::Load(resolved)["validation"]["episodes"].as<int>(), 2);
  }
  EXPECT_EQ(rows[1][7], "1");  // the first point is the best so far
  ASSERT_EQ(sh(cmd, log), 0) << slurp(log);
  EXPECT_EQ(slurp(log).find("done in"), std::string::npos) << slurp(log);  // nothing retrained
  const Rows again = advat::read_csv((out / "trials.csv").string());
  ASSERT_EQ(again.size(), rows.size());
  for (size_t r = 0; r < rows.size(); ++r)
    for (size_t c = 0; c < rows[r].size(); ++c)
      if (rows[0][c] != "seconds") {
        EXPECT_EQ(again[r][c], rows[r][c]);
      }
}

}  // namespace

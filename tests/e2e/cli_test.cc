// End-to-end tests of the `advat` executable: every bad input gives exit code 2 and one line
// on stderr that names the problem; the happy paths write the files the docs promise.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "advat/csv.h"
#include "csv_docs.h"
#include "e2e_support.h"

namespace {
namespace fs = std::filesystem;
using namespace advat::e2e;

// Runs advat (a shell fragment of arguments) from the source root.
Result advat(const std::string& args) { return run_advat(args, scratch()); }

void write(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

// A user error: exit 2, exactly one line on stderr, containing every fragment. The notices of
// the plugins loaded before it ("advat: loaded plugin PATH (sha256 ...)", docs/plugins.md)
// come first and are not part of the error.
void expect_user_error(const Result& r, const std::vector<std::string>& fragments) {
  EXPECT_EQ(r.code, 2) << r.err;
  std::string err = r.err;
  while (err.rfind("advat: loaded plugin ", 0) == 0 && err.find('\n') != std::string::npos)
    err.erase(0, err.find('\n') + 1);
  ASSERT_FALSE(err.empty());
  EXPECT_EQ(err.find('\n'), err.size() - 1) << "more than one line:\n" << r.err;
  EXPECT_EQ(err.rfind("advat: error: ", 0), 0u) << r.err;
  for (const auto& f : fragments) EXPECT_NE(err.find(f), std::string::npos) << r.err;
}

TEST(Cli, MissingScenarioFile) {
  expect_user_error(
      advat("eval /nonexistent/s.yaml --episodes 1 --out " + (scratch() / "e0").string()),
      {"/nonexistent/s.yaml", "cannot read"});
}

TEST(Cli, UnknownKeyNamesFileLineAndSuggestion) {
  const fs::path s = scratch() / "typo.yaml";
  write(s,
        "world: {name: gridworld}\nreward:\n  name: pzr\n  zeat: 2\ntracker: {policy: oracle}\n"
        "target: {policy: navigator}\n");
  expect_user_error(advat("eval " + s.string() + " --out " + (scratch() / "e1").string()),
                    {s.string() + ":4:3", "unknown key 'zeat'", "did you mean 'zeta'"});
}

TEST(Cli, BadMixturesAreOneLineAtTheirFilePositionAndExitTwo) {
  const fs::path s = scratch() / "mixture.yaml";
  const std::string head =
      "world: {name: gridworld}\nreward: {name: pzr}\ntracker: {policy: oracle}\ntarget:\n"
      "  policy: mixture\n";
  write(s,
        head + "  weights: [1, 1]\n  members:\n    - {policy: rambler}\n    - {policy: oracle}\n");
  expect_user_error(advat("eval " + s.string() + " --out " + (scratch() / "m1").string()),
                    {s.string() + ":9:16", "target.members.1: policy 'oracle' cannot play"});
  write(s, head + "  weights: [1, 2]\n  members: [{policy: rambler}]\n");
  expect_user_error(advat("eval " + s.string() + " --out " + (scratch() / "m2").string()),
                    {s.string() + ":5:3", "weights has 2 number(s) for 1 member(s)"});
  write(s, head + "  weights: [0]\n  members: [{policy: rambler}]\n");
  expect_user_error(advat("eval " + s.string() + " --out " + (scratch() / "m3").string()),
                    {s.string() + ":5:3", "weights sum to 0"});
  write(s, head + "  weights: []\n  members: []\n");
  expect_user_error(advat("eval " + s.string() + " --out " + (scratch() / "m4").string()),
                    {s.string() + ":7:12", "non-empty list of policy blocks"});
  write(s, head + "  weights: [1]\n  member: [{policy: rambler}]\n");
  expect_user_error(advat("eval " + s.string() + " --out " + (scratch() / "m5").string()),
                    {s.string() + ":7:3", "unknown key 'member'"});
}

TEST(Cli, MalformedYaml) {
  const fs::path s = scratch() / "bad.yaml";
  write(s, "world: {name: gridworld\nreward: [\n");
  expect_user_error(advat("eval " + s.string()), {s.string() + ":", "invalid YAML"});
}

TEST(Cli, BadOverrideIsBlamedOnTheCommandLine) {
  expect_user_error(advat("eval scenarios/grid_block_nav.yaml reward.mu=abc --out " +
                          (scratch() / "e2").string()),
                    {"command line 'reward.mu=abc'", "must be a number"});
  expect_user_error(advat("eval scenarios/grid_block_nav.yaml world.map=mase"),
                    {"world.map=mase", "did you mean 'maze'"});
}

TEST(Cli, UnknownPolicySuggestsTheClosest) {
  expect_user_error(advat("eval scenarios/grid_block_nav.yaml target.policy=navigatr"),
                    {"unknown policy 'navigatr'", "did you mean 'navigator'"});
}

TEST(Cli, PluginErrors) {
  expect_user_error(advat("--plugin /nonexistent/p.so list"), {"/nonexistent/p.so", "not found"});
  expect_user_error(advat(std::string("--plugin ") + NO_ENTRY_PLUGIN + " list"),
                    {"not an advat plugin"});
  expect_user_error(advat(std::string("--plugin ") + WRONG_API_PLUGIN + " list"),
                    {"plugin API", "rebuild"});
}

TEST(Cli, PluginPolicyPlaysThroughTheFlag) {
  Result r = advat(std::string("--plugin ") + SAMPLE_PLUGIN +
                   " eval scenarios/grid_block_nav.yaml target.policy=sample_scripted "
                   "--episodes 2 --out " +
                   (scratch() / "plugin").string());
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("sample_scripted"), std::string::npos) << r.out;
}

TEST(Cli, MissingCheckpointIsAClearError) {
  const fs::path out = scratch() / "no_ckpt";
  expect_user_error(advat("eval scenarios/grid_block_nav.yaml tracker.checkpoint=/no/such.ckpt "
                          "--out " +
                          out.string()),
                    {"/no/such.ckpt", "no such checkpoint", "tracker"});
  EXPECT_FALSE(fs::exists(out)) << "a failed eval must not write into its output directory";
}

TEST(Cli, EvalWritesCsvResolvedConfigAndTable) {
  const fs::path out = scratch() / "eval";
  Result r =
      advat("eval scenarios/grid_block_nav.yaml --episodes 5 --seed 3 --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("oracle"), std::string::npos);
  EXPECT_NE(r.out.find("AR"), std::string::npos);
  auto eval = advat::read_csv((out / "eval.csv").string());
  ASSERT_EQ(eval.size(), 6u);
  advat::testing::expect_documented_header("eval.csv", eval[0]);
  auto summary = advat::read_csv((out / "summary.csv").string());
  ASSERT_EQ(summary.size(), 2u);
  advat::testing::expect_documented_header("summary.csv", summary[0]);
  EXPECT_EQ(summary[1][5], "5");
  // The resolved scenario reproduces the run: same seed, same eval.csv.
  const fs::path again = scratch() / "eval_again";
  ASSERT_EQ(advat("eval " + (out / "resolved.yaml").string() + " --episodes 5 --seed 3 --out " +
                  again.string())
                .code,
            0);
  auto eval2 = advat::read_csv((again / "eval.csv").string());
  for (size_t i = 1; i < eval.size(); ++i)
    EXPECT_EQ(std::vector<std::string>(eval[i].begin() + 5, eval[i].end()),
              std::vector<std::string>(eval2[i].begin() + 5, eval2[i].end()));
}

TEST(Cli, EvalJobsDoNotChangeTheResults) {
  const std::string scenarios =
      "eval scenarios/grid_block_nav.yaml scenarios/grid_maze_ram.yaml "
      "scenarios/grid_block_ram.yaml --episodes 4 --out ";
  const fs::path one = scratch() / "jobs1", three = scratch() / "jobs3";
  ASSERT_EQ(advat(scenarios + one.string()).code, 0);
  const Result r = advat(scenarios + three.string() + " --jobs 3");
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* f : {"eval.csv", "summary.csv"}) {
    SCOPED_TRACE(f);
    EXPECT_EQ(slurp(one / f), slurp(three / f));
  }
  EXPECT_EQ(advat::read_csv((three / "eval.csv").string()).size(), 13u);
  EXPECT_TRUE(fs::exists(three / "settings" / "2" / "done"));
}

TEST(Cli, OracleTracksAndRandomDoesNot) {
  auto summary_ar = [](const fs::path& dir) {
    return std::stod(advat::read_csv((dir / "summary.csv").string())[1][6]);
  };
  ASSERT_EQ(advat("eval scenarios/grid_block_nav.yaml --episodes 10 --out " +
                  (scratch() / "oracle").string())
                .code,
            0);
  ASSERT_EQ(advat("eval scenarios/grid_block_nav.yaml tracker.policy=random --episodes 10 --out " +
                  (scratch() / "random").string())
                .code,
            0);
  EXPECT_GT(summary_ar(scratch() / "oracle"), 200);
  EXPECT_LT(summary_ar(scratch() / "random"), 50);
}

TEST(Cli, OracleKeepsTheTargetIn3d) {
  const fs::path out = scratch() / "ode";
  ASSERT_EQ(advat("eval scenarios/ode_dr_room.yaml --episodes 2 episode.max_steps=200 --out " +
                  out.string())
                .code,
            0);
  const auto summary = advat::read_csv((out / "summary.csv").string());
  EXPECT_GT(std::stod(summary[1][6]), 100) << "AR of the 3D standoff oracle vs Nav";
}

TEST(Cli, TraceWritesOneRowPerStep) {
  const fs::path out = scratch() / "trace";
  Result r = advat("trace scenarios/grid_maze_ram.yaml --seed 2 --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  auto rows = advat::read_csv((out / "steps.csv").string());
  ASSERT_GE(rows.size(), 2u);
  advat::testing::expect_documented_header("steps.csv", rows[0]);
  EXPECT_EQ(rows[1][0], "0");
  // The last row ends the episode one way or the other.
  EXPECT_TRUE(rows.back()[13] == "1" || rows.back()[14] == "1");
  EXPECT_EQ(slurp(out / "map.png").substr(1, 3), "PNG") << "the episode's picture";
}

TEST(Cli, TraceReplaysAnEvalEpisode) {
  // Episode 3 of `eval --seed 5`, found in eval.csv, is what `trace --seed 5 --episode 3`
  // plays, step for step (same length and return).
  const fs::path ev = scratch() / "replay_eval", tr = scratch() / "replay_trace";
  ASSERT_EQ(advat("eval scenarios/grid_block_nav.yaml tracker.policy=random --episodes 4 --seed 5 "
                  "--out " +
                  ev.string())
                .code,
            0);
  ASSERT_EQ(advat("trace scenarios/grid_block_nav.yaml tracker.policy=random --seed 5 --episode 3 "
                  "--out " +
                  tr.string())
                .code,
            0);
  const auto episodes = advat::read_csv((ev / "eval.csv").string());
  ASSERT_EQ(episodes.size(), 5u);
  ASSERT_EQ(episodes[0][7], "ar");
  ASSERT_EQ(episodes[0][8], "el");
  const auto steps = advat::read_csv((tr / "steps.csv").string());
  EXPECT_EQ(std::to_string(steps.size() - 1), episodes[4][8]);
  double ar = 0;
  for (size_t i = 1; i < steps.size(); ++i) ar += std::stod(steps[i][10]);
  EXPECT_NEAR(ar, std::stod(episodes[4][7]), 1e-9);
  // A different episode is a different game (random tracker: lengths differ).
  std::set<std::string> lengths;
  for (size_t i = 1; i < episodes.size(); ++i) lengths.insert(episodes[i][8]);
  EXPECT_GT(lengths.size(), 1u);
}

TEST(Cli, RenderWritesAPng) {
  const fs::path png = scratch() / "map.png";
  ASSERT_EQ(advat("render scenarios/grid_block_nav.yaml --out " + png.string()).code, 0);
  const std::string bytes = slurp(png);
  ASSERT_GT(bytes.size(), 100u);
  EXPECT_EQ(bytes.substr(1, 3), "PNG");
}

TEST(Cli, TrainRefusesToOverwriteARunAndExperimentChecksSettings) {
  const fs::path out = scratch() / "train";
  fs::create_directories(out);
  write(out / "last.ckpt", "x");
  expect_user_error(advat("train configs/quick_2d.yaml --out " + out.string()),
                    {"already holds a training run", "--resume", "--overwrite"});
  expect_user_error(advat("experiment configs/paper_2d.yaml evaluate.episodes=0 --out " +
                          (scratch() / "exp").string()),
                    {"evaluate.episodes=0", "must be an integer in [1, 1000000]"});
}

// One word switches a whole experiment to the reference code's profile: every run's training,
// validation and test scenarios and every evaluation setting resolve under it.
TEST(Cli, ExperimentProfileReachesEveryRunAndSetting) {
  const fs::path dir = scratch() / "profile_exp";
  fs::create_directories(dir);
  const std::string quick = fs::absolute("configs/quick_2d.yaml").string();
  write(dir / "exp.yaml",
        "seeds: 2\nruns:\n  A: {config: " + quick +
            ", overrides: [validation.episodes=1, validation.every=2, test.episodes=1]}\n"
            "evaluate:\n  episodes: 1\n  settings:\n"
            "    - {map: Block, target: Ram, scenario: " +
            fs::absolute("scenarios/grid_block_ram.yaml").string() + "}\n");
  const fs::path out = dir / "out";
  Result r = advat("experiment " + (dir / "exp.yaml").string() +
                   " profile=code --budget 2 --workers 1 --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* seed : {"seed1", "seed2"}) {
    const std::string run = slurp(out / "A" / seed / "resolved.yaml");
    size_t n = 0;
    for (size_t p = run.find("profile: code"); p != std::string::npos;
         p = run.find("profile: code", p + 1))
      ++n;
    EXPECT_EQ(n, 2u) << "training and validation scenarios:\n" << run;
    EXPECT_EQ(run.find("profile: paper"), std::string::npos) << run;
    EXPECT_NE(run.find("lost_steps: 11"), std::string::npos) << run;
    const std::string ev = slurp(out / ("resolved-Block_Ram_A_" + std::string(seed) + ".yaml"));
    EXPECT_NE(ev.find("profile: code"), std::string::npos) << seed << ":\n" << ev;
    EXPECT_NE(ev.find("sequence_prob: 0.5"), std::string::npos) << ev;
  }
  expect_user_error(advat("experiment " + (dir / "exp.yaml").string() + " profile=cod --out " +
                          (dir / "bad").string()),
                    {"profile=cod", "'profile' must be one of", "did you mean 'code'?"});
}

// Training keys on the experiment's command line reach every run, after its own overrides;
// the experiment's own keys (seeds, evaluate) still change the experiment config.
TEST(Cli, ExperimentTrainingOverridesReachEveryTrial) {
  const fs::path out = scratch() / "ablation";
  Result r = advat(
      "experiment configs/ablation_2d.yaml --budget 4 --workers 1 --jobs 2 seeds=1 "
      "evaluate.episodes=1 validation.every=2 validation.episodes=2 test.episodes=1 "
      "episode.max_steps=20 --out " +
      out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* run : {"naive", "TAM", "PZR", "PZR+TAM"}) {
    SCOPED_TRACE(run);
    const YAML::Node y = YAML::LoadFile((out / run / "seed1" / "resolved.yaml").string());
    EXPECT_EQ(y["validation"]["every"].as<int>(), 2);
    EXPECT_EQ(y["validation"]["episodes"].as<int>(), 2);
    EXPECT_EQ(y["test"]["episodes"].as<int>(), 1);
    EXPECT_EQ(y["scenario"]["episode"]["max_steps"].as<int>(), 20);
    EXPECT_EQ(y["learner"]["global_updates"].as<int>(), 4);  // --budget
    // The run's own overrides stay: naive and TAM are zero-sum.
    const bool zero_sum = std::string(run) == "naive" || std::string(run) == "TAM";
    EXPECT_EQ(y["scenario"]["reward"]["name"].as<std::string>(), zero_sum ? "zero_sum" : "pzr");
    EXPECT_FALSE(fs::exists(out / run / "seed2"));  // seeds=1 went to the experiment config
  }
  expect_user_error(advat("experiment configs/ablation_2d.yaml learner.bogus=1 --out " +
                          (scratch() / "ablation_bad").string()),
                    {"command line 'learner.bogus=1': no run accepts it", "naive:", "bogus"});
  EXPECT_FALSE(fs::exists(scratch() / "ablation_bad" / "naive"));
}

TEST(Cli, Short3dAdvatTrainingRunsEndToEnd) {
  const fs::path out = scratch() / "train3d";
  Result r = advat(
      "train configs/advat_3d.yaml --budget 4 --workers 2 episode.max_steps=40 "
      "validation.episodes=1 validation.every=2 --out " +
      out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  auto metrics = advat::read_csv((out / "metrics.csv").string());
  ASSERT_EQ(metrics.size(), 3u);  // validations at updates 2 and 4
  advat::testing::expect_documented_header("metrics.csv", metrics[0]);
  EXPECT_EQ(metrics[2][0], "4");
  EXPECT_TRUE(fs::exists(out / "best.ckpt"));
  // The trained 3D tracker plays from its checkpoint.
  Result e = advat(
      "eval scenarios/ode_snow_village_nav.yaml --episodes 1 episode.max_steps=30 "
      "tracker.checkpoint=" +
      (out / "best.ckpt").string() + " --out " + (scratch() / "eval3d").string());
  EXPECT_EQ(e.code, 0) << e.err;
}

// A training stopped early keeps a resumable run: last.ckpt at the stop, and --resume
// finishes the budget. (The stop comes from a deadline or a signal, not from timing: the
// budget is far beyond what the limit allows.)
void expect_clean_stop(const Result& r, int code, const std::string& reason, const fs::path& run) {
  EXPECT_EQ(r.code, code) << r.err;
  EXPECT_NE(r.err.find("training stopped (" + reason + ") at global update"), std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("advat train --resume " + run.string()), std::string::npos) << r.err;
  EXPECT_TRUE(fs::exists(run / "last.ckpt"));
  EXPECT_FALSE(fs::exists(run / "test")) << "a stopped run is not tested";
  const std::string at = "at global update ";
  const size_t p = r.err.find(at);
  ASSERT_NE(p, std::string::npos) << r.err;
  const long long stopped = std::stoll(r.err.substr(p + at.size()));
  // Continue for 30 more updates; then a run stopped past a smaller budget, which still
  // ends with a validation and best.ckpt.
  for (long long budget : {stopped + 30, stopped}) {
    Result resumed = advat("train --resume " + run.string() + " learner.global_updates=" +
                           std::to_string(budget) + " test.episodes=1");
    ASSERT_EQ(resumed.code, 0) << resumed.err;
    EXPECT_TRUE(fs::exists(run / "best.ckpt"));
    const auto metrics = advat::read_csv((run / "metrics.csv").string());
    ASSERT_GE(metrics.size(), 2u);
    EXPECT_EQ(metrics.back()[0], std::to_string(std::max(budget, stopped + 30)));
  }
}

TEST(Cli, TimeLimitStopsTrainingCleanly) {
  const fs::path run = scratch() / "time_limit";
  expect_clean_stop(advat("train configs/quick_2d.yaml learner.global_updates=100000000 "
                          "--time-limit 0.02 --out " +
                          run.string()),
                    4, "time limit", run);
}

TEST(Cli, RunsRecordTheirBuildAndAResumeByAnotherSaysSo) {
  const Result version = advat("--version");
  ASSERT_EQ(version.code, 0) << version.err;
  const std::string tag = "(commit ";
  const size_t at = version.out.find(tag);
  ASSERT_NE(at, std::string::npos) << version.out;
  const std::string commit =
      version.out.substr(at + tag.size(), version.out.find(',', at) - at - tag.size());
  ASSERT_FALSE(commit.empty());

  const fs::path run = scratch() / "build_record";
  const std::string train =
      "train configs/quick_2d.yaml learner.global_updates=100000000 "
      "--time-limit 0.02 --out " +
      run.string();
  ASSERT_EQ(advat(train + " --overwrite").code, 4);
  const fs::path resolved = run / "resolved.yaml";
  YAML::Node r = YAML::LoadFile(resolved.string());
  EXPECT_EQ(r["build"]["commit"].as<std::string>(), commit);
  EXPECT_FALSE(r["build"]["isa"].as<std::string>().empty());
  EXPECT_FALSE(r["build"]["version"].as<std::string>().empty());

  // The same build resumes silently; another one is named.
  const std::string resume = "train --resume " + run.string() + " --time-limit 0.02";
  Result same = advat(resume);
  EXPECT_EQ(same.code, 4) << same.err;
  EXPECT_EQ(same.err.find("warning"), std::string::npos) << same.err;
  r["build"]["commit"] = "0123456789ab";
  {
    std::ofstream f(resolved);
    f << r;
  }
  Result other = advat(resume);
  EXPECT_EQ(other.code, 4) << other.err;
  EXPECT_NE(other.err.find("trained so far by advat commit 0123456789ab"), std::string::npos)
      << other.err;
  EXPECT_NE(other.err.find("this is commit " + commit), std::string::npos) << other.err;
  EXPECT_EQ(YAML::LoadFile(resolved.string())["build"]["commit"].as<std::string>(), commit);
}

TEST(Cli, InterruptStopsTrainingCleanly) {
  const fs::path run = scratch() / "interrupted";
  expect_clean_stop(advat("train configs/quick_2d.yaml learner.global_updates=100000000 --out " +
                          run.string() + " & pid=$!; sleep 2; kill -INT $pid; wait $pid"),
                    130, "interrupted", run);
}

// A learner registered from a shared library (tests/e2e/bandit_learner.cc), not compiled into
// advat, goes through everything the built-in one does: train with a test phase, eval of
// its checkpoint with only tracker.checkpoint=, and an experiment.
TEST(Cli, LearnerPluginTrainsEvaluatesAndRunsInAnExperiment) {
  const fs::path dir = scratch() / "bandit";
  fs::create_directories(dir);
  const std::string block_nav = fs::absolute("scenarios/grid_block_nav.yaml").string();
  const std::string maze_ram = fs::absolute("scenarios/grid_maze_ram.yaml").string();
  write(dir / "train.yaml",
        "scenario: " + block_nav +
            "\nlearner: {name: bandit, workers: 1, global_updates: 30, explore: 0.5}\n"
            "validation: {scenario: " +
            block_nav + ", episodes: 2, every: 10}\ntest: {scenarios: [" + block_nav + ", " +
            maze_ram + "], episodes: 2}\n");
  const std::string plugin = std::string(" --plugin ") + BANDIT_PLUGIN;
  const fs::path run = dir / "run";
  Result t = advat("train " + (dir / "train.yaml").string() + " tracker.policy=bandit --out " +
                   run.string() + plugin);  // --plugin after the subcommand
  ASSERT_EQ(t.code, 0) << t.err;
  // A core option the learner does not implement is refused, not ignored.
  expect_user_error(advat("train " + (dir / "train.yaml").string() +
                          " tracker.policy=bandit 'learner.opponent_pool={size: 2}' --out " +
                          (dir / "pool").string() + plugin),
                    {"learner 'bandit' does not support learner.opponent_pool"});
  const auto metrics = advat::read_csv((run / "metrics.csv").string());
  ASSERT_EQ(metrics.size(), 4u);  // validations at 10, 20, 30
  advat::testing::expect_documented_header("metrics.csv", metrics[0]);
  EXPECT_EQ(metrics[3][0], "30");
  const auto test = advat::read_csv((run / "test" / "summary.csv").string());
  ASSERT_EQ(test.size(), 3u) << "one row per test scenario";
  EXPECT_EQ(test[1][3], "run") << "the trained tracker is labelled with the run's name";

  const std::string ckpt = (run / "best.ckpt").string();
  Result e =
      advat("--plugin " + std::string(BANDIT_PLUGIN) + " eval " + block_nav +
            " tracker.checkpoint=" + ckpt + " --episodes 2 --out " + (dir / "eval").string());
  ASSERT_EQ(e.code, 0) << e.err;
  EXPECT_EQ(advat::read_csv((dir / "eval" / "eval.csv").string())[1][3], "bandit");
  expect_user_error(advat("eval " + block_nav + " tracker.checkpoint=" + ckpt + " --out " +
                          (dir / "eval2").string()),
                    {"tracker.checkpoint=", "no registered policy reads this file", "--plugin"});

  write(dir / "experiment.yaml",
        "runs:\n  Bandit: {config: train.yaml, overrides: [tracker.policy=bandit]}\n"
        "  Greedy: {config: train.yaml, overrides: [tracker.policy=bandit, learner.explore=0]}\n"
        "evaluate:\n  episodes: 2\n  settings:\n    - {map: Block, target: Nav, scenario: " +
            block_nav + "}\n");
#ifdef ADVAT_HAVE_FFMPEG
  const std::string videos = " evaluate.videos=1";  // episode 0 and 1 of each tracker: 4 videos
#else
  const std::string videos;
#endif
  Result x = advat("experiment " + (dir / "experiment.yaml").string() + videos + " --out " +
                   (dir / "exp").string() + plugin);
  ASSERT_EQ(x.code, 0) << x.err;
#ifdef ADVAT_HAVE_FFMPEG
  // Replayed with the out-of-tree learner's policy, each the episode of eval.csv (checked by
  // the writer: it fails otherwise).
  const auto videos_csv = advat::read_csv((dir / "exp" / "videos.csv").string());
  ASSERT_EQ(videos_csv.size(), 5u) << x.out;
  for (size_t i = 1; i < videos_csv.size(); ++i)
    EXPECT_TRUE(fs::is_regular_file(dir / "exp" / videos_csv[i].back())) << videos_csv[i].back();
#endif
  const auto table = advat::read_csv((dir / "exp" / "table.csv").string());
  ASSERT_EQ(table.size(), 2u);
  advat::testing::expect_documented_header("table.csv", table[0]);
  EXPECT_EQ(table[0][2], "ar_mean_Bandit");
  // One trial per arm: evaluation.csv's interval is over that trial's episodes.
  const auto ev = advat::read_csv((dir / "exp" / "evaluation.csv").string());
  ASSERT_EQ(ev.size(), 5u);  // header, then ar and el of each arm
  advat::testing::expect_documented_header("evaluation.csv", ev[0]);
  EXPECT_EQ((std::vector<std::string>(ev[1].begin(), ev[1].begin() + 5)),
            (std::vector<std::string>{"Block", "Nav", "Bandit", "ar", "2"}));
  EXPECT_EQ(ev[1][8], "episodes");
  EXPECT_EQ(ev[1][5], table[1][2]) << "the mean of the same episodes as table.csv's";
  EXPECT_LE(std::stod(ev[1][6]), std::stod(ev[1][5]));
  EXPECT_GE(std::stod(ev[1][7]), std::stod(ev[1][5]));
  EXPECT_EQ(ev[2][3], "el");
  EXPECT_EQ(ev[3][2], "Greedy");
  // One trial per arm has no paired seeds: the summary says so once instead of printing
  // a difference with an interval of nan for each of auc, best and final; the setting's AR
  // is compared over the same episodes instead.
  EXPECT_NE(x.out.find("not tested: 3 differences with fewer than 2 paired seeds"),
            std::string::npos)
      << x.out;
  EXPECT_EQ(x.out.find("[+nan"), std::string::npos) << x.out;
  EXPECT_NE(x.out.find("Bandit - Greedy  Block/Nav: "), std::string::npos) << x.out;
  const fs::path paired = dir / "exp" / "evaluation_paired.csv";
  const auto pe = advat::read_csv(paired.string());
  ASSERT_EQ(pe.size(), 3u);  // header, then ar and el of the one pair in the one setting
  advat::testing::expect_documented_header("evaluation_paired.csv", pe[0]);
  EXPECT_EQ((std::vector<std::string>(pe[1].begin(), pe[1].begin() + 6)),
            (std::vector<std::string>{"Block", "Nav", "Bandit", "Greedy", "ar", "2"}));
  // The mean of the per-episode differences is the difference of the two arms' means.
  EXPECT_NEAR(std::stod(pe[1][6]), std::stod(ev[1][5]) - std::stod(ev[3][5]), 1e-9);
  EXPECT_LE(std::stod(pe[1][7]), std::stod(pe[1][6]));
  EXPECT_GE(std::stod(pe[1][8]), std::stod(pe[1][6]));
  EXPECT_EQ(pe[2][4], "el");

  // `advat paired` remakes the file from the directory's CSV files alone, to the byte.
  const std::string written = slurp(paired);
  fs::remove(paired);
  Result pr = advat("paired " + (dir / "exp").string());
  ASSERT_EQ(pr.code, 0) << pr.err;
  EXPECT_EQ(slurp(paired), written);
  // Episodes that are not the same in both arms cannot be paired: said, not guessed.
  auto eval_rows = advat::read_csv((dir / "exp" / "eval.csv").string());
  const size_t episode =
      size_t(std::find(eval_rows[0].begin(), eval_rows[0].end(), "episode") - eval_rows[0].begin());
  ASSERT_LT(episode, eval_rows[0].size());
  eval_rows.back()[episode] = "7";
  {
    advat::CsvWriter w((dir / "exp" / "eval.csv").string(), eval_rows[0]);
    for (size_t r = 1; r < eval_rows.size(); ++r) w.write(eval_rows[r]);
  }
  expect_user_error(advat("paired " + (dir / "exp").string()),
                    {"eval.csv", "Block_Nav_Greedy", "other episodes", "Bandit"});
  expect_user_error(advat("paired " + (dir / "nowhere").string()),
                    {"nowhere/trials.csv", "no such file"});
}

// The command line's own errors follow the project's rule: one line, exit 2, the option and
// its accepted range in plain numbers.
TEST(Cli, CommandLineErrorsAreOneLineAndExitTwo) {
  const std::string s = "scenarios/grid_block_nav.yaml";
  expect_user_error(advat("eval " + s + " --episodes 0"), {"--episodes", "at least 1", "0"});
  expect_user_error(advat("eval " + s + " --episodes x"), {"--episodes", "x"});
  expect_user_error(advat("eval " + s + " --seed -1"), {"--seed", "-1", "0"});
  expect_user_error(advat("eval " + s + " --bogus"), {"--bogus"});
  expect_user_error(advat("frobnicate"), {"frobnicate"});
  expect_user_error(advat(""), {"subcommand"});
  expect_user_error(advat("train configs/quick_2d.yaml --workers 0"), {"--workers", "at least 1"});
  expect_user_error(advat("train configs/quick_2d.yaml --time-limit -3"), {"--time-limit", "-3"});
  EXPECT_EQ(advat("eval --help").code, 0);
}

TEST(Cli, OverrideOfABlockTheConfigLacksSaysSo) {
  const fs::path cfg = scratch() / "no_test.yaml";
  write(cfg, "scenario: " + fs::absolute("scenarios/grid_block_advat.yaml").string() +
                 "\nlearner: {name: a3c}\nvalidation: {scenario: " +
                 fs::absolute("scenarios/grid_block_nav.yaml").string() + "}\n");
  expect_user_error(advat("train " + cfg.string() + " test.episodes=1 --out " +
                          (scratch() / "no_test_run").string()),
                    {"test.episodes=1", "no 'test' block"});
}

}  // namespace

// Every kind of lab config (experiment, crossplay, exploit, tune, network spec) is read as
// strictly as a scenario: an unknown key (with "did you mean"), a key written twice (YAML
// would keep one silently), a wrong type, a value out of range and a missing required block
// are each refused before anything runs, as one line naming file:line:column, exit code 2.
#include <gtest/gtest.h>

#include <string>

#include "e2e_support.h"

namespace advat::e2e {
namespace {

// Runs `advat COMMAND FILE ARGS` on a config holding `yaml` and returns its one-line error
// (without "advat: error: "); fails the test unless the program refused it so.
std::string refusal(const std::string& command, const std::string& file, const std::string& yaml,
                    const std::string& args = "") {
  const fs::path dir = scratch() / "refusal";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / file) << yaml;
  const Result r = run_advat(
      command + " " + (dir / file).string() + " --out " + (dir / "out").string() + " " + args, dir);
  EXPECT_EQ(r.code, 2) << r.out << r.err;
  EXPECT_EQ(r.out, "");
  const std::string prefix = "advat: error: " + (dir / file).string() + ":";
  EXPECT_EQ(r.err.rfind(prefix, 0), 0u) << r.err;
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "not one line: " << r.err;
  const std::string e = r.err.substr(0, r.err.size() - 1);
  EXPECT_FALSE(fs::exists(dir / "out" / "trials.csv"));
  return e.substr(e.find(file) + file.size() + 1);
}

// A config of `kind` whose `line` (1-based) is replaced by `replacement` ("" drops it).
std::string with_line(const std::string& yaml, int line, const std::string& replacement) {
  std::string out;
  int n = 1;
  for (size_t b = 0; b < yaml.size(); ++n) {
    const size_t e = yaml.find('\n', b);
    const std::string text = yaml.substr(b, e - b);
    if (n != line)
      out += text + "\n";
    else if (!replacement.empty())
      out += replacement + "\n";
    b = e + 1;
  }
  return out;
}

const std::string kScenario = fs::absolute("scenarios/grid_block_nav.yaml").string();
const std::string kTraining = fs::absolute("configs/quick_2d.yaml").string();

const std::string kExperiment =
    "description: refusals\n"  // 1
    "runs:\n"                  // 2
    "  a: " +
    kTraining +
    "\n"               // 3
    "evaluate:\n"      // 4
    "  episodes: 5\n"  // 5
    "  settings:\n"    // 6
    "    - {map: Block, target: Nav, scenario: " +
    kScenario +
    "}\n"          // 7
    "seeds: 1\n";  // 8

TEST(ConfigRefusals, Experiment) {
  auto exp = [](int line, const std::string& text) {
    return refusal("experiment", "exp.yaml", with_line(kExperiment, line, text));
  };
  EXPECT_EQ(exp(8, "seed: 1"),
            "8:1: unknown key 'seed' in an experiment config (did you mean 'seeds'?); known "
            "keys: description, profile, runs, evaluate, seeds, grid, statistics");
  EXPECT_EQ(exp(1, "seeds: 2"), "8:1: duplicate key 'seeds' in an experiment config");
  EXPECT_EQ(exp(3, "  a: " + kTraining + "\n  a: " + kTraining), "4:3: duplicate key 'a' in runs");
  EXPECT_EQ(exp(7, "    - {map: Block, target: Nav, map: Maze, scenario: " + kScenario + "}"),
            "7:33: duplicate key 'map' in evaluate.settings[0]");
  EXPECT_EQ(exp(5, "  episodes: many"),
            "5:13: evaluate key 'episodes' must be an integer, got 'many'");
  EXPECT_EQ(exp(5, "  episodes: 0"),
            "5:13: evaluate key 'episodes' must be an integer in [1, 1000000], got 0");
  EXPECT_EQ(refusal("experiment", "exp.yaml", with_line(with_line(kExperiment, 3, ""), 2, "")),
            "1:1: 'runs' must map run names to training configs");
  // No settings: at all (it ended in yaml-cpp's "invalid node; first invalid key").
  EXPECT_EQ(refusal("experiment", "exp.yaml", with_line(with_line(kExperiment, 7, ""), 6, "")),
            "5:3: evaluate.settings must be a list of {map, target, scenario}");
  EXPECT_EQ(refusal("experiment", "exp.yaml", kExperiment.substr(0, kExperiment.find("evaluate:"))),
            "1:1: an experiment config needs an evaluate: block (episodes, seed, settings)");
}

// A training config with no learner: block (config_fuzz found it ending in yaml-cpp's
// "invalid node; first invalid key" instead of this line).
TEST(ConfigRefusals, TrainingWithoutALearner) {
  EXPECT_EQ(refusal("train", "train.yaml", "scenario: " + kScenario + "\n"),
            "1:1: learner.name is required (registered learners: a2c, a3c)");
}

const std::string kCrossplay =
    "description: refusals\n"  // 1
    "episodes: 5\n"            // 2
    "scenarios:\n"             // 3
    "  - {label: Block, scenario: " +
    kScenario +
    "}\n"                                     // 4
    "trackers:\n"                             // 5
    "  - {label: Oracle, policy: oracle}\n"   // 6
    "targets:\n"                              // 7
    "  - {label: Nav, policy: navigator}\n";  // 8

TEST(ConfigRefusals, Crossplay) {
  auto cp = [](int line, const std::string& text) {
    return refusal("crossplay", "cp.yaml", with_line(kCrossplay, line, text));
  };
  EXPECT_EQ(cp(2, "episode: 5"),
            "2:1: unknown key 'episode' in crossplay config (did you mean 'episodes'?); known "
            "keys: episodes, seed, description, trackers, targets, scenarios");
  EXPECT_EQ(cp(1, "episodes: 7"), "2:1: duplicate key 'episodes' in crossplay config");
  EXPECT_EQ(cp(6, "  - {label: Oracle, policy: oracle, label: Ram}"),
            "6:37: duplicate key 'label' in trackers[0]");
  EXPECT_EQ(cp(2, "episodes: [5]"),
            "2:11: crossplay config key 'episodes' must be an integer, got a list");
  EXPECT_EQ(cp(2, "episodes: 0"),
            "2:11: crossplay config key 'episodes' must be an integer in [1, 1000000], got 0");
  EXPECT_EQ(cp(8, "  - {label: Nav, policy: navigator, overrides: [{a: 1}]}"),
            "8:49: targets[0].overrides[0] must be a key=value string, got a map");
  EXPECT_EQ(refusal("crossplay", "cp.yaml", kCrossplay.substr(0, kCrossplay.find("targets:"))),
            "1:1: 'targets' must be a non-empty list of {label, policy, checkpoint}");
}

const std::string kExploit =
    "description: refusals\n"  // 1
    "train: " +
    kTraining +
    "\n"             // 2
    "seeds: 1\n"     // 3
    "episodes: 5\n"  // 4
    "scenarios:\n"   // 5
    "  - {label: Block, scenario: " +
    kScenario +
    "}\n"                                    // 6
    "trackers:\n"                            // 7
    "  - {label: Oracle, policy: oracle}\n"  // 8
    "targets:\n"                             // 9
    "  - {label: Nav, policy: navigator}\n"  // 10
    "exploited: [Oracle]\n";                 // 11

TEST(ConfigRefusals, Exploit) {
  auto ex = [](int line, const std::string& text) {
    return refusal("exploit", "ex.yaml", with_line(kExploit, line, text));
  };
  EXPECT_EQ(ex(11, "exploted: [Oracle]"),
            "11:1: unknown key 'exploted' in exploit config (did you mean 'exploited'?); known "
            "keys: episodes, seed, description, exploit, train, trackers, targets, scenarios, "
            "exploited, overrides, seeds, statistics");
  EXPECT_EQ(ex(1, "train: x.yaml"), "2:1: duplicate key 'train' in exploit config");
  EXPECT_EQ(ex(1, "exploit: both"),
            "1:10: exploit config key 'exploit' must be one of tracker, target, got 'both'");
  EXPECT_EQ(ex(4, "episodes: 2000000"),
            "4:11: exploit config key 'episodes' must be an integer in [1, 1000000], got "
            "2000000");
  EXPECT_EQ(ex(2, ""), "1:1: train is required: the training config of the best responses");
  EXPECT_EQ(ex(3, ""),
            "1:1: seeds is required: best responses per frozen agent (seeds: 3 or seeds: [1, 2])");
}

const std::string kTune =
    "description: refusals\n"  // 1
    "run:\n"                   // 2
    "  config: " +
    kTraining +
    "\n"                                                           // 3
    "fields:\n"                                                    // 4
    "  learner.rollout_steps: {min: 5, max: 40, integer: true}\n"  // 5
    "points: 3\n";                                                 // 6

TEST(ConfigRefusals, Tune) {
  auto tu = [](int line, const std::string& text) {
    return refusal("tune", "tune.yaml", with_line(kTune, line, text));
  };
  EXPECT_EQ(tu(6, "point: 3"),
            "6:1: unknown key 'point' in tune config (did you mean 'points'?); known keys: "
            "description, objective, maximize, algorithm, points, minutes, seed, bootstrap, run, "
            "seeds, fields");
  EXPECT_EQ(tu(3, "  confg: " + kTraining),
            "3:3: unknown key 'confg' in run (did you mean 'config'?); known keys: config, "
            "overrides");
  EXPECT_EQ(tu(1, "points: 4"), "6:1: duplicate key 'points' in tune config");
  EXPECT_EQ(tu(5,
               "  learner.rollout_steps: {min: 5, max: 40}\n  learner.rollout_steps: {min: 1, "
               "max: 2}"),
            "6:3: duplicate key 'learner.rollout_steps' in fields");
  EXPECT_EQ(tu(6, "points: lots"), "6:9: tune config key 'points' must be an integer, got 'lots'");
  EXPECT_EQ(tu(6, "points: 0"),
            "6:9: tune config key 'points' must be an integer in [1, 100000], got 0");
  EXPECT_EQ(tu(5, "  learner.rollout_steps: {min: 50, max: 40}"),
            "5:26: field learner.rollout_steps: min 50 must be below max 40");
  EXPECT_EQ(refusal("tune", "tune.yaml", with_line(with_line(kTune, 3, ""), 2, "")),
            "1:1: 'run' must name a training config (run: x.yaml or run: {config, overrides})");
  EXPECT_EQ(refusal("tune", "tune.yaml", kTune.substr(0, kTune.find("fields:"))),
            "1:1: 'fields' must map override keys to {min, max, start, log, integer}");
}

TEST(ConfigRefusals, NetworkSpec) {
  // A network spec is read when the training builds its learner, before any update.
  const fs::path dir = scratch() / "net";
  fs::create_directories(dir);
  std::ofstream(dir / "net.yaml") << "encoder: [relu, {fc: 8}]\nlstm: 8\nlstm: 16\n";
  const Result r =
      run_advat("train " + kTraining + " tracker.network=" + (dir / "net.yaml").string() +
                    " --budget 1 --workers 1 --out " + (dir / "out").string(),
                dir);
  EXPECT_EQ(r.code, 2) << r.out << r.err;
  EXPECT_EQ(r.err, "advat: error: " + (dir / "net.yaml").string() +
                       ":3:1: duplicate key 'lstm' in network spec\n");
}

}  // namespace
}  // namespace advat::e2e

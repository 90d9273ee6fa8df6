// The checks `advat exploit`, `advat tune` and `advat psro` make before they train
// (check_exploit_config, check_tune_config, check_psro_config; config_fuzz feeds them too):
// the shipped configs pass, a malformed one is refused naming what and where, and nothing is
// written either way. Run from the source root (advat_test), so configs/ resolves.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <sstream>
#include <string>

#include "advat/error.h"
#include "advat/lab/exploit.h"
#include "advat/lab/psro.h"
#include "advat/lab/tune_search.h"
#include "advat/learner.h"

namespace advat::lab {
namespace {
namespace fs = std::filesystem;

// A private folder for a malformed config; its out/ must never appear.
class ConfigCheck : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("advat_config_check_test_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Writes `yaml` as dir/NAME, `@` replaced by the source root (absolute paths: the file is
  // not next to the shipped configs).
  std::string write(const std::string& name, std::string yaml) const {
    const std::string root = fs::current_path().string();
    for (size_t at = yaml.find('@'); at != std::string::npos; at = yaml.find('@', at + root.size()))
      yaml.replace(at, 1, root);
    const fs::path p = dir_ / name;
    std::ofstream(p) << yaml;
    return p.string();
  }
  std::string out() const { return (dir_ / "out").string(); }

  // What `check` throws ("" when it passes); fails the test if it wrote out().
  std::string refusal(const std::function<void(std::ostream&)>& check) const {
    std::ostringstream log;
    std::string message;
    try {
      check(log);
    } catch (const Error& e) {
      message = e.what();
    }
    EXPECT_FALSE(fs::exists(out())) << "a check created " << out();
    return message;
  }

  // A tiny A3C tracker in dir: checkpoint_fuzz's seed after its selector byte.
  std::string tiny_tracker() const {
    std::ifstream in("tests/fuzz/corpus/checkpoint/tiny_tracker", std::ios::binary);
    const std::string seed((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_GT(seed.size(), 1u);
    const fs::path ckpt = dir_ / "tiny.ckpt";
    std::ofstream(ckpt, std::ios::binary) << seed.substr(1);
    return ckpt.string();
  }

  template <class Options>
  Options options(const std::string& config, const std::vector<std::string>& overrides = {}) const {
    Options o;
    o.config = config;
    o.overrides = overrides;
    o.out = out();
    return o;
  }

  fs::path dir_;
};

TEST_F(ConfigCheck, TheShippedExploitConfigPassesWithItsCheckpointsThere) {
  // The tiny tracker stands in for the paper_2d run's trackers, scripted targets for its
  // AD-VAT target. (A frozen tracker must be a checkpoint: the training scenario's tracker
  // block has a3c's `network:` key, which a scripted policy refuses.)
  const auto o = options<ExploitOptions>(
      "configs/exploit_paper_2d.yaml",
      {"trackers=[{label: Tiny, checkpoint: " + tiny_tracker() + "}]",
       "targets=[{label: Ram, policy: rambler}, {label: Nav, policy: navigator}]"});
  EXPECT_EQ(refusal([&](std::ostream& log) { check_exploit_config(o, log); }), "");
}

TEST_F(ConfigCheck, TheShippedExploitConfigPassesExploitingTheTargets) {
  // Scripted frozen targets against best-response trackers trained as nav_2d trains its
  // tracker: the overrides of config_fuzz's seed corpus/config/3_exploit_paper_2d.yaml.
  auto o = options<ExploitOptions>(
      "configs/exploit_paper_2d.yaml",
      {"train=nav_2d.yaml", "overrides=[]", "trackers=[{label: Scratch, policy: random}]",
       "targets=[{label: Ram, policy: rambler}, {label: Nav, policy: navigator}]"});
  o.target = true;
  EXPECT_EQ(refusal([&](std::ostream& log) { check_exploit_config(o, log); }), "");
}

TEST_F(ConfigCheck, TheShippedExploitConfigWithoutItsRunIsRefusedForTheCheckpoint) {
  // Every frozen agent is loaded before anything trains: the paper_2d run is not there.
  const std::string e = refusal([&](std::ostream& log) {
    check_exploit_config(options<ExploitOptions>("configs/exploit_paper_2d.yaml"), log);
  });
  EXPECT_NE(e.find("runs/paper_2d/"), std::string::npos) << e;
  EXPECT_NE(e.find("best.ckpt"), std::string::npos) << e;
}

TEST_F(ConfigCheck, AnExploitedLabelThatIsNoTrackerIsRefusedWithItsLine) {
  const std::string config = write("ex.yaml",
                                   "exploit: tracker\n"
                                   "train: @/configs/advat_2d.yaml\n"
                                   "seeds: 2\n"
                                   "scenarios:\n"
                                   "  - {label: Block, scenario: @/scenarios/grid_block_nav.yaml}\n"
                                   "trackers:\n"
                                   "  - {label: Scratch, policy: random}\n"
                                   "targets:\n"
                                   "  - {label: Ram, policy: rambler}\n"
                                   "exploited: [Scratch, Nobody]\n");
  EXPECT_EQ(refusal([&](std::ostream& log) {
              check_exploit_config(options<ExploitOptions>(config), log);
            }),
            config + ":10:12: exploited[1]: 'Nobody' is not one of the trackers: Scratch");
}

TEST_F(ConfigCheck, AnExploitWhoseTrainingHasNothingLeftToTrainIsRefused) {
  // nav_2d trains only its tracker: with the trackers frozen, nothing would learn.
  tiny_tracker();  // next to the config, as its entry names it
  const std::string config = write("ex.yaml",
                                   "train: @/configs/nav_2d.yaml\n"
                                   "seeds: 1\n"
                                   "scenarios:\n"
                                   "  - {label: Block, scenario: @/scenarios/grid_block_nav.yaml}\n"
                                   "trackers:\n"
                                   "  - {label: Tiny, checkpoint: tiny.ckpt}\n"
                                   "targets:\n"
                                   "  - {label: Ram, policy: rambler}\n");
  const std::string root = fs::current_path().string();
  EXPECT_EQ(refusal([&](std::ostream& log) {
              check_exploit_config(options<ExploitOptions>(config), log);
            }),
            "trial Tiny/seed1 of " + root + "/configs/nav_2d.yaml: " + root +
                "/scenarios/grid_block_train_nav.yaml: nothing to train: neither the tracker "
                "('a3c') nor the target ('navigator') is an a3c agent without a checkpoint");
}

TEST_F(ConfigCheck, TheShippedTuneConfigPasses) {
  EXPECT_EQ(refusal([&](std::ostream& log) {
              // A training key on the command line is checked against the run's config.
              check_tune_config(
                  options<TuneSearchOptions>("configs/tune_pzr_2d.yaml", {"validation.episodes=5"}),
                  log);
            }),
            "");
}

TEST_F(ConfigCheck, ATuneFieldWithMinAboveMaxIsRefusedWithItsLine) {
  const std::string config = write("tune.yaml",
                                   "run: @/configs/advat_2d.yaml\n"
                                   "fields:\n"
                                   "  reward.mu: {min: 0.1, max: 10, log: true}\n"
                                   "  target.entropy: {min: 1, max: 0.01}\n");
  EXPECT_EQ(refusal([&](std::ostream& log) {
              check_tune_config(options<TuneSearchOptions>(config), log);
            }),
            config + ":4:19: field target.entropy: min 1 must be below max 0.01");
}

TEST_F(ConfigCheck, ATuneTrainingKeyNoRunAcceptsIsRefused) {
  const std::string e = refusal([&](std::ostream& log) {
    check_tune_config(
        options<TuneSearchOptions>("configs/tune_pzr_2d.yaml", {"validation.epsiodes=5"}), log);
  });
  EXPECT_EQ(e.rfind("command line 'validation.epsiodes=5': no run accepts it", 0), 0u) << e;
}

// Issue 26 item 4: the shipped configs train every best response at the paper's budget,
// 150K global updates, unless --budget says otherwise: the budget each training resolves
// to, as psro and exploit would start it (no --budget: pool.budget 0).
TEST_F(ConfigCheck, TheShippedBestResponsesTrainAtThePapersBudget) {
  std::ostringstream log;
  const PerRole<Trial> psro =
      psro_first_best_response_trials(options<PsroOptions>("configs/psro_2d.yaml"), log);
  for (Role r : kRoles) {
    EXPECT_EQ(load_train_config(psro[r].config, psro[r].overrides).global_updates, 150000)
        << "psro_2d's " << role_name(r) << " best response (" << psro[r].config << ")";
  }
  // The tiny tracker stands in for the paper_2d run's trackers (as above); the best
  // responses' training config and overrides are the shipped ones.
  const std::vector<Trial> exploit = exploit_best_response_trials(
      options<ExploitOptions>(
          "configs/exploit_paper_2d.yaml",
          {"trackers=[{label: Tiny, checkpoint: " + tiny_tracker() + "}]",
           "targets=[{label: Ram, policy: rambler}, {label: Nav, policy: navigator}]"}),
      log);
  ASSERT_EQ(exploit.size(), 3u) << "3 seeds against the one tracker";
  for (const Trial& t : exploit)
    EXPECT_EQ(load_train_config(t.config, t.overrides).global_updates, 150000) << t.name;
  EXPECT_FALSE(fs::exists(out()));
}

TEST_F(ConfigCheck, TheShippedPsroConfigPasses) {
  EXPECT_EQ(refusal([&](std::ostream& log) {
              check_psro_config(options<PsroOptions>("configs/psro_2d.yaml"), log);
            }),
            "");
}

TEST_F(ConfigCheck, APsroConfigWithoutATargetBestResponseIsRefusedWithItsLine) {
  const std::string config = write("psro.yaml",
                                   "scenarios:\n"
                                   "  - {label: Block, scenario: @/scenarios/grid_block_nav.yaml}\n"
                                   "trackers:\n"
                                   "  - {label: Scratch, policy: random}\n"
                                   "targets:\n"
                                   "  - {label: Ram, policy: rambler}\n"
                                   "best_response:\n"
                                   "  tracker: @/configs/nav_2d.yaml\n");
  EXPECT_EQ(
      refusal([&](std::ostream& log) { check_psro_config(options<PsroOptions>(config), log); }),
      config +
          ":8:3: best_response.target is required: the training config of the target best "
          "responses (relative to this file)");
}

}  // namespace
}  // namespace advat::lab

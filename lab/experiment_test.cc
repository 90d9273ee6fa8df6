// Experiment configs that would train the wrong thing are refused before anything trains,
// naming the file and line.
#include "advat/lab/experiment.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "advat/error.h"

namespace advat::lab {
namespace {
namespace fs = std::filesystem;

std::string refusal(const std::string& yaml) {
  const fs::path dir =
      fs::temp_directory_path() / ("advat_experiment_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path config = dir / "exp.yaml";
  std::ofstream(config) << yaml;
  ExperimentOptions o;
  o.config = config.string();
  o.out = (dir / "out").string();
  std::ostringstream log;
  std::string message;
  try {
    run_experiment(o, log);
  } catch (const Error& e) {
    message = e.what();
  }
  fs::remove_all(dir);
  return message;
}

TEST(ExperimentConfig, ARunListedTwiceIsRefused) {
  const std::string e = refusal("runs:\n  a: t.yaml\n  a: t.yaml\nevaluate: {settings: []}\n");
  EXPECT_NE(e.find("exp.yaml:3:3: duplicate key 'a' in runs"), std::string::npos) << e;
}

TEST(ExperimentConfig, AMissingEvaluateBlockIsNamedWithItsFile) {
  const std::string e = refusal("runs:\n  a: t.yaml\n");
  EXPECT_NE(e.find("exp.yaml:"), std::string::npos) << e;
  EXPECT_NE(e.find("needs an evaluate: block"), std::string::npos) << e;
}

}  // namespace
}  // namespace advat::lab

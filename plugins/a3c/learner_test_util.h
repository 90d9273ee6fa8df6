// Helpers of the a3c and a2c learner tests: scratch directories, config files, a training
// run into a directory and its metrics without the wall clock.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "advat/config.h"
#include "advat/csv.h"
#include "advat/learner.h"
#include "advat/registry.h"

namespace advat::learner_test {

namespace fs = std::filesystem;

// An empty scratch directory, its name unique to this process (ctest runs tests side by
// side).
inline fs::path temp_dir(const std::string& name) {
  fs::path d =
      fs::temp_directory_path() / ("advat_learner_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

inline void write(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

// Trains the config (with key=value overrides) into out, by the learner it names.
inline void train_into(const std::string& config, const fs::path& out, bool resume = false,
                       std::vector<std::string> overrides = {}) {
  TrainRun run = load_train_config(config, overrides);
  run.out_dir = out.string();
  run.resume = resume;
  fs::create_directories(out);
  Registry::global().learners.get(run.learner_name).make(run.learner)->train(run);
}

// metrics.csv without the wall-clock column.
inline std::vector<std::vector<std::string>> metrics_without_time(const fs::path& dir) {
  auto rows = read_csv((dir / "metrics.csv").string());
  for (auto& r : rows) r.erase(r.begin() + 2);
  return rows;
}

}  // namespace advat::learner_test

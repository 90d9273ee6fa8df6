// Helpers of the a3c and a2c learner tests: scratch directories, config files, a training
// run into a directory, its metrics (without the wall clock, or one column) and its pool.
#pragma once

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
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

// The value of column `name` in every data row of metrics.csv; a file without data rows is a
// failure, so that the loops over the values of a test cannot pass on nothing.
inline std::vector<double> metrics_column(const fs::path& dir, const std::string& name) {
  const auto rows = read_csv((dir / "metrics.csv").string());
  std::vector<double> v;
  EXPECT_GE(rows.size(), 2u) << (dir / "metrics.csv") << " has no rows";
  if (rows.size() < 2) return v;
  const auto it = std::find(rows[0].begin(), rows[0].end(), name);
  EXPECT_NE(it, rows[0].end()) << "no column " << name;
  if (it == rows[0].end()) return v;
  for (size_t r = 1; r < rows.size(); ++r) v.push_back(std::stod(rows[r][it - rows[0].begin()]));
  return v;
}

// The override that turns learner.opponent_pool on.
inline std::string pool_override(int size, int every, double latest_share) {
  return fmt::format("learner.opponent_pool={{size: {}, every: {}, latest_share: {}}}", size, every,
                     latest_share);
}

// The file names in RUN/pool/, sorted.
inline std::vector<std::string> pool_files(const fs::path& run) {
  std::vector<std::string> out;
  for (const auto& f : fs::directory_iterator(run / "pool")) out.push_back(f.path().filename());
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace advat::learner_test

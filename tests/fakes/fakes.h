// Test-only registry entries, so the scenario, evaluation and plugin-loading tests depend on
// no in-tree plugin: a one-dimensional "line" world in a 2D and a 3D flavour, a reward shape
// with per-family defaults, and scripted policies with role restrictions.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace advat::testing {

// World "fake_line" (family grid2d) and "fake_line3d" (physics3d): both agents on cells
// 0..size-1 of a line; actions 0 left, 1 right, 2 stay.
inline constexpr const char* kFakeWorld = "fake_line";
inline constexpr const char* kFakeWorld3d = "fake_line3d";
// Reward "fake_pzr": params A, zeta, mu (in [0, 1e9]); adapt_defaults sets zeta=2 in 2D and
// zeta=5 in 3D. Tracker reward is A - zeta * rho / 100.
inline constexpr const char* kFakeReward = "fake_pzr";
// Policy "fake_still" (both roles, param action: int in [0, 2], default 2) and
// "fake_oracle" (tracker only, param gain default 1.0, 3.0 in 3D), "fake_other" (both roles,
// param speed default 7, 9 when it plays the target).
inline constexpr const char* kFakeStill = "fake_still";
inline constexpr const char* kFakeOracle = "fake_oracle";
inline constexpr const char* kFakeOther = "fake_other";

// A minimal valid scenario over the fakes.
std::string fake_scenario_text();

// A fresh directory per test (removed afterwards) for scenario files and their plugins.
class TempDirTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("advat_config_test_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return (dir_ / name).string();
  }
  std::filesystem::path dir_;
};

}  // namespace advat::testing

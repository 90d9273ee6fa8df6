// What every end-to-end test of the `advat` executable needs: a scratch directory of its own
// (removed when the test program ends), reading a file whole, and running advat with its exit
// code, stdout and stderr captured. ADVAT_BIN is the built program (tests/e2e/CMakeLists.txt).
#pragma once

#include <errno.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace advat::e2e {
namespace fs = std::filesystem;

struct Result {
  int code = -1;
  std::string out, err;
};

// One directory per test program and process, so test programs run in parallel by ctest
// never share files.
inline const fs::path& scratch() {
  static const fs::path d = [] {
    fs::path p = fs::temp_directory_path() / (std::string("advat_") +
                                              program_invocation_short_name + "_" +
                                              std::to_string(::getpid()));
    fs::remove_all(p);
    fs::create_directories(p);
    return p;
  }();
  return d;
}

class ScratchCleanup : public ::testing::Environment {
 public:
  void TearDown() override { fs::remove_all(scratch()); }
};
inline const auto* const kScratchCleanup =
    ::testing::AddGlobalTestEnvironment(new ScratchCleanup);

inline std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Runs advat with `args` (a shell fragment) from the working directory, its output captured
// in files in `dir`. A group, so that a fragment's background job is captured too.
inline Result run_advat(const std::string& args, const fs::path& dir) {
  const fs::path out = dir / "stdout.txt", err = dir / "stderr.txt";
  const std::string cmd =
      "{ " + std::string(ADVAT_BIN) + " " + args + "; } >" + out.string() + " 2>" + err.string();
  const int status = std::system(cmd.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out), slurp(err)};
}

}  // namespace advat::e2e

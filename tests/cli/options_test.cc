// Every numeric option of every subcommand, found by walking the app that main() parses with
// (so a new option is covered without touching this test), refuses an out-of-range and a
// non-numeric value with one line on stderr, exit code 2, naming the option.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "commands.h"

namespace {
namespace fs = std::filesystem;

struct Outcome {
  int code = -1;
  std::string err;
};

Outcome run(const std::string& args) {
  const fs::path err = fs::temp_directory_path() / ("advat_options_" + std::to_string(::getpid()));
  const std::string cmd = std::string(ADVAT_BIN) + " " + args + " >/dev/null 2>" + err.string();
  const int status = std::system(cmd.c_str());
  std::ifstream f(err);
  std::stringstream ss;
  ss << f.rdbuf();
  fs::remove(err);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, ss.str()};
}

bool numeric(const CLI::Option& o) {
  const std::string t = o.get_type_name();
  for (const char* kind : {"INT", "FLOAT", "NUMBER", "POSITIVE", "NONNEGATIVE", " in ["})
    if (t.find(kind) != std::string::npos) return true;
  return false;
}

TEST(CliOptions, EveryNumericOptionRefusesBadValuesInOneLine) {
  const advat::cli::Program p = advat::cli::make_program();
  int checked = 0;
  for (const CLI::App* sub : p.app->get_subcommands({})) {
    for (const CLI::Option* o : sub->get_options()) {
      if (o->get_positional() || o->get_type_size() == 0 || !numeric(*o)) continue;
      const std::string name = o->get_name();
      for (const char* bad : {"-1", "abc"}) {
        const std::string args = sub->get_name() + " " + name + "=" + bad;
        SCOPED_TRACE(args);
        const Outcome r = run(args);
        EXPECT_EQ(r.code, 2);
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
        EXPECT_LT(r.err.size(), 200u) << r.err;
        EXPECT_EQ(r.err.rfind("advat: error: " + name + ": must be", 0), 0u) << r.err;
      }
      ++checked;
    }
  }
  // eval, trace, render, train, experiment, tune, exploit, nash, crossplay, population.
  EXPECT_GE(checked, 30);
}

TEST(CliOptions, EverySubcommandIsRegisteredOnce) {
  const advat::cli::Program p = advat::cli::make_program();
  std::vector<std::string> names;
  for (const CLI::App* sub : p.app->get_subcommands({})) names.push_back(sub->get_name());
  for (const char* want : {"list", "eval", "trace", "render", "train", "experiment", "paired",
                           "combine", "tune", "exploit", "psro", "nash", "crossplay", "population"})
    EXPECT_EQ(std::count(names.begin(), names.end(), want), 1) << want;
  EXPECT_EQ(p.commands.size(), names.size());
}

}  // namespace

// `advat tune`: an NLopt search over training-config fields (lab/tune_search.h).
#include <CLI/CLI.hpp>
#include <iostream>

#include "advat/lab/tune_search.h"
#include "commands.h"

namespace advat::cli {

Command add_tune_command(CLI::App& app, Context& c) {
  struct State {
    std::vector<std::string> words;
    int jobs = 1, workers = 0;
    int64_t budget = 0;
    std::string out = "runs/tune";
  };
  auto s = std::make_shared<State>();
  auto* tu = app.add_subcommand(
      "tune", "search training-config fields with NLopt; each point trains a few seeds");
  tu->add_option("CONFIG", s->words, "tune config, then key.path=value overrides")->required();
  tu->add_option("--out,-o", s->out, "tune directory (trials.csv, points/)");
  add_integer(tu, "--workers", s->workers, "worker threads of every trial", 1);
  add_integer(tu, "--jobs,-j", s->jobs, "trials of a point trained at once", 1);
  add_integer(tu, "--budget", s->budget, "global updates of every trial (short version)", 1);
  add_time_limit(tu, c.time_limit_minutes,
                 "stop cleanly after this many minutes (checkpoint kept, resumable; exit code 4)");
  return {tu,
          [s, &c] {
            auto [config, overrides] = config_then_overrides(s->words, "tune");
            lab::run_tune(
                {config, overrides, s->out, pool_options(s->jobs, s->workers, s->budget, c)},
                std::cout);
            return 0;
          },
          true};
}

}  // namespace advat::cli

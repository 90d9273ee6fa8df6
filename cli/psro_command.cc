// `advat psro`: PSRO with deep-RL best responses (lab/psro.h).
#include <CLI/CLI.hpp>
#include <iostream>

#include "advat/lab/psro.h"
#include "commands.h"

namespace advat::cli {

Command add_psro_command(CLI::App& app, Context& c) {
  struct State {
    std::vector<std::string> words;
    int jobs = 1, workers = 0, iterations = 0;
    int64_t budget = 0;
    lab::PsroOptions o;
  };
  auto s = std::make_shared<State>();
  auto* x = app.add_subcommand(
      "psro",
      "PSRO: grow tracker and target populations by best responses to each other's meta-Nash "
      "mixture; NashConv per iteration");
  x->add_option("CONFIG", s->words, "psro config, then key.path=value overrides")->required();
  x->add_option("--out,-o", s->o.out,
                "output directory (resumable: finished cells and best responses are kept)");
  add_integer(x, "--iterations", s->iterations, "PSRO iterations (the config's iterations)", 1);
  add_integer(x, "--jobs,-j", s->jobs, "best responses trained at once, and cells played at once",
              1);
  add_integer(x, "--workers", s->workers, "worker threads of every best-response training", 1);
  add_integer(x, "--budget", s->budget, "global updates of every best response", 1);
  add_time_limit(x, c.time_limit_minutes,
                 "stop cleanly after this many minutes (rerun the same command to continue)");
  return {x,
          [s, &c] {
            lab::PsroOptions o = s->o;
            auto [config, overrides] = config_then_overrides(s->words, "psro");
            o.config = config, o.overrides = overrides;
            o.iterations = s->iterations;
            o.pool = pool_options(s->jobs, s->workers, s->budget, c);
            o.draw_plots = draw_exported_plots;
            lab::run_psro(o, std::cout);
            return 0;
          },
          true};
}

}  // namespace advat::cli

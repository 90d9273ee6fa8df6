// `advat train`: one training run, then its test phase (lab/train.h).
#include <CLI/CLI.hpp>
#include <iostream>

#include "advat/lab/train.h"
#include "commands.h"

namespace advat::cli {

Command add_train_command(CLI::App& app, Context& c) {
  struct State {
    std::vector<std::string> words;
    lab::TrainOptions o;
  };
  auto s = std::make_shared<State>();
  auto* tn = app.add_subcommand("train", "train the learning agents of a training config");
  tn->add_option("CONFIG", s->words, "training config, then key.path=value overrides");
  tn->add_option("--out,-o", s->o.out, "run directory");
  tn->add_option("--resume", s->o.resume, "continue the run in this directory")->type_name("DIR");
  tn->add_flag("--overwrite", s->o.overwrite,
               "start afresh even if --out already holds a run (its files are replaced)");
  add_integer(tn, "--workers", s->o.workers, "worker threads (overrides learner.workers)", 1);
  add_integer(tn, "--budget", s->o.budget,
              "global updates (overrides learner.global_updates), for a short run", 1);
  add_time_limit(tn, c.time_limit_minutes,
                 "stop cleanly after this many minutes (checkpoint kept, resumable; exit code 4)");
  return {tn,
          [s, &c] {
            lab::TrainOptions o = s->o;
            for (const auto& w : s->words)
              if (w.find('=') != std::string::npos)
                o.overrides.push_back(w);
              else if (o.config.empty())
                o.config = w;
              else
                o.more_configs = true;
            o.plugins = c.plugins;
            lab::train(o, std::cout, std::cerr);
            return 0;
          },
          true};
}

}  // namespace advat::cli

// `advat experiment`: several trainings, then every tracker evaluated in every setting
// (lab/experiment.h).
#include <CLI/CLI.hpp>
#include <iostream>

#include "advat/lab/experiment.h"
#include "advat/lab/mpi.h"
#include "commands.h"

namespace advat::cli {

Command add_experiment_command(CLI::App& app, Context& c) {
  struct State {
    std::vector<std::string> words;
    int jobs = 1, workers = 0;
    int64_t budget = 0;
    lab::ExperimentOptions o;
  };
  auto s = std::make_shared<State>();
  auto* ex = app.add_subcommand(
      "experiment", "train several configs, then evaluate every tracker in every setting");
  ex->add_option("CONFIG", s->words, "experiment config, then key.path=value overrides")
      ->required();
  ex->add_option("--out,-o", s->o.out, "experiment directory (one subdirectory per run)");
  add_integer(ex, "--workers", s->workers, "worker threads of every run", 1);
  add_integer(ex, "--budget", s->budget, "global updates of every run (short version)", 1);
  add_time_limit(ex, c.time_limit_minutes,
                 "stop cleanly after this many minutes (checkpoint kept, resumable; exit code 4)");
  add_integer(ex, "--jobs,-j", s->jobs, "trials trained at once, each with --workers threads", 1);
  ex->add_option("--shard", s->o.shard,
                 "train only share K of N of the trials (1 <= K <= N); Slurm job arrays and "
                 "mpirun pick their share by themselves")
      ->type_name("K/N");
  ex->add_flag("--merge", s->o.merge,
               "train nothing: evaluate the finished trials and write the tables (after shards)");
  ex->add_option("--only", s->o.only,
                 "train and evaluate only these runs of the config, as the whole experiment "
                 "would: a part of it, for a machine of its own (put the parts together with "
                 "advat combine)")
      ->delimiter(',')
      ->type_name("RUN[,RUN...]");
  return {ex,
          [s, &c] {
            auto [config, overrides] = config_then_overrides(s->words, "experiment");
            lab::ExperimentOptions o = s->o;
            o.config = config, o.overrides = overrides;
            o.pool = pool_options(s->jobs, s->workers, s->budget, c);
            o.join_ranks = lab::join_mpi_ranks;
            o.draw_plots = draw_sweep_plots;
            lab::run_experiment(o, std::cout);
            return 0;
          },
          true};
}

}  // namespace advat::cli

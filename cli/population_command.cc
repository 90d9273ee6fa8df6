// `advat population`: one AD-VAT run's snapshots against each other (lab/population_report.h).
#include <CLI/CLI.hpp>
#include <iostream>

#include "advat/lab/population_report.h"
#include "commands.h"

namespace advat::cli {

Command add_population_command(CLI::App& app, Context&) {
  auto o = std::make_shared<lab::PopulationOptions>();
  auto* c = app.add_subcommand(
      "population",
      "one AD-VAT run's snapshots against each other: snapshot x snapshot payoffs, the "
      "meta-Nash of the first k snapshots as k grows, and a test of cycling");
  c->add_option("RUN", o->run_dir,
                "training run directory with snapshots/ (learner.snapshot_every)")
      ->required();
  c->add_option("overrides", o->overrides,
                "key.path=value overrides of the scenario the snapshots meet in "
                "(e.g. episode.max_steps=300)");
  c->add_option("--out,-o", o->out, "output directory (default RUN/population; resumable)");
  add_integer(c, "--episodes", o->episodes, "episodes per (tracker, target) cell", 2)
      ->capture_default_str();
  c->add_option("--scenario", o->scenario,
                "scenario file the snapshots meet in (default: the run's training scenario)");
  add_integer(c, "--jobs,-j", o->jobs, "cells played in parallel", 1)->capture_default_str();
  add_integer(c, "--every", o->every, "use every M-th snapshot (the first, then every M-th)", 1)
      ->capture_default_str();
  add_integer(c, "--seed", o->seed, "episode i of every cell plays derive_seed(seed, i)", 0)
      ->capture_default_str();
  add_positive(c, "--z", o->z,
               "cycling threshold: a pair cycles when the paired difference is below -z se")
      ->capture_default_str();
  return {c, [o] {
            lab::PopulationOptions run = *o;
            run.draw_plots = draw_exported_plots;
            lab::run_population(run, std::cout);
            return 0;
          }};
}

}  // namespace advat::cli

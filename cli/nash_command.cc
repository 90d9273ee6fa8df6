// `advat nash`: the Nash equilibria of a payoff table, certified (lab/nash_report.h).
#include <CLI/CLI.hpp>
#include <iostream>

#include "advat/lab/nash_report.h"
#include "commands.h"

namespace advat::cli {

Command add_nash_command(CLI::App& app, Context&) {
  auto o = std::make_shared<lab::NashOptions>();
  auto* c = app.add_subcommand("nash", "Nash equilibria of a trackers x targets payoff table");
  c->add_option("payoff", o->payoff, "payoff table (payoff.csv, summary.csv)")->required();
  c->add_option("--out,-o", o->out, "output directory (nash.csv, value.csv)");
  c->add_option("--metric", o->metric, "the tracker's payoff: column <metric>_mean (default ar)");
  c->add_option("--game", o->game, "zero-sum (default) or general-sum")
      ->check(CLI::IsMember({"zero-sum", "general-sum"}));
  c->add_option("--target-metric", o->target_metric,
                "general-sum: the target's payoff, column <name>_mean (default target_return)");
  c->add_option("--where", o->where, "keep only rows with COLUMN=VALUE (repeatable)")
      ->type_name("COLUMN=VALUE");
  add_integer(c, "--bootstrap", o->bootstrap, "resamples of the episodes (needs --episodes-csv)", 1)
      ->type_name("B");
  c->add_option("--episodes-csv", o->episodes_csv,
                "per-episode results of the same cells (crossplay.csv, eval.csv)")
      ->type_name("FILE");
  add_integer(c, "--seed", o->seed, "seed of the general-sum starts and the bootstrap", 0);
  // Exit 1 when an equilibrium is not certified (or none was found).
  return {c, [o] { return lab::run_nash(*o, std::cout) ? 0 : 1; }};
}

}  // namespace advat::cli

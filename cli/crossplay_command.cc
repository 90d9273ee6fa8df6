// `advat crossplay`: every tracker against every target in every scenario (lab/crossplay.h).
#include <CLI/CLI.hpp>
#include <iostream>

#include "advat/lab/crossplay.h"
#include "commands.h"

namespace advat::cli {

Command add_crossplay_command(CLI::App& app, Context&) {
  struct State {
    std::vector<std::string> words;
    lab::CrossplayOptions o;
  };
  auto s = std::make_shared<State>();
  auto* cp = app.add_subcommand(
      "crossplay", "every tracker against every target in every scenario: payoff.csv for nash");
  cp->add_option("CONFIG", s->words, "crossplay config, then key.path=value overrides")->required();
  cp->add_option("--out,-o", s->o.out, "output directory (resumable: cells already done are kept)");
  add_integer(cp, "--jobs,-j", s->o.jobs, "cells played in parallel", 1);
  return {cp, [s] {
            lab::CrossplayOptions o = s->o;
            auto [config, overrides] = config_then_overrides(s->words, "crossplay");
            o.config = config, o.overrides = overrides;
            lab::run_crossplay(o, std::cout);
            return 0;
          }};
}

}  // namespace advat::cli

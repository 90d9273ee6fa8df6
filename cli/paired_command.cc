// `advat paired DIR`: evaluation_paired.csv of an experiment directory (lab/paired.h).
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <iostream>

#include "advat/lab/paired.h"
#include "commands.h"

namespace advat::cli {

Command add_paired_command(CLI::App& app, Context&) {
  auto dir = std::make_shared<std::string>();
  auto* c = app.add_subcommand(
      "paired", "compare an experiment's arms on the same test episodes (evaluation_paired.csv)");
  c->add_option("DIR", *dir, "experiment directory, also one put together by advat combine")
      ->required();
  return {c, [dir] {
            fmt::print("\nresults: {}\n", lab::write_paired(*dir, std::cout));
            return 0;
          }};
}

}  // namespace advat::cli

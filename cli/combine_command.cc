// `advat combine OUT PART...`: the parts of one experiment (each `advat experiment ...
// --only RUN`) put together as the whole (lab/combine.h).
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <filesystem>

#include "advat/lab/combine.h"
#include "commands.h"

namespace advat::cli {

Command add_combine_command(CLI::App& app, Context&) {
  struct State {
    std::string out;
    std::vector<std::string> parts;
  };
  auto s = std::make_shared<State>();
  auto* c = app.add_subcommand(
      "combine",
      "put the parts of one experiment (advat experiment ... --only RUN) together as "
      "one experiment directory with its tables and plots");
  c->add_option("OUT", s->out, "new directory for the combined experiment")->required();
  c->add_option("PART", s->parts,
                "experiment directories of the parts, in the order their arms are shown")
      ->required();
  return {c, [s] {
            for (const auto& path : lab::combine_experiments(s->out, s->parts))
              fmt::print("{}\n", path);
            draw_sweep_plots(s->out);
            const std::filesystem::path out(s->out);
            for (const char* f : {"learning_curves.png", "evaluation.png", "experiment.ipynb"})
              if (std::filesystem::exists(out / f)) fmt::print("{}\n", (out / f).string());
            return 0;
          }};
}

}  // namespace advat::cli

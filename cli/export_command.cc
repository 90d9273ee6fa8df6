// `advat export RUN_DIR [--png P] [--notebook N]`: a run directory's plots and a notebook that
// redraws them, by the Python package advat.results found beside the program (exporter.h).
#include <CLI/CLI.hpp>
#include <memory>

#include "commands.h"
#include "exporter.h"

namespace advat::cli {

Command add_export_command(CLI::App& app, Context&) {
  struct Options {
    std::string dir, png, notebook;
  };
  auto o = std::make_shared<Options>();
  auto* c = app.add_subcommand(
      "export", "draw a run directory's plots and write a notebook that redraws them");
  c->add_option("RUN_DIR", o->dir,
                "directory of advat train, eval, trace, experiment, population or psro")
      ->required();
  c->add_option("--png", o->png, "plot path (default RUN_DIR/<plot>.png)");
  c->add_option("--notebook", o->notebook, "notebook path (default RUN_DIR/<plot>.ipynb)");
  return {c, [o] { return run_export(o->dir, o->png, o->notebook); }};
}

}  // namespace advat::cli

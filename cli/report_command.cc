// `advat report DIR`: DIR/report.html, a static page of a result directory to open in a
// browser (lab/html_report.h).
#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>

#include "advat/lab/html_report.h"
#include "commands.h"

namespace advat::cli {

Command add_report_command(CLI::App& app, Context&) {
  auto dir = std::make_shared<std::string>();
  auto* r = app.add_subcommand(
      "report",
      "write DIR/report.html: the directory's tables, plots, videos, resolved configuration and "
      "a link to every CSV, one static page for a browser");
  r->add_option("DIR", *dir,
                "result directory of advat train, eval, experiment, crossplay, exploit, psro, "
                "nash or population")
      ->required();
  return {r, [dir] {
            const std::string page = lab::write_html_report(*dir);
            std::cout << "report: " << page << "\n";
            return 0;
          }};
}

}  // namespace advat::cli

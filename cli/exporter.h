// Plots and notebooks of run directories are drawn by advat.results, the pure-Python part of
// the package `advat` installed with this program. It is found from the program's own path,
// so an installed prefix can be moved and needs neither the source nor the build tree.
#pragma once

#include <string>

namespace advat::cli {

// The folder that holds this program's package `advat`: <prefix>/lib/advat/python when
// installed, <build>/python in a build tree. Throws advat::Error when neither has it.
std::string python_package_dir();

// Runs advat.results.export on run_dir (png, notebook: "" for its defaults), its paths
// written shown unless quiet. Returns its exit status: 0 written, 1 a user error it has
// reported as one line "advat: error: ...". Throws advat::Error when it cannot be started.
int run_exporter(const std::string& run_dir, const std::string& png, const std::string& notebook,
                 bool quiet);

// The `advat export` line that redraws run_dir, for messages.
std::string export_command(const std::string& run_dir, const std::string& png,
                           const std::string& notebook);

// `advat export RUN_DIR [--png P] [--notebook N]`: exit 0, or 2 after a one-line error.
int run_export(const std::string& run_dir, const std::string& png, const std::string& notebook);

}  // namespace advat::cli

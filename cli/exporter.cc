#include "exporter.h"

#include <fmt/format.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <system_error>

#include "advat/error.h"

namespace advat::cli {
namespace fs = std::filesystem;
namespace {

// Debian's interpreter: its matplotlib and nbformat are the ones .ci/install-deps installs.
constexpr const char* kPython = "/usr/bin/python3";

std::string quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string optional_paths(const std::string& png, const std::string& notebook) {
  return (png.empty() ? "" : " --png " + quoted(png)) +
         (notebook.empty() ? "" : " --notebook " + quoted(notebook));
}

}  // namespace

std::string python_package_dir() {
  std::error_code ec;
  const fs::path bin = fs::read_symlink("/proc/self/exe", ec).parent_path();
  if (ec) throw Error("cannot find this program's own path (/proc/self/exe): " + ec.message());
  // ADVAT_PYTHON_FROM_BIN: the install's lib/advat/python relative to its bin/ (cli/CMakeLists).
  const fs::path installed = (bin / ADVAT_PYTHON_FROM_BIN).lexically_normal();
  const fs::path build = bin / "python";
  for (const fs::path& dir : {installed, build})
    if (fs::is_regular_file(dir / "advat" / "results" / "__init__.py", ec)) return dir.string();
  throw Error(fmt::format(
      "the Python package advat (advat.results draws the plots) is in neither {} (installed) "
      "nor {} (build tree): reinstall advat (cmake --install BUILD --prefix PREFIX)",
      installed.string(), build.string()));
}

int run_exporter(const std::string& run_dir, const std::string& png, const std::string& notebook,
                 bool quiet) {
  const std::string dir = python_package_dir();
  const std::string cmd = fmt::format(
      "PYTHONPATH={}${{PYTHONPATH:+:$PYTHONPATH}} MPLBACKEND=Agg PYTHONDONTWRITEBYTECODE=1 {} -c "
      "'import sys; from advat.results.export import main; sys.exit(main(prog=\"advat\"))' "
      "{}{}{}",
      quoted(dir), kPython, quoted(run_dir), optional_paths(png, notebook),
      quiet ? " >/dev/null" : "");
  const int status = std::system(cmd.c_str());
  if (status == -1 || !WIFEXITED(status))
    throw Error(
        fmt::format("the plot exporter ({} -m advat.results.export) did not finish", kPython));
  const int rc = WEXITSTATUS(status);
  if (rc == 127) throw Error(fmt::format("{} not found: run bash .ci/install-deps", kPython));
  return rc;
}

std::string export_command(const std::string& run_dir, const std::string& png,
                           const std::string& notebook) {
  return "advat export " + quoted(run_dir) + optional_paths(png, notebook);
}

int run_export(const std::string& run_dir, const std::string& png, const std::string& notebook) {
  return run_exporter(run_dir, png, notebook, false) == 0 ? 0 : 2;
}

}  // namespace advat::cli

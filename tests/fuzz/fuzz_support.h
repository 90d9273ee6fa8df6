// Shared by the fuzz targets: a private scratch folder, the input written there as a file
// (the readers under test take paths), and the input split into its parts.
#pragma once

#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace advat::fuzz {

// A folder of this process's own under the system temp folder, made on first use and
// holding links to the source tree's scenarios/ and plugins/, and `configs/` with a link to
// each file of the source tree's configs/ (so that the shipped configs' relative paths,
// `../scenarios/...` and `train: advat_2d.yaml`, resolve from a file written into configs/;
// the input, configs/config.yaml, is this process's own).
inline const std::filesystem::path& scratch() {
  static const std::filesystem::path dir = [] {
    namespace fs = std::filesystem;
    const fs::path d = fs::temp_directory_path() / ("advat_fuzz." + std::to_string(getpid()));
    fs::create_directories(d / "configs");
    std::error_code ec;
    fs::create_directory_symlink(fs::path(ADVAT_SOURCE_DIR) / "scenarios", d / "scenarios", ec);
    fs::create_directory_symlink(fs::path(ADVAT_SOURCE_DIR) / "plugins", d / "plugins", ec);
    for (const auto& e : fs::directory_iterator(fs::path(ADVAT_SOURCE_DIR) / "configs"))
      fs::create_symlink(e.path(), d / "configs" / e.path().filename(), ec);
    // Left behind when libFuzzer exits from a crash; cleaned on a normal exit.
    std::atexit([] {
      std::error_code e;
      fs::remove_all(fs::temp_directory_path() / ("advat_fuzz." + std::to_string(getpid())), e);
    });
    return d;
  }();
  return dir;
}

// Writes bytes to `name` under scratch() and returns its path. A link there is replaced, never
// written through (the links point into the source tree).
inline std::string write_input(const std::string& name, const std::string& bytes) {
  const std::string path = (scratch() / name).string();
  if (std::filesystem::is_symlink(path)) std::filesystem::remove(path);
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(bytes.data(), bytes.size());
  return path;
}

// The part of `text` before the first line "#--" and the lines after it (each a key=value
// override). The marker is a YAML comment, so a corpus file stays a valid YAML file.
inline std::pair<std::string, std::vector<std::string>> split_overrides(const std::string& text) {
  const std::string marker = "\n#--\n";
  const size_t at = text.find(marker);
  if (at == std::string::npos) return {text, {}};
  std::vector<std::string> lines;
  size_t start = at + marker.size();
  while (start < text.size()) {
    size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    lines.push_back(text.substr(start, end - start));
    start = end + 1;
  }
  return {text.substr(0, at + 1), lines};
}

}  // namespace advat::fuzz

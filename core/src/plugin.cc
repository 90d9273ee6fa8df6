#include "advat/plugin.h"

#include <dlfcn.h>
#include <fmt/format.h>
#include <openssl/evp.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <mutex>
#include <vector>

#include "advat/error.h"

namespace advat {
namespace {

std::mutex& plugin_mutex() {
  static std::mutex m;
  return m;
}

// Canonical paths of the libraries whose register function completed -> their SHA-256.
std::map<std::string, std::string>& loaded_plugins() {
  static std::map<std::string, std::string> s;
  return s;
}

std::vector<std::string>& allowed_dirs() {
  static std::vector<std::string> dirs;
  return dirs;
}

size_t registered_count() {
  const Registry& r = Registry::global();
  return r.worlds.names().size() + r.rewards.names().size() + r.policies.names().size() +
         r.learners.names().size();
}

std::string one_line(std::string s) {
  for (char& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  return s;
}

// "" when the plugin was compiled against the same headers as this advat.
std::string size_mismatch(const PluginInfo& info) {
  struct Check {
    const char* type;
    uint32_t plugin, ours;
  };
  const Check checks[] = {
      {"Registry", info.registry_size, uint32_t(sizeof(Registry))},
      {"WorldEntry", info.world_entry_size, uint32_t(sizeof(WorldEntry))},
      {"PolicyEntry", info.policy_entry_size, uint32_t(sizeof(PolicyEntry))},
      {"RewardEntry", info.reward_entry_size, uint32_t(sizeof(RewardEntry))},
      {"LearnerEntry", info.learner_entry_size, uint32_t(sizeof(LearnerEntry))},
      {"Params", info.params_size, uint32_t(sizeof(Params))},
  };
  for (const Check& c : checks)
    if (c.plugin != c.ours) return fmt::format("sizeof({}) {} != {}", c.type, c.plugin, c.ours);
  return "";
}

// Whether `path` is `dir` or lies below it; both canonical.
bool inside(const std::filesystem::path& path, const std::filesystem::path& dir) {
  return std::mismatch(dir.begin(), dir.end(), path.begin(), path.end()).first == dir.end();
}

}  // namespace

std::string plugin_info_problem(const PluginInfo& info) {
  // api_version is read before anything else: the rest of the layout may differ.
  if (info.api_version != kPluginApiVersion)
    return fmt::format("built against advat plugin API v{}, this advat has v{}; rebuild it",
                       info.api_version, kPluginApiVersion);
  if (info.info_size != sizeof(PluginInfo))
    return fmt::format(
        "built against different advat headers (sizeof(PluginInfo) {} != {}); rebuild it",
        info.info_size, sizeof(PluginInfo));
  const std::string mismatch = size_mismatch(info);
  if (!mismatch.empty())
    return "built against different advat headers (" + mismatch + "); rebuild it";
  if (!info.register_fn) return "its entry point has no register function";
  return "";
}

std::string file_sha256(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error("cannot read '" + path + "' to hash it");
  std::unique_ptr<EVP_MD_CTX, decltype(&EVP_MD_CTX_free)> ctx(EVP_MD_CTX_new(), EVP_MD_CTX_free);
  if (!ctx || EVP_DigestInit_ex(ctx.get(), EVP_sha256(), nullptr) != 1)
    throw Error("cannot start a SHA-256 digest");
  std::vector<char> buf(1 << 16);
  while (in) {
    in.read(buf.data(), std::streamsize(buf.size()));
    if (in.gcount() > 0) EVP_DigestUpdate(ctx.get(), buf.data(), size_t(in.gcount()));
  }
  if (in.bad()) throw Error("cannot read '" + path + "' to hash it");
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int n = 0;
  EVP_DigestFinal_ex(ctx.get(), digest, &n);
  std::string hex;
  for (unsigned int i = 0; i < n; ++i) hex += fmt::format("{:02x}", digest[i]);
  return hex;
}

void allow_plugin_dir(const std::string& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path c = fs::canonical(dir, ec);
  if (ec || !fs::is_directory(c)) throw Error("--allow-plugin-dir '" + dir + "': not a folder");
  std::lock_guard<std::mutex> lock(plugin_mutex());
  allowed_dirs().push_back(c.string());
}

bool plugin_path_allowed(const std::string& canonical_path) {
  namespace fs = std::filesystem;
  std::vector<std::string> dirs;
  {
    std::lock_guard<std::mutex> lock(plugin_mutex());
    dirs = allowed_dirs();
  }
  if (const char* env = std::getenv("ADVAT_PLUGIN_DIRS")) {
    const std::string list = env;
    for (size_t start = 0; start <= list.size();) {
      const size_t end = std::min(list.find(':', start), list.size());
      std::error_code ec;
      const fs::path c = fs::canonical(list.substr(start, end - start), ec);
      if (end > start && !ec) dirs.push_back(c.string());
      start = end + 1;
    }
  }
  for (const auto& d : dirs)
    if (inside(fs::path(canonical_path), fs::path(d))) return true;
  return false;
}

std::string load_plugin(const std::string& path) {
  namespace fs = std::filesystem;
  const std::string who = "plugin '" + path + "': ";
  std::error_code ec;
  if (!fs::exists(path, ec)) throw Error(who + "file not found");
  if (fs::is_directory(path, ec)) throw Error(who + "is a directory, not a shared library");
  const std::string canonical = fs::canonical(path, ec).string();
  if (ec) throw Error(who + "cannot resolve path: " + ec.message());

  std::lock_guard<std::mutex> lock(plugin_mutex());
  if (auto it = loaded_plugins().find(canonical); it != loaded_plugins().end()) return it->second;
  // Hashed before it is opened: the digest names the bytes that were loaded.
  const std::string sha256 = file_sha256(canonical);

  // A library with static registrars registers while it is opened, before any check.
  const size_t before = registered_count();
  void* handle = dlopen(canonical.c_str(), RTLD_NOW | RTLD_GLOBAL);
  if (!handle) {
    const char* err = dlerror();
    throw Error(who + "cannot load: " + one_line(err ? err : "unknown dlopen error"));
  }
  const bool registered_on_open = registered_count() != before;
  // Only a library that registered nothing can be unloaded: otherwise the registry holds
  // functions that live in it.
  auto reject = [&](const std::string& why) {
    if (!registered_on_open) dlclose(handle);
    throw Error(who + why);
  };

  dlerror();
  using EntryFn = const PluginInfo* (*)();
  auto entry = reinterpret_cast<EntryFn>(dlsym(handle, kPluginEntrySymbol));
  if (!entry) reject(fmt::format("not an advat plugin (no {} symbol)", kPluginEntrySymbol));
  const PluginInfo* info = entry();
  if (!info) reject(fmt::format("not an advat plugin ({} returned null)", kPluginEntrySymbol));
  if (const std::string problem = plugin_info_problem(*info); !problem.empty()) reject(problem);

  try {
    info->register_fn(Registry::global());
  } catch (const std::exception& e) {
    // Some entries may already be in the registry, so the library stays loaded.
    throw Error(who + one_line(e.what()));
  }
  loaded_plugins().emplace(canonical, sha256);
  std::fprintf(stderr, "advat: loaded plugin %s (sha256 %s)\n", canonical.c_str(), sha256.c_str());
  return sha256;
}

}  // namespace advat

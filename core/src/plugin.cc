#include "advat/plugin.h"

#include <dlfcn.h>
#include <fmt/format.h>

#include <filesystem>
#include <mutex>
#include <set>

#include "advat/error.h"

namespace advat {
namespace {

std::mutex& plugin_mutex() {
  static std::mutex m;
  return m;
}

// Canonical paths of the libraries whose register function completed.
std::set<std::string>& loaded_plugins() {
  static std::set<std::string> s;
  return s;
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

}  // namespace

void load_plugin(const std::string& path) {
  namespace fs = std::filesystem;
  const std::string who = "plugin '" + path + "': ";
  std::error_code ec;
  if (!fs::exists(path, ec)) throw Error(who + "file not found");
  if (fs::is_directory(path, ec)) throw Error(who + "is a directory, not a shared library");
  const std::string canonical = fs::canonical(path, ec).string();
  if (ec) throw Error(who + "cannot resolve path: " + ec.message());

  std::lock_guard<std::mutex> lock(plugin_mutex());
  if (loaded_plugins().count(canonical)) return;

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
  // api_version is read before anything else: the rest of the layout may differ.
  if (info->api_version != kPluginApiVersion)
    reject(fmt::format("built against advat plugin API v{}, this advat has v{}; rebuild it",
                       info->api_version, kPluginApiVersion));
  if (info->info_size != sizeof(PluginInfo))
    reject(
        fmt::format("built against different advat headers (sizeof(PluginInfo) {} != {}); "
                    "rebuild it",
                    info->info_size, sizeof(PluginInfo)));
  const std::string mismatch = size_mismatch(*info);
  if (!mismatch.empty())
    reject("built against different advat headers (" + mismatch + "); rebuild it");
  if (!info->register_fn) reject("its entry point has no register function");

  try {
    info->register_fn(Registry::global());
  } catch (const std::exception& e) {
    // Some entries may already be in the registry, so the library stays loaded.
    throw Error(who + one_line(e.what()));
  }
  loaded_plugins().insert(canonical);
}

}  // namespace advat

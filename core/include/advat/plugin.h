// Shared-library plugins. A plugin .so exports one C entry point, advat_plugin_entry, that
// returns a PluginInfo; the loader checks its API version and the sizes of the core types
// it was compiled against before calling its register function. Write a plugin as:
//
//   #include "advat/plugin.h"
//   static void register_all(advat::Registry& r) { r.policies.add({...}); }
//   ADVAT_PLUGIN("my_plugin", register_all)
#pragma once

#include <cstdint>
#include <string>

#include "advat/registry.h"

namespace advat {

// Bump whenever a public header changes in a way that breaks binary compatibility.
// v2: PluginInfo carries learner_entry_size. v3: World::render_view and WorldSpec::view;
// Policy::start_episode and played(), policies with members (PolicyEntry::has_members,
// PolicyContext::make_member). v4: WorldSpec::observation_range.
inline constexpr uint32_t kPluginApiVersion = 4;

struct PluginInfo {
  uint32_t api_version;
  uint32_t info_size;  // sizeof(PluginInfo)
  uint32_t registry_size, world_entry_size, policy_entry_size, reward_entry_size,
      learner_entry_size, params_size;
  const char* name;
  void (*register_fn)(Registry&);
};

#define ADVAT_PLUGIN_INFO_SIZES                                                        \
  uint32_t(sizeof(::advat::PluginInfo)), uint32_t(sizeof(::advat::Registry)),          \
      uint32_t(sizeof(::advat::WorldEntry)), uint32_t(sizeof(::advat::PolicyEntry)),   \
      uint32_t(sizeof(::advat::RewardEntry)), uint32_t(sizeof(::advat::LearnerEntry)), \
      uint32_t(sizeof(::advat::Params))

// The API version ADVAT_PLUGIN reports. Always kPluginApiVersion in a real plugin; tests
// define it to another value to build a plugin the loader must refuse.
#ifndef ADVAT_PLUGIN_API_VERSION
#define ADVAT_PLUGIN_API_VERSION ::advat::kPluginApiVersion
#endif

#define ADVAT_PLUGIN(plugin_name, register_function)                            \
  extern "C" __attribute__((visibility("default"))) const ::advat::PluginInfo*  \
  advat_plugin_entry() {                                                        \
    static const ::advat::PluginInfo info{uint32_t(ADVAT_PLUGIN_API_VERSION),   \
                                          ADVAT_PLUGIN_INFO_SIZES, plugin_name, \
                                          register_function};                   \
    return &info;                                                               \
  }

inline constexpr const char* kPluginEntrySymbol = "advat_plugin_entry";

// Why load_plugin refuses a library whose entry point returned `info` ("built against advat
// plugin API v3, ..."), or "" when it may be registered. Reads api_version first: the rest of
// the layout may differ between versions.
std::string plugin_info_problem(const PluginInfo& info);

// Loads a plugin into the global registry and returns the SHA-256 of the file it loaded (64
// lowercase hex digits). Throws advat::Error with a one-line message for a missing file, a
// library without the entry point, or a version/size mismatch. Loading the same path twice is
// a no-op. Libraries are never unloaded (their objects may be alive). The first load of each
// library says so on stderr ("advat: loaded plugin PATH (sha256 ...)"): a plugin is native
// code, so what ran must be visible.
std::string load_plugin(const std::string& path);

// The SHA-256 of a file's bytes as 64 lowercase hex digits; throws advat::Error if unreadable.
std::string file_sha256(const std::string& path);

// The trust rule for plugins named inside a file (a scenario's `plugins:`). Such a file is
// code, so it may load without asking only a library in its own folder (or below it) or one
// it pins by SHA-256; a library anywhere else must lie in a folder the user allowed, by this
// function (`advat --allow-plugin-dir DIR`) or in ADVAT_PLUGIN_DIRS (':'-separated folders).
// Paths the user types (`--plugin`, a `plugins=[...]` override, Python's load_plugin) are the
// user's own choice and need no allowance.
void allow_plugin_dir(const std::string& dir);
// Whether a canonical path lies inside a folder allowed as above.
bool plugin_path_allowed(const std::string& canonical_path);

}  // namespace advat

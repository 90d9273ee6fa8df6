// Scenarios from YAML, strictly validated against the registry's parameter specs, with
// `key.path=value` command-line overrides and a fully resolved form for resolved.yaml.
//
// A scenario has the top-level keys profile, world, reward, tracker, target, episode, plugins.
// `profile:` (default "paper") picks the defaults of every parameter the scenario does not set:
// a parameter whose spec declares a default under that profile takes it, any other its plain
// default; "code" gives the authors' reference code where it differs from the paper.
// world and reward name their plugin with `name:`, tracker and target with `policy:`; every
// other key of those blocks is a parameter of that plugin. Every error a user can make
// (unknown key, wrong type, out-of-range value, unknown plugin name, bad YAML) throws
// advat::Error whose message starts with "FILE:LINE:COLUMN: " (1-based) or, for an override,
// "command line 'key=value': ", and says what was expected.
#pragma once

#include <yaml-cpp/yaml.h>

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "advat/error.h"
#include "advat/match.h"
#include "advat/params.h"
#include "advat/types.h"

namespace advat {

struct Component {
  std::string name;  // registry name
  Params params;     // every declared parameter, defaults filled in
  // A policy made of policies (PolicyEntry::has_members, e.g. a mixture): its `members:`,
  // each resolved as an agent block of the same role.
  std::vector<Component> members = {};
};

// A library a scenario loaded: where it was, and the SHA-256 of the bytes that ran. resolved.yaml
// writes both (`{path: ..., sha256: ...}`), so a rerun loads exactly that file or refuses.
struct PluginFile {
  std::string path;  // absolute
  std::string sha256;
  bool operator==(const PluginFile&) const = default;
};

struct Scenario {
  std::string source;  // path it was read from
  std::string profile = kDefaultProfile;
  Component world, reward, episode;
  PerRole<Component> agent;  // agent[Role::kTracker].name is the tracker's policy
  std::vector<PluginFile> plugins;
  WorldSpec world_spec;
};

// A parsed YAML document that remembers where it came from, so that validation errors can
// point at a file position or at the override that set a value.
class ConfigDoc {
 public:
  static ConfigDoc load_file(const std::string& path);
  static ConfigDoc load_string(const std::string& text, const std::string& name);
  // Applies "a.b.c=value" (value parsed as YAML scalar/flow). Throws advat::Error on a
  // malformed override.
  void apply_override(const std::string& assignment);
  void apply_overrides(const std::vector<std::string>& assignments);

  const YAML::Node& root() const { return root_; }
  const std::string& source() const { return source_; }
  // "FILE:LINE:COL: " for a node from the file, "command line 'k=v': " for an override.
  std::string where(const YAML::Node& node, const std::string& path) const;

 private:
  std::string source_;
  YAML::Node root_;
  std::map<std::string, std::string> overrides_;  // dotted path -> assignment text
};

// Checks a mapping against specs and returns resolved Params. `owner` names the block in
// messages ("reward 'pzr'"), `path` is its dotted path in the document ("reward"), and
// `reserved` keys (like "name") are skipped; unset parameters take their default under `profile`.
Params resolve_params(const ConfigDoc& doc, const YAML::Node& block, const std::string& path,
                      const ParamSpecs& specs, const std::string& owner,
                      const std::vector<std::string>& reserved,
                      const std::string& profile = kDefaultProfile);

// "paper" and every profile some registered parameter spec declares, sorted.
std::vector<std::string> known_profiles();

// Loads, overrides, loads the scenario's plugins, validates. Throws advat::Error.
Scenario load_scenario(const std::string& path, const std::vector<std::string>& overrides = {});
Scenario resolve_scenario(const ConfigDoc& doc);

// The resolved scenario as YAML (every parameter, defaults included); loading it again
// gives the same Scenario.
YAML::Node to_yaml(const Scenario& s);
std::string to_yaml_string(const Scenario& s);
// Writes to_yaml(s) to path atomically.
void write_resolved(const Scenario& s, const std::string& path);

// The error for an unknown key of a map: "FILE:L:C: unknown key 'x' in OWNER (did you mean
// 'y'?); known keys: a, b".
Error unknown_key(const ConfigDoc& doc, const YAML::Node& key_node, const std::string& key_path,
                  const std::string& owner, const std::vector<std::string>& known);
// Throws "FILE:L:C: duplicate key 'x' in OWNER" for the second of two equal keys of `map`:
// YAML keeps both and map[key] finds only the first, so one would be ignored silently.
void check_unique_keys(const ConfigDoc& doc, const YAML::Node& map, const std::string& path,
                       const std::string& owner);
// Throws an error if `map` is not a map, check_unique_keys' error, and unknown_key for the
// first key of `map` (at dotted `path`) not in `known`.
void check_keys(const ConfigDoc& doc, const YAML::Node& map, const std::string& path,
                const std::string& owner, const std::vector<std::string>& known);
// A YAML list of key=value overrides at `path` (absent: none); every item must be a string.
std::vector<std::string> string_list(const ConfigDoc& doc, const YAML::Node& list,
                                     const std::string& path);
// A path written in a config file is relative to that file (absolute paths stay).
std::string resolve_relative(const std::string& base_file, const std::string& path);

// Builds the world, reward, policies and rules of a scenario. A role whose entry in
// `replace` is set plays that policy instead of its scenario policy (a learner's own
// learning or frozen agents), with every other check of the scenario kept.
std::unique_ptr<Match> make_match(const Scenario& s, PerRole<std::unique_ptr<Policy>> replace = {});
std::unique_ptr<Policy> make_policy(const Scenario& s, Role role);

// The registered policy that plays the checkpoint file at `path` (PolicyEntry::
// reads_checkpoint). Throws advat::Error if the file is missing or no policy reads it.
std::string checkpoint_policy(const std::string& path);
// `role.checkpoint=PATH` without `role.policy=` means: play PATH with the policy that reads
// it. Returns the overrides with that policy override added in front.
std::vector<std::string> with_checkpoint_policies(std::vector<std::string> overrides);

}  // namespace advat

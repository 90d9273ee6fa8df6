#include "advat/config.h"

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "advat/csv.h"
#include "advat/error.h"
#include "advat/evaluate.h"
#include "advat/plugin.h"
#include "advat/registry.h"

namespace advat {
namespace {

namespace fs = std::filesystem;

const std::vector<std::string> kTopLevelKeys = {"profile", "world",   "reward", "tracker",
                                                "target",  "episode", "plugins"};
constexpr const char* kCommandLine = "command line '";

std::string join(const std::vector<std::string>& names) {
  return names.empty() ? "(none registered)" : fmt::format("{}", fmt::join(names, ", "));
}

std::string child_path(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

// "a map", "a list", ... for "got ..." in messages.
std::string kind_of(const YAML::Node& n) {
  if (!n.IsDefined() || n.IsNull()) return "nothing";
  if (n.IsMap()) return "a map";
  if (n.IsSequence()) return "a list";
  return "'" + n.Scalar() + "'";
}

std::string trim(const std::string& s) {
  const char* ws = " \t\r\n";
  size_t b = s.find_first_not_of(ws);
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(ws) - b + 1);
}

bool parse_double(const std::string& text, double& out) {
  std::string s = text;
  if (!s.empty() && s[0] == '+') s.erase(0, 1);
  const char* end = s.data() + s.size();
  auto [p, ec] = std::from_chars(s.data(), end, out);
  return ec == std::errc() && p == end && !s.empty();
}

// Integers may be written as 1000 or 1e3; anything with a fractional part is rejected.
bool parse_int(const std::string& text, int64_t& out) {
  std::string s = text;
  if (!s.empty() && s[0] == '+') s.erase(0, 1);
  const char* end = s.data() + s.size();
  auto [p, ec] = std::from_chars(s.data(), end, out);
  if (ec == std::errc() && p == end && !s.empty()) return true;
  double d;
  if (!parse_double(text, d) || !std::isfinite(d) || d != std::floor(d)) return false;
  if (std::fabs(d) >= 9.2e18) return false;
  out = static_cast<int64_t>(d);
  return true;
}

// Converts a YAML value to the spec's type. Returns "" on success, else the complaint that
// follows "key 'x' " in the message.
std::string convert(const ParamSpec& spec, const YAML::Node& v, ParamValue& out) {
  const bool scalar = v.IsDefined() && v.IsScalar();
  const std::string got = kind_of(v);
  const std::string text = scalar ? v.Scalar() : "";
  switch (spec.type) {
    case ParamType::kInt: {
      int64_t i;
      if (!scalar || !parse_int(text, i)) return "must be an integer, got " + got;
      out = i;
      break;
    }
    case ParamType::kDouble: {
      double d;
      if (!scalar || !parse_double(text, d) || std::isnan(d)) return "must be a number, got " + got;
      out = d;
      break;
    }
    case ParamType::kBool:
      if (scalar && (text == "true" || text == "True" || text == "TRUE")) {
        out = true;
      } else if (scalar && (text == "false" || text == "False" || text == "FALSE")) {
        out = false;
      } else {
        return "must be true or false, got " + got;
      }
      break;
    case ParamType::kString:
    case ParamType::kChoice:
      if (!scalar) return "must be " + spec.expected() + ", got " + got;
      out = text;
      break;
    case ParamType::kNumbers: {
      if (!v.IsSequence()) return "must be " + spec.expected() + ", got " + got;
      std::vector<double> list;
      for (const YAML::Node& x : v) {
        double d;
        if (!x.IsScalar() || !parse_double(x.Scalar(), d) || std::isnan(d))
          return "must be " + spec.expected() + ", got " + kind_of(x) + " in the list";
        list.push_back(d);
      }
      out = std::move(list);
      const std::string complaint = spec.check(out);
      return complaint.empty() ? "" : "must be " + complaint + ", got " + format_param_value(out);
    }
  }
  if (spec.check(out).empty()) return "";
  if (spec.type == ParamType::kChoice)
    return "must be " + spec.expected() + ", got " + got + did_you_mean(text, spec.choices);
  return "must be " + spec.check(out) + ", got " + text;
}

void check_map(const ConfigDoc& doc, const YAML::Node& block, const std::string& path,
               const std::string& what) {
  if (!block.IsMap())
    throw Error(doc.where(block, path) + "'" + path + "' must be a map (" + what + "), got " +
                kind_of(block));
}

// The registry entry named by block[key] (world.name, tracker.policy, ...).
template <typename Entry>
const Entry& lookup(const ConfigDoc& doc, const Table<Entry>& table, const YAML::Node& block,
                    const std::string& path, const std::string& key) {
  const YAML::Node name = block[key];
  if (!name.IsDefined() || name.IsNull())
    throw Error(fmt::format("{}'{}' has no '{}'; expected the name of a {}, known: {}",
                            doc.where(block, path), path, key, table.kind(), join(table.names())));
  if (!name.IsScalar())
    throw Error(fmt::format("{}'{}.{}' must be the name of a {}, got {}; known: {}",
                            doc.where(name, child_path(path, key)), path, key, table.kind(),
                            kind_of(name), join(table.names())));
  try {
    return table.get(name.Scalar());
  } catch (const Error& e) {
    throw Error(doc.where(name, child_path(path, key)) + e.what());
  }
}

// A plugin factory may throw anything; the user needs to know which block caused it.
template <typename F>
auto guarded(const ConfigDoc& doc, const YAML::Node& block, const std::string& path,
             const std::string& owner, F&& f) {
  try {
    return f();
  } catch (const Error& e) {
    throw Error(doc.where(block, path) + owner + ": " + e.what());
  } catch (const std::exception& e) {
    throw Error(doc.where(block, path) + owner + " could not be created: " + e.what());
  }
}

bool is_sha256(const std::string& s) {
  return s.size() == 64 && std::all_of(s.begin(), s.end(), [](char c) {
           return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f');
         });
}

// One `plugins:` entry: a path, or `{path: P, sha256: H}` pinning the file's bytes.
PluginFile load_plugin_entry(const ConfigDoc& doc, const YAML::Node& item,
                             const std::string& path) {
  std::string file, pin;
  if (item.IsMap()) {
    check_keys(doc, item, path, "a plugin entry", {"path", "sha256"});
    const YAML::Node p = item["path"], h = item["sha256"];
    if (!p.IsDefined() || !p.IsScalar() || p.Scalar().empty())
      throw Error(doc.where(item, path) + "a plugin entry needs 'path:', a shared library");
    file = p.Scalar();
    if (h.IsDefined()) {
      if (!h.IsScalar() || !is_sha256(h.Scalar()))
        throw Error(doc.where(h, child_path(path, "sha256")) +
                    "sha256 must be 64 lowercase hex digits");
      pin = h.Scalar();
    }
  } else if (item.IsScalar() && !item.Scalar().empty()) {
    file = item.Scalar();
  } else {
    throw Error(doc.where(item, path) + "a plugin must be a path to a shared library, got " +
                kind_of(item));
  }
  // Paths in a file are relative to that file; paths typed on the command line to the
  // shell's working directory, and they are the user's own choice.
  const bool typed = doc.where(item, path).rfind(kCommandLine, 0) == 0;
  const fs::path folder = fs::path(doc.source()).parent_path();
  fs::path p = file;
  if (p.is_relative() && !typed) p = folder / p;
  p = fs::absolute(p).lexically_normal();
  std::error_code ec;
  if (!typed && pin.empty() && fs::exists(p, ec)) {
    // A file that names a library is code: only its own folder (as written: a symlink there
    // is the folder owner's choice), a pin or the user's allowance lets it load one (plugin.h).
    const fs::path own = fs::absolute(folder).lexically_normal();
    const bool in_own =
        std::mismatch(own.begin(), own.end(), p.begin(), p.end()).first == own.end();
    if (!in_own && !plugin_path_allowed(fs::canonical(p, ec).string()))
      throw Error(doc.where(item, path) + "plugin '" + p.string() +
                  "' is outside the scenario's folder; a plugin runs native code, so allow its "
                  "folder (--allow-plugin-dir or ADVAT_PLUGIN_DIRS) or pin it {path, sha256}");
  }
  try {
    if (!pin.empty() && fs::exists(p)) {
      const std::string got = file_sha256(p.string());
      if (got != pin)
        throw Error("plugin '" + p.string() + "': its sha256 is " + got + ", not the pinned " +
                    pin);
    }
    return {p.string(), load_plugin(p.string())};
  } catch (const Error& e) {
    throw Error(doc.where(item, path) + e.what());
  }
}

std::vector<PluginFile> load_plugins(const ConfigDoc& doc, const YAML::Node& list) {
  std::vector<PluginFile> plugins;
  if (!list.IsDefined() || list.IsNull()) return plugins;
  if (!list.IsSequence())
    throw Error(doc.where(list, "plugins") +
                "'plugins' must be a list of shared-library paths, got " + kind_of(list));
  for (size_t i = 0; i < list.size(); ++i)
    plugins.push_back(load_plugin_entry(doc, list[i], child_path("plugins", std::to_string(i))));
  return plugins;
}

// Resolves one agent block, tracker: {policy: name, ...params} (at `path`: "tracker", or
// "tracker.members.1" for a member of a mixture), and its members.
Component resolve_agent(const ConfigDoc& doc, const YAML::Node& block, const std::string& path,
                        Role role, const WorldSpec& world_spec, const std::string& profile) {
  check_map(doc, block, path, "policy: <name> plus its parameters");
  const PolicyEntry& e = lookup(doc, Registry::global().policies, block, path, "policy");
  const bool allowed = role == Role::kTracker ? e.for_tracker : e.for_target;
  const std::string role_path = role_name(role);
  if (!allowed) {
    std::vector<std::string> can;
    for (const auto& n : Registry::global().policies.names()) {
      const PolicyEntry& o = Registry::global().policies.get(n);
      if (role == Role::kTracker ? o.for_tracker : o.for_target) can.push_back(n);
    }
    throw Error(fmt::format("{}{}policy '{}' cannot play the {}; policies that can: {}",
                            doc.where(block["policy"], path + ".policy"),
                            path == role_path ? "" : path + ": ", e.name, role_path, join(can)));
  }
  ParamSpecs specs = e.params;
  if (e.adapt_defaults) e.adapt_defaults(world_spec, specs);
  if (e.adapt_role_defaults) e.adapt_role_defaults(role, world_spec, specs);
  const std::string owner = fmt::format("{} policy '{}'", path, e.name);
  std::vector<std::string> reserved = {"policy"};
  if (e.has_members) reserved.push_back("members");
  Component c{e.name, resolve_params(doc, block, path, specs, owner, reserved, profile), {}};
  if (e.has_members) {
    const std::string members_path = child_path(path, "members");
    const YAML::Node list = block["members"];
    if (!list.IsDefined() || !list.IsSequence() || list.size() == 0)
      throw Error(fmt::format("{}{} needs 'members:', a non-empty list of policy blocks, got {}",
                              doc.where(list.IsDefined() ? list : block, members_path), owner,
                              kind_of(list)));
    for (size_t i = 0; i < list.size(); ++i)
      c.members.push_back(resolve_agent(doc, list[i], child_path(members_path, std::to_string(i)),
                                        role, world_spec, profile));
  }
  if (e.check) guarded(doc, block, path, owner, [&] { e.check(c.params, c.members.size()); });
  return c;
}

YAML::Node emit_value(const ParamValue& v) {
  if (auto* d = std::get_if<double>(&v)) return YAML::Node(format_number(*d));
  if (auto* list = std::get_if<std::vector<double>>(&v)) {
    YAML::Node out(YAML::NodeType::Sequence);
    for (double x : *list) out.push_back(format_number(x));
    out.SetStyle(YAML::EmitterStyle::Flow);
    return out;
  }
  return YAML::Node(format_param_value(v));
}

// Parameters in the order their plugin declares them (the order `advat list` shows), then any
// the specs do not know.
void emit_params(YAML::Node& out, const Params& p, const ParamSpecs* specs) {
  std::set<std::string> done;
  if (specs) {
    for (const ParamSpec& s : *specs) {
      if (!p.has(s.name)) continue;
      out[s.name] = emit_value(p.values().at(s.name));
      done.insert(s.name);
    }
  }
  for (const auto& [k, v] : p.values())
    if (!done.count(k)) out[k] = emit_value(v);
}

// The scenario's `profile:`, checked against the profiles the registered specs declare.
std::string resolve_profile(const ConfigDoc& doc, const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return kDefaultProfile;
  const std::vector<std::string> known = known_profiles();
  if (!node.IsScalar() || std::find(known.begin(), known.end(), node.Scalar()) == known.end())
    throw Error(fmt::format("{}'profile' must be one of {}, got {}{}", doc.where(node, "profile"),
                            join(known), kind_of(node),
                            node.IsScalar() ? did_you_mean(node.Scalar(), known) : ""));
  return node.Scalar();
}

template <typename Entry>
void add_profiles(const Table<Entry>& table, std::set<std::string>& out) {
  for (const auto& n : table.names())
    for (const ParamSpec& s : table.get(n).params)
      for (const auto& [p, v] : s.profile_defaults) out.insert(p);
}

template <typename Entry>
const ParamSpecs* specs_of(const Table<Entry>& table, const std::string& name) {
  return table.has(name) ? &table.get(name).params : nullptr;
}

}  // namespace

std::vector<std::string> known_profiles() {
  std::set<std::string> out = {kDefaultProfile};
  const Registry& reg = Registry::global();
  add_profiles(reg.worlds, out);
  add_profiles(reg.rewards, out);
  add_profiles(reg.policies, out);
  add_profiles(reg.learners, out);
  for (WorldFamily f : {WorldFamily::kGrid2d, WorldFamily::kPhysics3d})
    for (const ParamSpec& s : EpisodeRules::specs(f))
      for (const auto& [p, v] : s.profile_defaults) out.insert(p);
  return {out.begin(), out.end()};
}

// ---------------------------------------------------------------------------------------------
// ConfigDoc

ConfigDoc ConfigDoc::load_file(const std::string& path) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw Error(path + ": cannot read scenario: it is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot read scenario: " + std::strerror(errno));
  std::stringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw Error(path + ": cannot read scenario: " + std::strerror(errno));
  return load_string(ss.str(), path);
}

ConfigDoc ConfigDoc::load_string(const std::string& text, const std::string& name) {
  ConfigDoc doc;
  doc.source_ = name;
  try {
    doc.root_ = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw Error(
        fmt::format("{}:{}:{}: invalid YAML: {}", name, e.mark.line + 1, e.mark.column + 1, e.msg));
  }
  return doc;
}

void ConfigDoc::apply_override(const std::string& assignment) {
  const std::string where = kCommandLine + assignment + "': ";
  const size_t eq = assignment.find('=');
  if (eq == std::string::npos)
    throw Error(where + "an override must look like key.path=value (e.g. reward.mu=2)");
  const std::string key = trim(assignment.substr(0, eq));
  if (key.empty()) throw Error(where + "empty key; an override must look like key.path=value");
  std::vector<std::string> parts;
  for (size_t b = 0;;) {
    size_t d = key.find('.', b);
    parts.push_back(key.substr(b, d == std::string::npos ? std::string::npos : d - b));
    if (parts.back().empty())
      throw Error(where + "empty component in key '" + key + "'; expected e.g. reward.mu=2");
    if (d == std::string::npos) break;
    b = d + 1;
  }
  YAML::Node value;
  try {
    value = YAML::Load(assignment.substr(eq + 1));
  } catch (const YAML::Exception& e) {
    throw Error(where + "invalid YAML value: " + e.msg);
  }

  if (!root_.IsDefined() || root_.IsNull()) root_ = YAML::Node(YAML::NodeType::Map);
  if (!root_.IsMap()) throw Error(where + "the scenario's top level is not a map");
  // Node::operator= would rewrite the node it refers to; reset() rebinds the handle.
  YAML::Node cur;
  cur.reset(root_);
  std::string walked;
  for (size_t i = 0; i + 1 < parts.size(); ++i) {
    walked = child_path(walked, parts[i]);
    YAML::Node next = cur[parts[i]];
    if (!next.IsDefined() || next.IsNull()) {
      cur[parts[i]] = YAML::Node(YAML::NodeType::Map);
      next.reset(cur[parts[i]]);
    } else if (!next.IsMap()) {
      throw Error(where + "'" + walked + "' is " + kind_of(next) + ", not a map");
    }
    cur.reset(next);
  }
  cur[parts.back()] = value;

  // This value replaces whatever an earlier override set at or below the same path.
  for (auto it = overrides_.begin(); it != overrides_.end();) {
    if (it->first == key || it->first.rfind(key + ".", 0) == 0) {
      it = overrides_.erase(it);
    } else {
      ++it;
    }
  }
  overrides_[key] = assignment;
}

void ConfigDoc::apply_overrides(const std::vector<std::string>& assignments) {
  for (const auto& a : assignments) apply_override(a);
}

std::string ConfigDoc::where(const YAML::Node& node, const std::string& path) const {
  const std::string* best = nullptr;
  size_t best_len = 0;
  for (const auto& [p, a] : overrides_) {
    if ((path == p || path.rfind(p + ".", 0) == 0) && (!best || p.size() > best_len)) {
      best = &a;
      best_len = p.size();
    }
  }
  if (best) return kCommandLine + *best + "': ";
  if (node.IsDefined()) {
    const YAML::Mark m = node.Mark();
    if (!m.is_null()) return fmt::format("{}:{}:{}: ", source_, m.line + 1, m.column + 1);
  }
  // A node with no position that an override lies below was created by that override
  // (e.g. `rewards.mu=1` makes a new top-level map 'rewards').
  for (const auto& [p, a] : overrides_)
    if (p.rfind(path + ".", 0) == 0) return kCommandLine + a + "': ";
  return source_ + ": ";
}

// ---------------------------------------------------------------------------------------------
// Validation

Error unknown_key(const ConfigDoc& doc, const YAML::Node& key_node, const std::string& key_path,
                  const std::string& owner, const std::vector<std::string>& known) {
  const std::string key = key_node.Scalar();
  return Error(fmt::format("{}unknown key '{}' in {}{}; known keys: {}",
                           doc.where(key_node, key_path), key, owner, did_you_mean(key, known),
                           known.empty() ? "(none)" : join(known)));
}

void check_unique_keys(const ConfigDoc& doc, const YAML::Node& map, const std::string& path,
                       const std::string& owner) {
  if (!map.IsMap()) return;
  std::set<std::string> seen;
  for (const auto& kv : map)
    if (kv.first.IsScalar() && !seen.insert(kv.first.Scalar()).second)
      throw Error(doc.where(kv.first, child_path(path, kv.first.Scalar())) + "duplicate key '" +
                  kv.first.Scalar() + "' in " + owner);
}

void check_keys(const ConfigDoc& doc, const YAML::Node& map, const std::string& path,
                const std::string& owner, const std::vector<std::string>& known) {
  if (!map.IsMap()) throw Error(doc.where(map, path) + "'" + path + "' must be a map");
  check_unique_keys(doc, map, path, owner);
  for (const auto& kv : map)
    if (std::find(known.begin(), known.end(), kv.first.Scalar()) == known.end())
      throw unknown_key(doc, kv.first, child_path(path, kv.first.Scalar()), owner, known);
}

std::vector<std::string> string_list(const ConfigDoc& doc, const YAML::Node& list,
                                     const std::string& path) {
  std::vector<std::string> out;
  if (!list.IsDefined()) return out;
  if (!list.IsSequence())
    throw Error(doc.where(list, path) + path + " must be a list of key=value");
  for (size_t i = 0; i < list.size(); ++i) {
    if (!list[i].IsScalar())
      throw Error(fmt::format("{}{}[{}] must be a key=value string, got {}",
                              doc.where(list[i], path), path, i, kind_of(list[i])));
    out.push_back(list[i].Scalar());
  }
  return out;
}

std::string resolve_relative(const std::string& base_file, const std::string& path) {
  const fs::path p(path);
  if (p.is_absolute()) return path;
  return (fs::path(base_file).parent_path() / p).lexically_normal().string();
}

Params resolve_params(const ConfigDoc& doc, const YAML::Node& block, const std::string& path,
                      const ParamSpecs& specs, const std::string& owner,
                      const std::vector<std::string>& reserved, const std::string& profile) {
  Params out = Params::defaults(specs, owner, profile);
  if (!block.IsDefined() || block.IsNull()) return out;
  check_map(doc, block, path, "the parameters of " + owner);
  check_unique_keys(doc, block, path, owner);
  std::vector<std::string> known;
  for (const auto& s : specs) known.push_back(s.name);
  known.insert(known.end(), reserved.begin(), reserved.end());  // read by the caller
  for (auto it = block.begin(); it != block.end(); ++it) {
    const YAML::Node key_node = it->first;
    if (!key_node.IsScalar())
      throw Error(doc.where(key_node, path) + "keys of " + owner + " must be names, got " +
                  kind_of(key_node));
    const std::string key = key_node.Scalar();
    const std::string key_path = child_path(path, key);
    if (std::find(reserved.begin(), reserved.end(), key) != reserved.end()) continue;
    auto spec =
        std::find_if(specs.begin(), specs.end(), [&](const ParamSpec& s) { return s.name == key; });
    if (spec == specs.end()) throw unknown_key(doc, key_node, key_path, owner, known);
    ParamValue v;
    const std::string complaint = convert(*spec, it->second, v);
    if (!complaint.empty())
      throw Error(
          fmt::format("{}{} key '{}' {}", doc.where(it->second, key_path), owner, key, complaint));
    out.set(key, std::move(v));
  }
  return out;
}

Scenario resolve_scenario(const ConfigDoc& doc) {
  const YAML::Node root = doc.root();
  const std::string expected_keys = join(kTopLevelKeys);
  if (!root.IsDefined() || root.IsNull())
    throw Error(doc.source() + ":1:1: the scenario is empty; expected a map with keys " +
                expected_keys);
  if (!root.IsMap())
    throw Error(doc.where(root, "") + "a scenario must be a map with keys " + expected_keys +
                ", got " + kind_of(root));
  std::set<std::string> seen;
  for (auto it = root.begin(); it != root.end(); ++it) {
    const std::string key = it->first.IsScalar() ? it->first.Scalar() : kind_of(it->first);
    if (std::find(kTopLevelKeys.begin(), kTopLevelKeys.end(), key) == kTopLevelKeys.end())
      throw Error(fmt::format("{}unknown top-level key '{}'{}; expected: {}",
                              doc.where(it->first, key), key, did_you_mean(key, kTopLevelKeys),
                              expected_keys));
    if (!seen.insert(key).second)
      throw Error(doc.where(it->first, key) + "duplicate top-level key '" + key + "'");
  }
  for (const char* required : {"world", "reward", "tracker", "target"}) {
    if (!seen.count(required))
      throw Error(fmt::format("{}the scenario has no '{}' block; expected keys: {}",
                              doc.where(root, ""), required, expected_keys));
  }

  Scenario s;
  s.source = doc.source();
  Registry& reg = Registry::global();
  s.plugins = load_plugins(doc, root["plugins"]);
  s.profile = resolve_profile(doc, root["profile"]);  // after plugins: they may declare profiles

  const YAML::Node world = root["world"];
  check_map(doc, world, "world", "name: <world> plus its parameters");
  const WorldEntry& we = lookup(doc, reg.worlds, world, "world", "name");
  const std::string world_owner = "world '" + we.name + "'";
  s.world = {we.name,
             resolve_params(doc, world, "world", we.params, world_owner, {"name"}, s.profile)};
  s.world_spec = guarded(doc, world, "world", world_owner, [&] {
    std::unique_ptr<World> w = we.make(s.world.params);
    if (!w) throw Error("its factory returned nothing");
    return w->spec();
  });

  const YAML::Node reward = root["reward"];
  check_map(doc, reward, "reward", "name: <reward> plus its parameters");
  const RewardEntry& re = lookup(doc, reg.rewards, reward, "reward", "name");
  ParamSpecs reward_specs = re.params;
  if (re.adapt_defaults) re.adapt_defaults(s.world_spec, reward_specs);
  s.reward = {re.name, resolve_params(doc, reward, "reward", reward_specs,
                                      "reward '" + re.name + "'", {"name"}, s.profile)};

  for (Role r : kRoles)
    s.agent[r] = resolve_agent(doc, root[role_name(r)], role_name(r), r, s.world_spec, s.profile);

  s.episode = {
      "", resolve_params(doc, root["episode"], "episode", EpisodeRules::specs(s.world_spec.family),
                         "episode", {}, s.profile)};
  return s;
}

Scenario load_scenario(const std::string& path, const std::vector<std::string>& overrides) {
  ConfigDoc doc = ConfigDoc::load_file(path);
  doc.apply_overrides(overrides);
  Scenario s = resolve_scenario(doc);
  s.source = path;
  return s;
}

// ---------------------------------------------------------------------------------------------
// Output

namespace {

YAML::Node emit_agent(const Component& c) {
  YAML::Node agent(YAML::NodeType::Map);
  agent["policy"] = c.name;
  emit_params(agent, c.params, specs_of(Registry::global().policies, c.name));
  if (!c.members.empty()) {
    YAML::Node members(YAML::NodeType::Sequence);
    for (const Component& m : c.members) members.push_back(emit_agent(m));
    agent["members"] = members;
  }
  return agent;
}

}  // namespace

YAML::Node to_yaml(const Scenario& s) {
  Registry& reg = Registry::global();
  YAML::Node root(YAML::NodeType::Map);
  root["profile"] = s.profile;
  YAML::Node world(YAML::NodeType::Map);
  world["name"] = s.world.name;
  emit_params(world, s.world.params, specs_of(reg.worlds, s.world.name));
  root["world"] = world;

  YAML::Node reward(YAML::NodeType::Map);
  reward["name"] = s.reward.name;
  emit_params(reward, s.reward.params, specs_of(reg.rewards, s.reward.name));
  root["reward"] = reward;

  for (Role r : kRoles) root[role_name(r)] = emit_agent(s.agent[r]);

  YAML::Node episode(YAML::NodeType::Map);
  const ParamSpecs episode_specs = EpisodeRules::specs(s.world_spec.family);
  emit_params(episode, s.episode.params, &episode_specs);
  root["episode"] = episode;

  YAML::Node plugins(YAML::NodeType::Sequence);
  for (const auto& p : s.plugins) {
    YAML::Node entry(YAML::NodeType::Map);
    entry["path"] = p.path;
    entry["sha256"] = p.sha256;
    entry.SetStyle(YAML::EmitterStyle::Flow);
    plugins.push_back(entry);
  }
  if (s.plugins.empty()) plugins.SetStyle(YAML::EmitterStyle::Flow);  // "plugins: []"
  root["plugins"] = plugins;
  return root;
}

std::string to_yaml_string(const Scenario& s) {
  YAML::Emitter out;
  out << to_yaml(s);
  return std::string(out.c_str()) + "\n";
}

void write_resolved(const Scenario& s, const std::string& path) {
  std::string text = "# Fully resolved scenario";
  if (!s.source.empty()) text += " (from " + s.source + ")";
  text += "; every parameter, defaults included.\n";
  write_file_atomic(path, text + to_yaml_string(s));
}

// ---------------------------------------------------------------------------------------------
// Construction

namespace {

// `path` names the agent in messages: "tracker", "tracker.members.1".
std::unique_ptr<Policy> build_agent(const Component& c, Role role, const WorldSpec* spec,
                                    const std::string& source, const std::string& path) {
  const PolicyEntry& e = Registry::global().policies.get(c.name);
  const std::string who = path + " policy";
  PolicyContext ctx{spec, role};
  if (e.has_members) {
    for (const Component& m : c.members) ctx.member_labels.push_back(agent_label(m));
    ctx.make_member = [&c, role, spec, &source, &path](size_t i) {
      return build_agent(c.members.at(i), role, spec, source,
                         path + ".members." + std::to_string(i));
    };
  }
  std::unique_ptr<Policy> p;
  try {
    p = e.make(c.params, ctx);
  } catch (const Error& err) {
    // Say which agent of which scenario, unless the message already does.
    const std::string msg = err.what();
    if (msg.find(who) != std::string::npos || msg.rfind(source + ": ", 0) == 0) throw;
    throw Error(fmt::format("{}: {} '{}': {}", source, who, c.name, msg));
  }
  if (!p) throw Error(fmt::format("{} '{}': its factory returned nothing", who, c.name));
  return p;
}

std::unique_ptr<Policy> build_policy(const Scenario& s, Role role, const WorldSpec* spec) {
  return build_agent(s.agent[role], role, spec, s.source, role_name(role));
}

}  // namespace

std::unique_ptr<Policy> make_policy(const Scenario& s, Role role) {
  return build_policy(s, role, &s.world_spec);
}

std::unique_ptr<Match> make_match(const Scenario& s, PerRole<std::unique_ptr<Policy>> replace) {
  Registry& reg = Registry::global();
  std::unique_ptr<World> world = reg.worlds.get(s.world.name).make(s.world.params);
  if (!world) throw Error("world '" + s.world.name + "': its factory returned nothing");
  std::unique_ptr<RewardShape> reward = reg.rewards.get(s.reward.name).make(s.reward.params);
  if (!reward) throw Error("reward '" + s.reward.name + "': its factory returned nothing");
  // Policies may keep the WorldSpec pointer, so it must live as long as the match: the
  // world's own spec does.
  const WorldSpec* spec = &world->spec();
  for (Role r : kRoles)
    if (!replace[r]) replace[r] = build_policy(s, r, spec);
  return std::make_unique<Match>(std::move(world), std::move(reward), std::move(replace.tracker),
                                 std::move(replace.target), EpisodeRules::from(s.episode.params));
}

std::string checkpoint_policy(const std::string& checkpoint_path) {
  if (!fs::exists(checkpoint_path)) throw Error(checkpoint_path + ": no such checkpoint");
  const auto& policies = Registry::global().policies;
  std::vector<std::string> readers;
  for (const auto& name : policies.names()) {
    const PolicyEntry& e = policies.get(name);
    if (!e.reads_checkpoint) continue;
    if (e.reads_checkpoint(checkpoint_path)) return name;
    readers.push_back(name);
  }
  throw Error(
      fmt::format("{}: no registered policy reads this file (policies that play "
                  "checkpoints: {}); load the plugin that wrote it with --plugin",
                  checkpoint_path, readers.empty() ? "none" : join(readers)));
}

std::vector<std::string> with_checkpoint_policies(std::vector<std::string> overrides) {
  for (Role r : kRoles) {
    const std::string ck = std::string(role_name(r)) + ".checkpoint=";
    const std::string pol = std::string(role_name(r)) + ".policy=";
    std::string assignment;
    bool has_policy = false;
    for (const auto& o : overrides) {
      if (o.rfind(ck, 0) == 0) assignment = o;
      has_policy |= o.rfind(pol, 0) == 0;
    }
    if (assignment.size() <= ck.size() || has_policy) continue;
    try {
      overrides.insert(overrides.begin(), pol + checkpoint_policy(assignment.substr(ck.size())));
    } catch (const Error& e) {
      throw Error(fmt::format("command line '{}': {}", assignment, e.what()));
    }
  }
  return overrides;
}

}  // namespace advat

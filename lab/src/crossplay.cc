// `advat crossplay`: every tracker against every target in every scenario, K episodes per
// cell with common random numbers (episode i of every cell plays the same seed, hence the
// same map and starts), cells in parallel and resumable one by one. The payoff table it
// writes is what `advat nash` reads.
#include "advat/lab/crossplay.h"

#include <fmt/format.h>
#include <fmt/ostream.h>
#include <fmt/ranges.h>
#include <fnmatch.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iterator>
#include <mutex>

#include "advat/config.h"
#include "advat/csv.h"
#include "advat/error.h"
#include "advat/evaluate.h"
#include "advat/lab/claim.h"
#include "advat/lab/stats.h"
#include "advat/metrics.h"
#include "advat/parallel.h"
#include "advat/registry.h"
#include "advat/text_table.h"

namespace advat::lab {
namespace fs = std::filesystem;
namespace {

const std::vector<std::string> kEpisodeHeader = {
    "tracker", "target", "scenario", "episode", "tracker_return", "target_return", "penalty", "el",
    "success",
    // What played the episode for a mixture agent (Policy::played), else empty.
    "tracker_member", "target_member"};
// The per-episode numbers averaged into payoff.csv, in its column order.
constexpr const char* kCellMetrics[] = {"tracker_return", "target_return", "penalty", "el"};

using Agent = CrossplayAgent;
using Setting = CrossplaySetting;
struct Cell {
  size_t setting, tracker, target;
  std::string dir;
  Scenario scenario;
};

YAML::Node nonempty_list(const ConfigDoc& doc, const YAML::Node& n, const std::string& key,
                         const char* what) {
  if (!n.IsDefined() || !n.IsSequence() || n.size() == 0)
    throw Error(doc.where(n.IsDefined() ? n : doc.root(), key) +
                fmt::format("'{}' must be a non-empty list of {}", key, what));
  return n;
}

// Checkpoints matching a file-name pattern (snapshots/*.ckpt), sorted.
std::vector<std::string> expand_glob(const std::string& pattern, const std::string& where) {
  if (pattern.find_first_of("*?[") == std::string::npos) return {pattern};
  const fs::path p(pattern);
  std::vector<std::string> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(p.parent_path(), ec))
    if (::fnmatch(p.filename().c_str(), e.path().filename().c_str(), 0) == 0)
      out.push_back(e.path().string());
  if (out.empty()) throw Error(fmt::format("{}no checkpoint matches '{}'", where, pattern));
  std::sort(out.begin(), out.end());
  return out;
}

// A member block of a composite entry as the scenario will read it: a relative checkpoint
// made relative to the config file, and a checkpoint without a policy given the policy that
// reads it; nested members likewise.
YAML::Node member_block(const ConfigDoc& doc, const YAML::Node& m, const std::string& path) {
  if (!m.IsMap())
    throw Error(doc.where(m, path) + path + " must be a policy block {policy: ..., ...}");
  // A misspelt policy here, not in a cell's `role=BLOCK` override that names no line.
  if (m["policy"].IsDefined()) {
    const auto& policies = Registry::global().policies;
    const std::string name = m["policy"].IsScalar() ? m["policy"].Scalar() : "";
    if (!policies.has(name))
      throw Error(fmt::format(
          "{}unknown policy '{}'{}; known: {}", doc.where(m["policy"], path + ".policy"), name,
          did_you_mean(name, policies.names()), fmt::join(policies.names(), ", ")));
  }
  YAML::Node out = YAML::Clone(m);
  if (m["checkpoint"].IsDefined() && m["checkpoint"].IsScalar()) {
    const std::string f = resolve_relative(doc.source(), m["checkpoint"].Scalar());
    out["checkpoint"] = f;
    if (!m["policy"].IsDefined()) {
      try {
        out["policy"] = checkpoint_policy(f);
      } catch (const Error& e) {
        throw Error(doc.where(m["checkpoint"], path + ".checkpoint") + e.what());
      }
    }
  }
  if (m["members"].IsDefined() && m["members"].IsSequence())
    for (size_t i = 0; i < m["members"].size(); ++i)
      out["members"][i] =
          member_block(doc, m["members"][i], fmt::format("{}.members[{}]", path, i));
  return out;
}

// An entry whose policy is made of policies (a mixture): its parameters and `members:` are
// written inline, so the agent is the whole block as one `role=` override. Its `label` is
// also the policy's label parameter when it has one (the name in eval.csv's member column).
Agent composite_agent(const ConfigDoc& doc, const YAML::Node& entry, const std::string& path,
                      const std::string& role, const PolicyEntry& e) {
  ParamSpecs specs = e.params;
  for (const char* key : {"label", "checkpoint"})
    if (std::none_of(specs.begin(), specs.end(), [&](const ParamSpec& s) { return s.name == key; }))
      specs.push_back(ParamSpec::String(key, "", ""));
  check_keys(doc, entry, path, path, [&] {
    std::vector<std::string> known = {"policy", "members", "overrides"};
    for (const auto& s : specs) known.push_back(s.name);
    return known;
  }());
  const YAML::Node label = entry["label"];
  if (!label.IsDefined() || !label.IsScalar() || label.Scalar().empty())
    throw Error(doc.where(entry, path) + path + ".label is required");
  if (entry["checkpoint"].IsDefined())
    throw Error(
        doc.where(entry["checkpoint"], path + ".checkpoint") +
        fmt::format("a '{}' entry takes no checkpoint; give its members checkpoints", e.name));
  const YAML::Node members = entry["members"];
  if (!members.IsDefined() || !members.IsSequence() || members.size() == 0)
    throw Error(doc.where(members.IsDefined() ? members : entry, path + ".members") +
                fmt::format("{}: policy '{}' needs members:, a non-empty list of policy blocks",
                            path, e.name));
  // The composite's own check (a mixture: one weight per member) at the entry's line.
  if (e.check) {
    const Params p =
        resolve_params(doc, entry, path, e.params, fmt::format("{} '{}'", path, e.name),
                       {"policy", "members", "overrides", "label", "checkpoint"});
    try {
      e.check(p, members.size());
    } catch (const Error& err) {
      throw Error(doc.where(entry, path) + path + ": " + err.what());
    }
  }
  YAML::Node block(YAML::NodeType::Map);
  for (const auto& kv : entry) {
    const std::string key = kv.first.Scalar();
    if (key == "overrides" || key == "members") continue;
    if (key == "label" && std::none_of(e.params.begin(), e.params.end(),
                                       [](const ParamSpec& s) { return s.name == "label"; }))
      continue;
    block[key] = YAML::Clone(kv.second);
  }
  YAML::Node list(YAML::NodeType::Sequence);
  for (size_t i = 0; i < members.size(); ++i)
    list.push_back(member_block(doc, members[i], fmt::format("{}.members[{}]", path, i)));
  block["members"] = list;
  Agent a{label.Scalar(), {agent_override(role, block)}};
  for (const auto& o : string_list(doc, entry["overrides"], path + ".overrides"))
    a.overrides.push_back(role + "." + o);
  return a;
}

}  // namespace

std::string agent_override(const std::string& role, const YAML::Node& block) {
  YAML::Emitter y;
  y.SetMapFormat(YAML::Flow);
  y.SetSeqFormat(YAML::Flow);
  y << block;
  return role + "=" + y.c_str();
}

// trackers: / targets: entries {label, policy, checkpoint, overrides}; a checkpoint pattern
// gives one agent per matching file, labelled label@stem. An entry whose policy has members
// (a mixture) takes them and the policy's parameters inline.
std::vector<Agent> read_crossplay_agents(const ConfigDoc& doc, const std::string& role) {
  const std::string key = role + "s";
  const YAML::Node list = nonempty_list(doc, doc.root()[key], key, "{label, policy, checkpoint}");
  std::vector<Agent> out;
  for (size_t i = 0; i < list.size(); ++i) {
    const std::string path = fmt::format("{}[{}]", key, i);
    const YAML::Node policy_name =
        list[i].IsMap() && list[i]["policy"].IsDefined() ? list[i]["policy"] : YAML::Node();
    // With `members:` inline (without, its members may still come as `overrides:`).
    if (policy_name.IsScalar() && Registry::global().policies.has(policy_name.Scalar()) &&
        Registry::global().policies.get(policy_name.Scalar()).has_members &&
        list[i]["members"].IsDefined()) {
      Agent a = composite_agent(doc, list[i], path, role,
                                Registry::global().policies.get(policy_name.Scalar()));
      for (const auto& b : out)
        if (b.label == a.label)
          throw Error(doc.where(list[i], path) +
                      fmt::format("duplicated {} label '{}'", role, a.label));
      out.push_back(std::move(a));
      continue;
    }
    const Params p = resolve_params(
        doc, list[i], path,
        {ParamSpec::String("label", "", "name in the tables (required)"),
         ParamSpec::String("policy", "", "policy; default: the one that reads the checkpoint"),
         ParamSpec::String("checkpoint", "",
                           "a trained agent's checkpoint; may be a file pattern")},
        path, {"overrides"});
    const std::string label = p.get_string("label");
    if (label.empty()) throw Error(doc.where(list[i], path) + path + ".label is required");
    std::string policy = p.get_string("policy");
    const std::string ckpt = p.get_string("checkpoint");
    if (policy.empty() && ckpt.empty())
      throw Error(doc.where(list[i], path) + path + " needs a policy or a checkpoint");
    std::vector<std::string> extra;
    for (const auto& o : string_list(doc, list[i]["overrides"], path + ".overrides"))
      extra.push_back(role + "." + o);
    const auto files = ckpt.empty() ? std::vector<std::string>{""}
                                    : expand_glob(resolve_relative(doc.source(), ckpt),
                                                  doc.where(list[i]["checkpoint"], path));
    for (const auto& f : files) {
      // A checkpoint without a policy is played by the policy that reads it.
      Agent a{files.size() > 1 ? label + "@" + fs::path(f).stem().string() : label,
              {role + ".policy=" + (policy.empty() ? checkpoint_policy(f) : policy)}};
      if (!f.empty()) a.overrides.push_back(role + ".checkpoint=" + f);
      a.overrides.insert(a.overrides.end(), extra.begin(), extra.end());
      for (const auto& b : out)
        if (b.label == a.label)
          throw Error(doc.where(list[i], path) +
                      fmt::format("duplicated {} label '{}'", role, a.label));
      out.push_back(std::move(a));
    }
  }
  return out;
}

namespace {

std::vector<Setting> read_settings(const ConfigDoc& doc) {
  const YAML::Node& list =
      nonempty_list(doc, doc.root()["scenarios"], "scenarios", "{label, scenario}");
  std::vector<Setting> out;
  for (size_t i = 0; i < list.size(); ++i) {
    const std::string path = fmt::format("scenarios[{}]", i);
    const Params p = resolve_params(
        doc, list[i], path,
        {ParamSpec::String("label", "", "name in the tables (default: the file's stem)"),
         ParamSpec::String("scenario", "", "scenario file (required)")},
        path, {"overrides"});
    if (p.get_string("scenario").empty())
      throw Error(doc.where(list[i], path) + path + ".scenario is required");
    Setting s{p.get_string("label"), resolve_relative(doc.source(), p.get_string("scenario")),
              string_list(doc, list[i]["overrides"], path + ".overrides")};
    if (s.label.empty()) s.label = fs::path(s.scenario).stem().string();
    out.push_back(std::move(s));
  }
  return out;
}

std::string cell_rows_path(const Cell& c) { return (fs::path(c.dir) / "episodes.csv").string(); }
std::string cell_done_path(const Cell& c) { return (fs::path(c.dir) / "done").string(); }

void play_cell(const Cell& c, const std::vector<std::string>& labels, int episodes, uint64_t seed) {
  make_dirs(c.dir);
  {
    CsvWriter w(cell_rows_path(c), kEpisodeHeader);
    play_episodes(c.scenario, episodes, seed, [&](int ep, const Match& m, const EpisodeStats& e) {
      w.row() << labels[0] << labels[1] << labels[2] << ep << e.tracker_return << e.target_return
              << e.penalty << e.length << e.success << m.policy(Role::kTracker).played()
              << m.policy(Role::kTarget).played();
    });
  }
  write_file_atomic(cell_done_path(c), "done\n");
}

// Runs every cell not yet done, `jobs` at a time; rethrows the first failure.
void play_cells(const std::vector<Cell>& cells, const std::vector<std::vector<std::string>>& labels,
                int episodes, uint64_t seed, int jobs, std::ostream& log) {
  std::mutex print_mu;
  for_each_index(cells.size(), jobs, [&](size_t i) {
    if (fs::exists(cell_done_path(cells[i]))) return;
    play_cell(cells[i], labels[i], episodes, seed);
    std::lock_guard<std::mutex> lock(print_mu);
    fmt::print(log, "cell {}/{}: {} vs {} in {} done\n", i + 1, cells.size(), labels[i][0],
               labels[i][1], labels[i][2]);
    log.flush();
  });
}

}  // namespace

ParamSpecs crossplay_params() {
  return {ParamSpec::Int("episodes", 100, 1, 1000000, "episodes per cell"),
          ParamSpec::Int("seed", 1, 0, int64_t(1) << 62,
                         "episode i of every cell plays derive_seed(seed, i)"),
          ParamSpec::String("description", "", "free text")};
}

CrossplaySpec read_crossplay_spec(const ConfigDoc& doc, const Params& top) {
  CrossplaySpec spec;
  spec.episodes = int(top.get_int("episodes"));
  spec.seed = uint64_t(top.get_int("seed"));
  spec.settings = read_settings(doc);
  spec.trackers = read_crossplay_agents(doc, "tracker");
  spec.targets = read_crossplay_agents(doc, "target");
  return spec;
}

namespace {

// Every cell's scenario, in config order; every agent and every scenario is built once
// (checkpoints loaded), so that a missing or incompatible checkpoint fails before anything
// is written.
std::vector<Cell> build_cells(const CrossplaySpec& spec, const std::string& out,
                              std::vector<std::vector<std::string>>& labels) {
  const auto& settings = spec.settings;
  const auto &trackers = spec.trackers, &targets = spec.targets;
  std::vector<Cell> cells;
  labels.clear();
  for (size_t s = 0; s < settings.size(); ++s)
    for (size_t i = 0; i < trackers.size(); ++i)
      for (size_t j = 0; j < targets.size(); ++j) {
        std::vector<std::string> ov = settings[s].overrides;
        ov.insert(ov.end(), trackers[i].overrides.begin(), trackers[i].overrides.end());
        ov.insert(ov.end(), targets[j].overrides.begin(), targets[j].overrides.end());
        cells.push_back({s, i, j,
                         (fs::path(out) / "cells" / fmt::format("{}_{}_{}", s, i, j)).string(),
                         load_scenario(settings[s].scenario, ov)});
        labels.push_back({trackers[i].label, targets[j].label, settings[s].label});
        if ((s == 0 && (i == 0 || j == 0)) || (i == 0 && j == 0)) make_match(cells.back().scenario);
      }
  return cells;
}

}  // namespace

void check_crossplay(const CrossplaySpec& spec) {
  std::vector<std::vector<std::string>> labels;
  build_cells(spec, "", labels);
}

void run_crossplay(const CrossplayOptions& o, std::ostream& log) {
  const std::string& config = o.config;
  const std::vector<std::string>& overrides = o.overrides;
  ConfigDoc doc = ConfigDoc::load_file(config);
  doc.apply_overrides(overrides);
  const Params top = resolve_params(doc, doc.root(), "crossplay", crossplay_params(),
                                    "crossplay config", {"trackers", "targets", "scenarios"});
  run_crossplay_spec(read_crossplay_spec(doc, top), o.out, o.jobs, log);
  fmt::print(log,
             "\nresults in {0}/crossplay.csv (episodes) and {0}/payoff.csv (cells); "
             "advat nash {0}/payoff.csv --where scenario=... solves the meta-game\n",
             o.out);
}

std::vector<CrossplayCell> run_crossplay_spec(const CrossplaySpec& spec, const std::string& out,
                                              int jobs, std::ostream& log) {
  const int episodes = spec.episodes;
  const uint64_t seed = spec.seed;
  std::vector<std::vector<std::string>> labels;
  const std::vector<Cell> cells = build_cells(spec, out, labels);

  // The resolved cell list: a resumed crossplay must be the same one.
  YAML::Emitter y;
  y << YAML::BeginMap << YAML::Key << "episodes" << YAML::Value << episodes << YAML::Key << "seed"
    << YAML::Value << seed << YAML::Key << "cells" << YAML::Value << YAML::BeginSeq;
  for (size_t c = 0; c < cells.size(); ++c)
    y << YAML::BeginMap << YAML::Key << "tracker" << YAML::Value << labels[c][0] << YAML::Key
      << "target" << YAML::Value << labels[c][1] << YAML::Key << "scenario" << YAML::Value
      << labels[c][2] << YAML::Key << "resolved" << YAML::Value << to_yaml(cells[c].scenario)
      << YAML::EndMap;
  y << YAML::EndSeq << YAML::EndMap;
  const std::string resolved = std::string(y.c_str()) + "\n";
  const fs::path record = fs::path(out) / "resolved.yaml";
  if (fs::exists(record)) {
    if (read_file(record.string()) != resolved)
      throw Error(
          fmt::format("{}: holds a crossplay of other cells or settings; use another --out", out));
  }
  make_dirs(out);
  write_file_atomic(record.string(), resolved);

  size_t done = 0;
  for (const auto& c : cells) done += fs::exists(cell_done_path(c));
  fmt::print(log,
             "crossplay: {} trackers x {} targets x {} scenarios = {} cells of {} episodes; {} "
             "done before, {} jobs\n",
             spec.trackers.size(), spec.targets.size(), spec.settings.size(), cells.size(),
             episodes, done, jobs);
  log.flush();
  // This process owns every cell it will play: a second crossplay into `out` refuses, naming
  // it, before anything is played twice.
  std::vector<DirectoryClaim> claims;
  for (const auto& c : cells)
    if (!fs::exists(cell_done_path(c))) claims.push_back(claim_directory(c.dir));
  play_cells(cells, labels, episodes, seed, jobs, log);

  // Gather the cells in config order. One process writes the tables: a second crossplay
  // that finds every cell done refuses while this one is at it.
  const DirectoryClaim tables_claim = claim_directory(out);
  CsvWriter all((fs::path(out) / "crossplay.csv").string(), kEpisodeHeader);
  CsvWriter pay((fs::path(out) / "payoff.csv").string(),
                {"tracker", "target", "scenario", "n", "ar_mean", "ar_sd", "ar_se",
                 "target_return_mean", "target_return_sd", "target_return_se", "penalty_mean",
                 "penalty_sd", "penalty_se", "el_mean", "el_sd", "el_se"});
  // Printed once every cell is read, with columns as wide as the longest label.
  TextTable printed{{"scenario", "tracker", "target", "AR ± se", "target ± se", "EL ± se"},
                    {false, false, false, true, true, true}, {}};
  std::vector<CrossplayCell> result;
  for (size_t c = 0; c < cells.size(); ++c) {
    const auto rows = read_csv(cell_rows_path(cells[c]));
    if (rows.empty() || rows[0] != kEpisodeHeader || int(rows.size()) != episodes + 1)
      throw Error(cell_rows_path(cells[c]) +
                  ": not a finished cell; delete its directory to replay it");
    constexpr size_t kMetrics = std::size(kCellMetrics);
    size_t column[kMetrics];
    for (size_t k = 0; k < kMetrics; ++k)
      column[k] = size_t(std::find(kEpisodeHeader.begin(), kEpisodeHeader.end(), kCellMetrics[k]) -
                         kEpisodeHeader.begin());
    SampleMoments m[kMetrics];
    for (size_t r = 1; r < rows.size(); ++r) {
      all.write(rows[r]);
      for (size_t k = 0; k < kMetrics; ++k) m[k].s.add(std::stod(rows[r][column[k]]));
    }
    result.push_back({labels[c][0], labels[c][1], labels[c][2], episodes, m[0].s.mean(), m[0].se(),
                      m[1].s.mean(), m[3].s.mean()});
    auto row = pay.row();
    row << labels[c][0] << labels[c][1] << labels[c][2] << episodes;
    for (const auto& x : m) row << x.s.mean() << x.sd() << x.se();
    printed.rows.push_back({labels[c][2], labels[c][0], labels[c][1],
                            fmt::format("{:.1f} ± {:.1f}", m[0].s.mean(), m[0].se()),
                            fmt::format("{:.1f} ± {:.1f}", m[1].s.mean(), m[1].se()),
                            fmt::format("{:.0f} ± {:.0f}", m[3].s.mean(), m[3].se())});
  }
  fmt::print(log, "\n{}", printed.str());
  return result;
}

}  // namespace advat::lab

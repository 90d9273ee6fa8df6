// Evaluation as in the paper's Table 1: N episodes per setting, AR / EL mean and std and the
// success rate, one CSV row per episode (eval.csv) and per setting (summary.csv).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "advat/config.h"
#include "advat/metrics.h"

namespace advat {

struct SettingResult {
  std::string scenario, world, map_kind, tracker, target;
  EvalSummary stats;
};

// Plays `episodes` episodes of every scenario; episode i of every scenario uses the seed
// derive_seed(seed, i), so all settings meet the same maps and starts. Writes
// out_dir/eval.csv (each row flushed as its episode ends) and, at the end,
// out_dir/summary.csv; returns one result per (scenario, map kind).
std::vector<SettingResult> evaluate(const std::vector<Scenario>& scenarios, int episodes,
                                    uint64_t seed, const std::string& out_dir);
// The episode loop of evaluate(), for one scenario: episode i plays the seed
// derive_seed(seed, i); `on_episode` sees each episode as it ends, with its match (for the
// world's map kind).
using EpisodeCallback = std::function<void(int episode, const Match& m, const EpisodeStats& e)>;
void play_episodes(const Scenario& s, int episodes, uint64_t seed,
                   const EpisodeCallback& on_episode);
// Prints the results as a Table-1-like text table.
void print_summary(const std::vector<SettingResult>& results);

// The name result tables give an agent: its `label` parameter if set, else its policy.
std::string agent_label(const Component& agent);
std::string scenario_label(const Scenario& s);

// Creates a directory (and parents); throws advat::Error naming it on failure.
void make_dirs(const std::string& dir);

}  // namespace advat

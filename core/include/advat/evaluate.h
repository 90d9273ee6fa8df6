// Evaluation as in the paper's Table 1: N episodes per setting, AR / EL mean and std and the
// success rate, one CSV row per episode (eval.csv) and per setting (summary.csv).
#pragma once

#include <functional>
#include <iostream>
#include <ostream>
#include <string>
#include <vector>

#include "advat/config.h"
#include "advat/metrics.h"

namespace advat {

struct SettingResult {
  std::string scenario, world, map_kind, tracker, target;
  EvalSummary stats;
  std::vector<EpisodeStats> episodes;  // in the order played
};

struct EvaluateOptions {
  // Scenarios played at once, one thread each. A scenario's episodes always play in order on
  // one thread and the files are gathered in scenario order, so no result depends on it.
  int jobs = 1;
  // Continue an earlier evaluation into the same out_dir: a scenario it finished with the
  // same inputs (resolved scenario, the contents of every file it names, episodes, seed and
  // build) is read back instead of played. A stop request (training_stop_requested():
  // Ctrl-C, --time-limit) then ends the evaluation between episodes with TrainingStopped,
  // every finished scenario kept.
  bool resume = false;
  bool progress = false;  // print a line as each scenario finishes ("evaluated i/n: ...")
  // Where those lines go: the caller's stream (a program's log, Python's writer); null is the
  // process's standard output.
  std::ostream* log = nullptr;
};

// Plays `episodes` episodes of every scenario; episode i of every scenario uses the seed
// derive_seed(seed, i), so all settings meet the same maps and starts. Scenario k's rows go
// to out_dir/settings/<k>/episodes.csv (each flushed as its episode ends; a file `done`
// beside it once all are played, and inputs.yaml, what they depend on). When every scenario
// is done, writes out_dir/eval.csv (all rows, in scenario order) and out_dir/summary.csv;
// returns one result per (scenario, map kind).
std::vector<SettingResult> evaluate(const std::vector<Scenario>& scenarios, int episodes,
                                    uint64_t seed, const std::string& out_dir,
                                    const EvaluateOptions& options = {});
// An evaluation's results read back from its eval.csv (what `advat combine` rebuilds the
// tables of a whole experiment from): one per (scenario, map kind), in the order of their first
// rows, the episodes in file order. Throws advat::Error naming file and line.
std::vector<SettingResult> read_eval_results(const std::string& eval_csv);
// The episode loop of evaluate(), for one scenario: episode i plays the seed
// derive_seed(seed, i); `on_episode` sees each episode as it ends, with its match (for the
// world's map kind). If `stop` is given and returns true before an episode, the loop ends
// there; returns whether every episode was played.
using EpisodeCallback = std::function<void(int episode, const Match& m, const EpisodeStats& e)>;
bool play_episodes(const Scenario& s, int episodes, uint64_t seed,
                   const EpisodeCallback& on_episode, const std::function<bool()>& stop = {});
// Prints the results as a Table-1-like text table on `out`.
void print_summary(const std::vector<SettingResult>& results, std::ostream& out = std::cout);

// The name result tables give an agent: its `label` parameter if set, else its policy.
std::string agent_label(const Component& agent);
std::string scenario_label(const Scenario& s);

// Creates a directory (and parents); throws advat::Error naming it on failure.
void make_dirs(const std::string& dir);

}  // namespace advat

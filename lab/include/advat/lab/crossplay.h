// Cross-play (`advat crossplay`, shared with `advat exploit`): every tracker against every
// target in every scenario, K episodes per cell with common random numbers (episode i of
// every cell plays the same seed, hence the same map and starts), cells in parallel and
// resumable one by one, into crossplay.csv and payoff.csv (what `advat nash` reads).
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include "advat/config.h"
#include "advat/params.h"

namespace advat::lab {

struct CrossplayAgent {
  std::string label;
  // role.key=value, role.policy first; or role=BLOCK (a mixture entry's whole policy block,
  // agent_override), then role.key=value
  std::vector<std::string> overrides;
};
// "role=BLOCK": a whole policy block as one override, in flow YAML.
std::string agent_override(const std::string& role, const YAML::Node& block);
struct CrossplaySetting {
  std::string label, scenario;
  std::vector<std::string> overrides;
};
struct CrossplaySpec {
  int episodes = 100;
  uint64_t seed = 1;
  std::vector<CrossplaySetting> settings;
  std::vector<CrossplayAgent> trackers, targets;
};

// The top-level parameters of a crossplay config: episodes, seed, description.
ParamSpecs crossplay_params();
// `scenarios:`, `trackers:` and `targets:` of `doc` (paths relative to it, checkpoint
// patterns expanded); episodes and seed from `top`, resolved with crossplay_params().
CrossplaySpec read_crossplay_spec(const ConfigDoc& doc, const Params& top);
// `trackers:` or `targets:` alone (`role` is "tracker" or "target").
std::vector<CrossplayAgent> read_crossplay_agents(const ConfigDoc& doc, const std::string& role);

// One cell of payoff.csv.
struct CrossplayCell {
  std::string tracker, target, scenario;
  int n = 0;
  double ar_mean = 0, ar_se = 0, target_return_mean = 0, el_mean = 0;
};
// Builds every cell's scenario and loads every agent once, so that a bad entry or a
// missing checkpoint fails before anything runs. Throws advat::Error.
void check_crossplay(const CrossplaySpec& spec);
// Plays every cell not yet done in `out` (`jobs` at a time), then writes out/crossplay.csv
// and out/payoff.csv and prints the table on `log`. Returns the cells in config order:
// scenario, tracker, target.
std::vector<CrossplayCell> run_crossplay_spec(const CrossplaySpec& spec, const std::string& out,
                                              int jobs, std::ostream& log);

struct CrossplayOptions {
  std::string config;                  // a crossplay config
  std::vector<std::string> overrides;  // key.path=value, applied to it
  std::string out = "runs/crossplay";
  int jobs = 1;  // cells played at once
};
// `advat crossplay`: reads the config and runs it into o.out.
void run_crossplay(const CrossplayOptions& o, std::ostream& log);

}  // namespace advat::lab

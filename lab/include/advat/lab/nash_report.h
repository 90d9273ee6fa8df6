// `advat nash`: the Nash equilibria of a trackers x targets meta-game read from a payoff
// table, certified, with an optional bootstrap interval from per-episode results.
#pragma once

#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

namespace advat::lab {

struct NashOptions {
  std::string payoff, out = "runs/nash", metric = "ar", game = "zero-sum";
  std::string target_metric = "target_return", episodes_csv;
  std::vector<std::string> where;  // COLUMN=VALUE row filters
  int bootstrap = 0;
  uint64_t seed = 1;
};
// Solves the game, writes o.out/nash.csv, value.csv and command.yaml and prints them on `log`.
// Returns whether every equilibrium found is certified (false also when none was found).
bool run_nash(const NashOptions& o, std::ostream& log);

}  // namespace advat::lab

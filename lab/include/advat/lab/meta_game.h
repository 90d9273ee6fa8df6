// The meta-game of a population of trackers and targets: payoff matrices read from a CSV
// table of cells (payoff.csv, summary.csv) or of episodes (crossplay.csv, eval.csv), by
// column name. Rows are trackers, columns targets; the tracker maximises.
#pragma once

#include <Eigen/Dense>
#include <string>
#include <utility>
#include <vector>

namespace advat::lab {

struct MetaGame {
  std::vector<std::string> trackers, targets;
  Eigen::MatrixXd tracker_payoff;  // trackers x targets
  Eigen::MatrixXd target_payoff;   // the target's own payoff; empty when not read (zero-sum)
};

// Which columns and rows of a table make the game.
struct TableQuery {
  std::string metric = "ar";  // the tracker's payoff: `<metric>_mean` (or `<metric>`)
  std::string target_metric;  // non-empty: the target's payoff column, read likewise
  std::vector<std::pair<std::string, std::string>> where;  // keep rows with column == value
};

// A table with one row per (tracker, target) cell and the columns `tracker`, `target`,
// `<metric>_mean` (and `<target_metric>_mean`). Every cell must be present exactly once with
// a finite number, and the game must have more than one cell. Throws advat::Error naming
// the file and line.
MetaGame load_payoff_table(const std::string& path, const TableQuery& q);

// Per-episode payoffs: episodes[k] is the trackers x targets matrix of the k-th episode
// index (the same index, hence the same seeds, in every cell).
struct EpisodeGame {
  std::vector<std::string> trackers, targets;
  std::vector<long long> episode_ids;
  std::vector<Eigen::MatrixXd> episodes;
  Eigen::MatrixXd mean() const;
};

// A table with one row per episode: `tracker`, `target`, `episode` and the metric column
// `<metric>` (for `ar` also `tracker_return`). Every cell must hold the same episode indices.
EpisodeGame load_episode_table(const std::string& path, const TableQuery& q);

// "a, b, c": a short human list for messages.
std::string join_names(const std::vector<std::string>& names);

}  // namespace advat::lab

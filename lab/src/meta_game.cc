#include "advat/lab/meta_game.h"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <set>

#include "advat/csv.h"
#include "advat/error.h"

namespace advat::lab {
namespace {

// A CSV file with its rows filtered by a query.
class Table : public CsvTable {
 public:
  Table(const std::string& path, const TableQuery& q) : CsvTable(path) {
    for (const auto& [col, value] : q.where) {
      const size_t c = column(col, "in --where");
      for (size_t r = 1; r < size(); ++r)
        if (field(r, c) != value) excluded_.insert(r);
    }
  }

  // Data rows kept by the query, as row indices.
  std::vector<size_t> kept() const {
    std::vector<size_t> out;
    for (size_t r = 1; r < size(); ++r)
      if (!excluded_.count(r)) out.push_back(r);
    if (out.empty())
      throw Error(path() + (size() == 1 ? ": no data rows" : ": no row matches --where"));
    return out;
  }

 private:
  std::set<size_t> excluded_;
};

int index_of(std::vector<std::string>& names, const std::string& n) {
  const auto it = std::find(names.begin(), names.end(), n);
  if (it != names.end()) return int(it - names.begin());
  names.push_back(n);
  return int(names.size()) - 1;
}

// Strategies in order of first appearance, and each kept row's (tracker, target) index.
struct Cells {
  std::vector<std::string> trackers, targets;
  std::vector<std::pair<int, int>> of_row;
};

Cells read_cells(const Table& t, const std::vector<size_t>& rows) {
  const size_t tc = t.column("tracker", "the row strategy"),
               gc = t.column("target", "the column strategy");
  Cells c;
  for (size_t r : rows) {
    const std::string &tr = t.field(r, tc), &tg = t.field(r, gc);
    if (tr.empty() || tg.empty()) throw Error(t.where(r) + ": empty tracker or target name");
    c.of_row.emplace_back(index_of(c.trackers, tr), index_of(c.targets, tg));
  }
  if (c.trackers.size() * c.targets.size() < 2)
    throw Error(
        fmt::format("{}: one strategy only ({} vs {}): the meta-game needs at least two "
                    "trackers or two targets",
                    t.path(), c.trackers[0], c.targets[0]));
  return c;
}

void require_complete(const Table& t, const Cells& c, const std::vector<std::vector<int>>& count,
                      const char* what) {
  for (size_t i = 0; i < c.trackers.size(); ++i)
    for (size_t j = 0; j < c.targets.size(); ++j)
      if (count[i][j] == 0)
        throw Error(
            fmt::format("{}: missing cell tracker '{}' x target '{}' (every tracker must "
                        "meet every target{})",
                        t.path(), c.trackers[i], c.targets[j], what));
}

}  // namespace

std::string join_names(const std::vector<std::string>& names) {
  return fmt::format("{}", fmt::join(names, ", "));
}

MetaGame load_payoff_table(const std::string& path, const TableQuery& q) {
  const Table t(path, q);
  const auto rows = t.kept();
  const Cells c = read_cells(t, rows);
  const std::string why = "the tracker's payoff, --metric " + q.metric;
  const size_t mc = t.any_column({q.metric + "_mean", q.metric}, why);
  const bool general = !q.target_metric.empty();
  const size_t bc = general ? t.any_column({q.target_metric + "_mean", q.target_metric},
                                           "the target's payoff in a general-sum game")
                            : 0;
  MetaGame g{c.trackers, c.targets, Eigen::MatrixXd(c.trackers.size(), c.targets.size()), {}};
  if (general) g.target_payoff.resize(g.tracker_payoff.rows(), g.tracker_payoff.cols());
  std::vector<std::vector<int>> seen(c.trackers.size(), std::vector<int>(c.targets.size(), 0));
  for (size_t k = 0; k < rows.size(); ++k) {
    const auto [i, j] = c.of_row[k];
    if (seen[i][j]++)
      throw Error(
          fmt::format("{}: duplicated cell tracker '{}' x target '{}' (use --where to "
                      "pick one scenario)",
                      t.where(rows[k]), c.trackers[i], c.targets[j]));
    g.tracker_payoff(i, j) = t.number(rows[k], mc);
    if (general) g.target_payoff(i, j) = t.number(rows[k], bc);
  }
  require_complete(t, c, seen, "");
  return g;
}

Eigen::MatrixXd EpisodeGame::mean() const {
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(trackers.size(), targets.size());
  for (const auto& e : episodes) m += e;
  return m / double(episodes.size());
}

EpisodeGame load_episode_table(const std::string& path, const TableQuery& q) {
  const Table t(path, q);
  const auto rows = t.kept();
  const Cells c = read_cells(t, rows);
  const size_t ec = t.column("episode", "the episode index of a per-episode table");
  std::vector<std::string> names = {q.metric};
  if (q.metric == "ar") names.push_back("tracker_return");
  const size_t mc = t.any_column(names, "the tracker's per-episode payoff, --metric " + q.metric);

  // cell -> episode id -> value
  std::vector<std::vector<std::map<long long, double>>> cells(
      c.trackers.size(), std::vector<std::map<long long, double>>(c.targets.size()));
  for (size_t k = 0; k < rows.size(); ++k) {
    const auto [i, j] = c.of_row[k];
    const long long e = t.integer(rows[k], ec);
    if (!cells[i][j].emplace(e, t.number(rows[k], mc)).second)
      throw Error(
          fmt::format("{}: duplicated episode {} of tracker '{}' x target '{}' (use "
                      "--where to pick one scenario)",
                      t.where(rows[k]), e, c.trackers[i], c.targets[j]));
  }
  std::vector<std::vector<int>> count(c.trackers.size(), std::vector<int>(c.targets.size()));
  for (size_t i = 0; i < c.trackers.size(); ++i)
    for (size_t j = 0; j < c.targets.size(); ++j) count[i][j] = int(cells[i][j].size());
  require_complete(t, c, count, " in the same episodes");

  EpisodeGame g{c.trackers, c.targets, {}, {}};
  for (const auto& [e, v] : cells[0][0]) g.episode_ids.push_back(e);
  for (size_t i = 0; i < c.trackers.size(); ++i)
    for (size_t j = 0; j < c.targets.size(); ++j) {
      std::vector<long long> ids;
      for (const auto& [e, v] : cells[i][j]) ids.push_back(e);
      if (ids != g.episode_ids)
        throw Error(fmt::format(
            "{}: tracker '{}' x target '{}' has episodes {}..{} ({}), but "
            "tracker '{}' x target '{}' has {}..{} ({}): bootstrap needs the "
            "same episodes in every cell",
            path, c.trackers[i], c.targets[j], ids.front(), ids.back(), ids.size(), c.trackers[0],
            c.targets[0], g.episode_ids.front(), g.episode_ids.back(), g.episode_ids.size()));
    }
  for (long long e : g.episode_ids) {
    Eigen::MatrixXd m(c.trackers.size(), c.targets.size());
    for (size_t i = 0; i < c.trackers.size(); ++i)
      for (size_t j = 0; j < c.targets.size(); ++j) m(i, j) = cells[i][j].at(e);
    g.episodes.push_back(std::move(m));
  }
  return g;
}

}  // namespace advat::lab

#include "opponents/astar.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace advat::opponents {
namespace {


}  // namespace

// A strict total order, so the node popped next is the same whatever the heap
// implementation. Manhattan: lowest f, then lowest h (nearer the goal), then lowest index.
// Euclidean: lowest f, then lowest g (the reference code's node order), then first pushed.
bool AStar::Worse::operator()(const Node& a, const Node& b) const {
  if (a.f != b.f) return a.f > b.f;
  if (heuristic == Heuristic::kManhattan) {
    if (a.h != b.h) return a.h > b.h;
    return a.idx > b.idx;
  }
  if (a.g != b.g) return a.g > b.g;
  return a.seq > b.seq;
}

double AStar::estimate(Cell from, Cell goal) const {
  const int dx = std::abs(from.x - goal.x), dy = std::abs(from.y - goal.y);
  if (heuristic_ == Heuristic::kManhattan) return dx + dy;
  return std::sqrt(double(dx) * dx + double(dy) * dy);
}

void AStar::prepare(const Occupancy& occ) {
  const size_t n = static_cast<size_t>(occ.width()) * occ.height();
  if (occ.width() != width_ || occ.height() != height_ || g_.size() != n) {
    width_ = occ.width();
    height_ = occ.height();
    g_.assign(n, 0);
    parent_.assign(n, -1);
    seen_.assign(n, 0);
    closed_.assign(n, 0);
    stamp_ = 0;
  }
  if (++stamp_ == 0) {  // wrapped after 4e9 searches: forget all stamps once
    std::fill(seen_.begin(), seen_.end(), 0);
    std::fill(closed_.begin(), closed_.end(), 0);
    stamp_ = 1;
  }
  open_.clear();
  path_.clear();
  expanded_ = 0;
  pushes_ = 0;
}

void AStar::push(int idx, int g, double h) {
  g_[idx] = g;
  seen_[idx] = stamp_;
  open_.push_back({g + h, h, g, pushes_++, idx});
  std::push_heap(open_.begin(), open_.end(), Worse{heuristic_});
}

const std::vector<Cell>& AStar::find_path(const Occupancy& occ, Cell start, Cell goal) {
  prepare(occ);
  if (!occ.inside(start) || occ.blocked(goal)) return path_;
  const int start_idx = start.y * width_ + start.x;
  const int goal_idx = goal.y * width_ + goal.x;
  parent_[start_idx] = -1;
  push(start_idx, 0, estimate(start, goal));
  while (!open_.empty()) {
    std::pop_heap(open_.begin(), open_.end(), Worse{heuristic_});
    const Node node = open_.back();
    open_.pop_back();
    if (closed_[node.idx] == stamp_) continue;  // a stale duplicate
    closed_[node.idx] = stamp_;
    ++expanded_;
    if (node.idx == goal_idx) break;
    const Cell c{node.idx % width_, node.idx / width_};
    const int g = g_[node.idx] + 1;
    for (int k = 0; k < 4; ++k) {
      const Cell n = neighbour(c, k);
      if (occ.blocked(n)) continue;
      const int ni = n.y * width_ + n.x;
      if (closed_[ni] == stamp_ || (seen_[ni] == stamp_ && g_[ni] <= g)) continue;
      parent_[ni] = node.idx;
      push(ni, g, estimate(n, goal));
    }
  }
  if (closed_[goal_idx] != stamp_) return path_;
  for (int i = goal_idx; i != -1; i = parent_[i]) path_.push_back({i % width_, i / width_});
  std::reverse(path_.begin(), path_.end());
  return path_;
}

}  // namespace advat::opponents

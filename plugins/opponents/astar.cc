#include "opponents/astar.h"

#include <algorithm>
#include <cstdlib>

namespace advat::opponents {
namespace {

// A strict total order, so the node popped next is the same whatever the heap
// implementation: lowest f, then lowest h (the one nearer the goal), then lowest index.
struct Worse {
  template <typename N>
  bool operator()(const N& a, const N& b) const {
    if (a.f != b.f) return a.f > b.f;
    if (a.h != b.h) return a.h > b.h;
    return a.idx > b.idx;
  }
};

constexpr int kDx[4] = {0, 0, -1, 1};
constexpr int kDy[4] = {-1, 1, 0, 0};

int manhattan(Cell a, Cell b) { return std::abs(a.x - b.x) + std::abs(a.y - b.y); }

}  // namespace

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
}

void AStar::push(int idx, int g, int h) {
  g_[idx] = g;
  seen_[idx] = stamp_;
  open_.push_back({g + h, h, idx});
  std::push_heap(open_.begin(), open_.end(), Worse{});
}

const std::vector<Cell>& AStar::find_path(const Occupancy& occ, Cell start, Cell goal) {
  prepare(occ);
  if (!occ.inside(start) || occ.blocked(goal)) return path_;
  const int start_idx = start.y * width_ + start.x;
  const int goal_idx = goal.y * width_ + goal.x;
  parent_[start_idx] = -1;
  push(start_idx, 0, manhattan(start, goal));
  while (!open_.empty()) {
    std::pop_heap(open_.begin(), open_.end(), Worse{});
    const Node node = open_.back();
    open_.pop_back();
    if (closed_[node.idx] == stamp_) continue;  // a stale duplicate
    closed_[node.idx] = stamp_;
    ++expanded_;
    if (node.idx == goal_idx) break;
    const Cell c{node.idx % width_, node.idx / width_};
    const int g = g_[node.idx] + 1;
    for (int k = 0; k < 4; ++k) {
      const Cell n{c.x + kDx[k], c.y + kDy[k]};
      if (occ.blocked(n)) continue;
      const int ni = n.y * width_ + n.x;
      if (closed_[ni] == stamp_ || (seen_[ni] == stamp_ && g_[ni] <= g)) continue;
      parent_[ni] = node.idx;
      push(ni, g, manhattan(n, goal));
    }
  }
  if (closed_[goal_idx] != stamp_) return path_;
  for (int i = goal_idx; i != -1; i = parent_[i]) path_.push_back({i % width_, i / width_});
  std::reverse(path_.begin(), path_.end());
  return path_;
}

}  // namespace advat::opponents

// A* shortest paths on an Occupancy grid (4-connected, unit cost) for the scripted navigator
// and oracle. The heuristic decides which of the many equally short paths comes out:
// Manhattan (ties to the node nearest the goal) gives L-shaped paths, Euclidean (ties to the
// node with the lowest cost so far, as the authors' reference code) gives staircases. One AStar per
// policy: it keeps its buffers across calls, so planning allocates nothing once the buffers have
// grown to the map's size.
#pragma once

#include <cstdint>
#include <vector>

#include "advat/occupancy.h"

namespace advat::opponents {

enum class Heuristic { kManhattan, kEuclidean };

class AStar {
 public:
  explicit AStar(Heuristic h = Heuristic::kManhattan) : heuristic_(h) {}

  // The cells from start to goal, both included ({start} when start == goal), each free but
  // possibly the start, and each 4-adjacent to the next; empty when the goal is blocked, off
  // the grid or unreachable. The start may be a blocked cell (an agent can stand where a
  // coarse or inflated map says "occupied") but must lie on the grid. The reference stays
  // valid until the next call. Ties between equally short paths are broken the same way on
  // every run and platform.
  const std::vector<Cell>& find_path(const Occupancy& occ, Cell start, Cell goal);

  // Cells expanded by the last search (for tests and benchmarks).
  int expanded() const { return expanded_; }

 private:
  struct Node {
    double f, h;
    int g;
    uint32_t seq;  // push order
    int idx;
  };
  struct Worse {
    Heuristic heuristic;
    bool operator()(const Node& a, const Node& b) const;
  };
  void prepare(const Occupancy& occ);
  double estimate(Cell from, Cell goal) const;
  void push(int idx, int g, double h);

  Heuristic heuristic_;
  uint32_t pushes_ = 0;
  std::vector<Cell> path_;
  std::vector<Node> open_;  // binary min-heap in Worse order with lazy deletion
  std::vector<int> g_;      // best known cost, valid where seen_ == stamp_
  std::vector<int> parent_;
  std::vector<uint32_t> seen_;    // search stamp when g_/parent_ were last written
  std::vector<uint32_t> closed_;  // search stamp when the cell was expanded
  uint32_t stamp_ = 0;
  int width_ = 0, height_ = 0;
  int expanded_ = 0;
};

}  // namespace advat::opponents

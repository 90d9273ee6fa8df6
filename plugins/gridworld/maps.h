// Maps of the paper's 2D world (section 4.1): a free/obstacle matrix and its two generators,
// "block" (obstacle cells scattered uniformly) and "maze" (the classic random maze).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "advat/rng.h"

namespace advat::gridworld {

// A free/obstacle matrix, border included. Cells outside it count as obstacles.
struct GridMap {
  int width = 0, height = 0;
  std::vector<uint8_t> cells;  // row-major, 1 = obstacle, 0 = free

  GridMap() = default;
  GridMap(int w, int h, bool obstacle = false)
      : width(w), height(h), cells(size_t(w) * h, obstacle ? 1 : 0) {}

  bool inside(int x, int y) const { return x >= 0 && y >= 0 && x < width && y < height; }
  bool blocked(int x, int y) const { return !inside(x, y) || cells[size_t(y) * width + x] != 0; }
  void set(int x, int y, bool obstacle) { cells[size_t(y) * width + x] = obstacle ? 1 : 0; }
  // Resizes without releasing capacity, so regenerating a map of the same size never
  // allocates.
  void assign(int w, int h, bool obstacle);
  int count_obstacles() const;

  // A map drawn as text, one string per row: '#' obstacle, '.' free. Throws advat::Error
  // on ragged rows or other characters.
  static GridMap from_rows(const std::vector<std::string>& rows);
};

// Block map: size x size interior cells plus a one-cell wall border ((size+2)^2 in all);
// round(ratio * size^2) interior cells, chosen uniformly without replacement, become
// obstacles. `scratch` is reused across calls so that a warm reset does not allocate.
void generate_block_map(int size, double ratio, Rng& rng, GridMap& out, std::vector<int>& scratch);

// Maze map of odd side n = (size / 2) * 2 + 1, border included (81 for size 80), grown by
// the classic random-maze algorithm: int(ratio * n/2 * n/2) walls are seeded on even cells
// and each grows int(ratio * 10 n) steps of two cells into free space. Walls only ever grow
// into free cells, so they form trees hanging off the border or standing alone, and the
// free cells stay 4-connected.
void generate_maze_map(int size, double ratio, Rng& rng, GridMap& out);

// Number of 4-connected components of free cells (0 when nothing is free).
int count_free_components(const GridMap& map);

}  // namespace advat::gridworld

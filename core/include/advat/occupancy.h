// A 2D occupancy grid over a world's ground plane, for planners (A*, navigator, oracle).
// Cell (ix, iy) covers world x in [origin_x + ix*cell_size, origin_x + (ix+1)*cell_size).
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

namespace advat {

struct Cell {
  int x = 0, y = 0;
  friend bool operator==(const Cell&, const Cell&) = default;
};

// The 4-connected neighbours of a cell, in the order of the grid world's moves: up (y-1),
// down, left (x-1), right. Planners and the grid world share this one table.
inline constexpr Cell kNeighbourSteps[4] = {{0, -1}, {0, 1}, {-1, 0}, {1, 0}};
inline Cell neighbour(Cell c, int k) {
  return {c.x + kNeighbourSteps[k].x, c.y + kNeighbourSteps[k].y};
}

class Occupancy {
 public:
  Occupancy() = default;
  Occupancy(int width, int height, double cell_size = 1.0, double origin_x = 0.0,
            double origin_y = 0.0)
      : width_(width),
        height_(height),
        cell_size_(cell_size),
        origin_x_(origin_x),
        origin_y_(origin_y),
        blocked_(static_cast<size_t>(width) * height, 0) {}

  int width() const { return width_; }
  int height() const { return height_; }
  double cell_size() const { return cell_size_; }
  bool inside(Cell c) const { return c.x >= 0 && c.y >= 0 && c.x < width_ && c.y < height_; }
  // Off-grid cells count as blocked.
  bool blocked(Cell c) const { return !inside(c) || blocked_[idx(c)] != 0; }
  bool free(Cell c) const { return !blocked(c); }
  void set_blocked(Cell c, bool b) { blocked_[idx(c)] = b ? 1 : 0; }
  void fill(bool b) { std::fill(blocked_.begin(), blocked_.end(), b ? 1 : 0); }

  Cell cell_of(double x, double y) const {
    return {static_cast<int>(std::floor((x - origin_x_) / cell_size_)),
            static_cast<int>(std::floor((y - origin_y_) / cell_size_))};
  }
  // World coordinates of the centre of a cell.
  double center_x(Cell c) const { return origin_x_ + (c.x + 0.5) * cell_size_; }
  double center_y(Cell c) const { return origin_y_ + (c.y + 0.5) * cell_size_; }

  // True when no blocked (or off-grid) cell lies on the straight segment between two world
  // points: whether heading straight from one to the other is worth trying. Sampled every
  // quarter cell, so the segment may clip the corner of a blocked cell unseen.
  bool segment_free(double x0, double y0, double x1, double y1) const {
    const double len = std::hypot(x1 - x0, y1 - y0);
    const int n = static_cast<int>(std::ceil(4 * len / cell_size_));
    for (int i = 0; i <= n; ++i) {
      const double f = n == 0 ? 0.0 : double(i) / n;
      if (blocked(cell_of(x0 + f * (x1 - x0), y0 + f * (y1 - y0)))) return false;
    }
    return true;
  }

  const std::vector<uint8_t>& data() const { return blocked_; }

 private:
  size_t idx(Cell c) const { return static_cast<size_t>(c.y) * width_ + c.x; }
  int width_ = 0, height_ = 0;
  double cell_size_ = 1.0, origin_x_ = 0.0, origin_y_ = 0.0;
  std::vector<uint8_t> blocked_;
};

}  // namespace advat

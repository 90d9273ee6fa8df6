#include "gridworld/maps.h"

#include <algorithm>
#include <cmath>

#include "advat/error.h"

namespace advat::gridworld {

void GridMap::assign(int w, int h, bool obstacle) {
  width = w;
  height = h;
  cells.assign(size_t(w) * h, obstacle ? 1 : 0);
}

int GridMap::count_obstacles() const {
  return static_cast<int>(std::count(cells.begin(), cells.end(), uint8_t{1}));
}

GridMap GridMap::from_rows(const std::vector<std::string>& rows) {
  if (rows.empty() || rows[0].empty()) throw Error("GridMap::from_rows: the map is empty");
  GridMap m(static_cast<int>(rows[0].size()), static_cast<int>(rows.size()));
  for (int y = 0; y < m.height; ++y) {
    const std::string& row = rows[y];
    if (static_cast<int>(row.size()) != m.width) {
      throw Error("GridMap::from_rows: row " + std::to_string(y) + " has " +
                  std::to_string(row.size()) + " cells, expected " + std::to_string(m.width));
    }
    for (int x = 0; x < m.width; ++x) {
      if (row[x] != '#' && row[x] != '.') {
        throw Error("GridMap::from_rows: row " + std::to_string(y) + " column " +
                    std::to_string(x) + " is '" + std::string(1, row[x]) +
                    "', expected '#' (obstacle) or '.' (free)");
      }
      m.set(x, y, row[x] == '#');
    }
  }
  return m;
}

static void close_border(GridMap& m) {
  for (int x = 0; x < m.width; ++x) m.set(x, 0, true), m.set(x, m.height - 1, true);
  for (int y = 0; y < m.height; ++y) m.set(0, y, true), m.set(m.width - 1, y, true);
}

void generate_block_map(int size, double ratio, Rng& rng, GridMap& out, std::vector<int>& scratch) {
  const int side = size + 2;
  out.assign(side, side, false);
  close_border(out);
  const int n = size * size;
  const int k = std::clamp(static_cast<int>(std::lround(ratio * n)), 0, n);
  // Partial Fisher-Yates: the first k entries become a uniform k-subset of the interior.
  scratch.resize(n);
  for (int i = 0; i < n; ++i) scratch[i] = i;
  for (int i = 0; i < k; ++i) {
    const int j = i + static_cast<int>(rng.uniform_int(uint64_t(n - i)));
    std::swap(scratch[i], scratch[j]);
    out.set(1 + scratch[i] % size, 1 + scratch[i] / size, true);
  }
}

void generate_maze_map(int size, double ratio, Rng& rng, GridMap& out) {
  const int n = (size / 2) * 2 + 1;
  out.assign(n, n, false);
  close_border(out);
  const int half = n / 2;
  const int complexity = static_cast<int>(ratio * (5 * (n + n)));
  const int density = static_cast<int>(ratio * (half * half));
  for (int i = 0; i < density; ++i) {
    int x = static_cast<int>(rng.uniform_int(int64_t{0}, int64_t{half})) * 2;
    int y = static_cast<int>(rng.uniform_int(int64_t{0}, int64_t{half})) * 2;
    out.set(x, y, true);
    for (int j = 0; j < complexity; ++j) {
      int nx[4], ny[4], count = 0;
      if (x > 1) nx[count] = x - 2, ny[count++] = y;
      if (x < n - 2) nx[count] = x + 2, ny[count++] = y;
      if (y > 1) nx[count] = x, ny[count++] = y - 2;
      if (y < n - 2) nx[count] = x, ny[count++] = y + 2;
      if (count == 0) continue;
      const int pick = static_cast<int>(rng.uniform_int(uint64_t(count)));
      if (!out.blocked(nx[pick], ny[pick])) {
        out.set(nx[pick], ny[pick], true);
        out.set((nx[pick] + x) / 2, (ny[pick] + y) / 2, true);
        x = nx[pick];
        y = ny[pick];
      }
    }
  }
}

int count_free_components(const GridMap& map) {
  std::vector<uint8_t> seen(map.cells.size(), 0);
  std::vector<int> stack;
  int components = 0;
  for (int start = 0; start < static_cast<int>(map.cells.size()); ++start) {
    if (map.cells[start] != 0 || seen[start]) continue;
    ++components;
    seen[start] = 1;
    stack.push_back(start);
    while (!stack.empty()) {
      const int c = stack.back();
      stack.pop_back();
      const int x = c % map.width, y = c / map.width;
      const int nbr[4][2] = {{x, y - 1}, {x, y + 1}, {x - 1, y}, {x + 1, y}};
      for (const auto& q : nbr) {
        if (map.blocked(q[0], q[1])) continue;
        const int id = q[1] * map.width + q[0];
        if (!seen[id]) seen[id] = 1, stack.push_back(id);
      }
    }
  }
  return components;
}

}  // namespace advat::gridworld

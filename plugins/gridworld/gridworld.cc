#include "gridworld/gridworld.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <numbers>

#include "advat/error.h"
#include "advat/picture.h"
#include "advat/registry.h"

namespace advat::gridworld {
namespace {

// Move deltas in action-index order (up, down, left, right, stay); y grows downwards.
constexpr int kMoves = 4;
constexpr int kPixelsPerCell = 4;       // top_down()
constexpr int kViewPixelsPerCell = 12;  // render_view(): a 13-cell window is 156 pixels wide
constexpr Rgb kFreeColor{235, 235, 235}, kObstacleColor{40, 40, 40};

std::string num(double v) { return format_param_value(ParamValue(v)); }

}  // namespace

ParamSpecs GridWorldConfig::specs() {
  return {
      ParamSpec::Choice("map", "block", {"block", "maze"},
                        "map generator: block (scattered obstacle cells) or maze"),
      ParamSpec::Int("size", 80, 5, 1000,
                     "interior side of a block map in cells (maze side is (size/2)*2+1 with "
                     "its border)"),
      ParamSpec::Double("block_ratio_max", 0.15, 0.0, 0.9,
                        "block maps: obstacle ratio r ~ U(0, block_ratio_max) at every reset"),
      ParamSpec::Double("maze_ratio_max", 0.03, 0.0, 1.0,
                        "maze maps: complexity and density r ~ U(0, maze_ratio_max) at every "
                        "reset"),
      ParamSpec::Double("fixed_ratio", -1.0, -1.0, 1.0,
                        "-1: draw r at every reset; otherwise use this r (the reference code's "
                        "v1 maps: 0.05 block, 0.02 maze)"),
      ParamSpec::Choice("start", "paper", {"paper", "code"},
                        "target start: paper = a free cell of the 3x3 block around the tracker "
                        "(not its own cell); code = a free cell of the 2x2 block that includes "
                        "the tracker's cell")
          .profile("code", std::string("code")),
      ParamSpec::Int("view", 13, 1, 201, "side of the square egocentric window, odd"),
      ParamSpec::Choice("encoding", "raw", {"raw", "onehot"},
                        "raw = 1 channel of cell codes 0/1/2/4 (summed where agents share a "
                        "cell); onehot = 3 channels obstacle/tracker/target"),
      ParamSpec::Choice("shared_cell", "sum", {"sum", "own"},
                        "view of a cell both agents stand on: sum = both codes (6); own = only "
                        "the observer's own code, the other agent hidden (reference code)")
          .profile("code", std::string("own")),
      ParamSpec::Bool("noop", false,
                      "add a 5th action 'stay' for both agents (the paper has 4 moves)"),
  };
}

GridWorldConfig GridWorldConfig::from(const Params& p) {
  GridWorldConfig c;
  c.map = p.get_string("map") == "maze" ? MapKind::kMaze : MapKind::kBlock;
  c.size = static_cast<int>(p.get_int("size"));
  c.block_ratio_max = p.get_double("block_ratio_max");
  c.maze_ratio_max = p.get_double("maze_ratio_max");
  c.fixed_ratio = p.get_double("fixed_ratio");
  c.start = p.get_string("start") == "code" ? StartRule::kCode : StartRule::kPaper;
  c.view = static_cast<int>(p.get_int("view"));
  c.encoding = p.get_string("encoding") == "onehot" ? Encoding::kOnehot : Encoding::kRaw;
  c.shared_cell = p.get_string("shared_cell") == "own" ? SharedCell::kOwn : SharedCell::kSum;
  c.noop = p.get_bool("noop");
  c.validate();
  return c;
}

void GridWorldConfig::validate() const {
  if (view < 1 || view % 2 == 0) {
    throw Error("gridworld: view must be an odd number of cells >= 1, got " + std::to_string(view));
  }
  if (size < 5) throw Error("gridworld: size must be >= 5 cells, got " + std::to_string(size));
  if (block_ratio_max < 0 || block_ratio_max > 0.9) {
    throw Error("gridworld: block_ratio_max must be in [0, 0.9], got " + num(block_ratio_max));
  }
  if (maze_ratio_max < 0 || maze_ratio_max > 1) {
    throw Error("gridworld: maze_ratio_max must be in [0, 1], got " + num(maze_ratio_max));
  }
  const double fixed_max = map == MapKind::kBlock ? 0.9 : 1.0;
  if (fixed_ratio != -1 && (fixed_ratio < 0 || fixed_ratio > fixed_max)) {
    throw Error("gridworld: fixed_ratio must be -1 (draw r at every reset) or in [0, " +
                num(fixed_max) + "] for " + (map == MapKind::kBlock ? "block" : "maze") +
                " maps, got " + num(fixed_ratio));
  }
}

GridWorld::GridWorld(const GridWorldConfig& cfg) : cfg_(cfg) {
  cfg_.validate();
  half_ = cfg_.view / 2;
  pad_ = std::max(half_, 1);
  const int channels = cfg_.encoding == GridWorldConfig::Encoding::kRaw ? 1 : 3;
  const int actions = cfg_.noop ? 5 : 4;
  std::vector<std::string> names = {"up", "down", "left", "right"};
  if (cfg_.noop) names.push_back("stay");
  // Raw codes are summed where both agents share a (free) cell: 6 at most, 4 when the
  // observer hides the other there. One-hot planes hold 0 or 1.
  const bool raw = cfg_.encoding == GridWorldConfig::Encoding::kRaw;
  const bool summed = cfg_.shared_cell == GridWorldConfig::SharedCell::kSum;
  const ValueRange range{0.f, !raw ? 1.f : summed ? kCodeTracker + kCodeTarget : kCodeTarget};
  spec_.name = "gridworld";
  spec_.family = WorldFamily::kGrid2d;
  for (Role r : kRoles) {
    spec_.observation[r] = Shape{channels, cfg_.view, cfg_.view};
    spec_.observation_range[r] = range;
    spec_.num_actions[r] = actions;
    spec_.action_names[r] = names;
  }
  spec_.distance_unit = "cells";
  spec_.max_move_per_step = 1.0;
  spec_.noop_action = cfg_.noop ? kStay : -1;
  const int side = cfg_.view * kViewPixelsPerCell;
  spec_.view = {{side, side}, {side, side}};

  // A usable state before the first reset: an empty bordered map, agents side by side.
  map_.assign(cfg_.size + 2, cfg_.size + 2, false);
  for (int x = 0; x < map_.width; ++x) map_.set(x, 0, true), map_.set(x, map_.height - 1, true);
  for (int y = 0; y < map_.height; ++y) map_.set(0, y, true), map_.set(map_.width - 1, y, true);
  install_map();
  pos_.tracker = {1, 1};
  pos_.target = {2, 1};
}

void GridWorld::install_map() {
  if (occupancy_.width() != map_.width || occupancy_.height() != map_.height) {
    occupancy_ = Occupancy(map_.width, map_.height, 1.0, -0.5, -0.5);
  }
  padded_w_ = map_.width + 2 * pad_;
  padded_.assign(size_t(padded_w_) * (map_.height + 2 * pad_), kCodeObstacle);
  for (int y = 0; y < map_.height; ++y) {
    for (int x = 0; x < map_.width; ++x) {
      const bool b = map_.cells[size_t(y) * map_.width + x] != 0;
      occupancy_.set_blocked({x, y}, b);
      padded_[index_padded(x, y)] = b ? kCodeObstacle : kCodeFree;
    }
  }
}

void GridWorld::reset(Rng& rng) {
  const bool block = cfg_.map == GridWorldConfig::MapKind::kBlock;
  const double max = block ? cfg_.block_ratio_max : cfg_.maze_ratio_max;
  ratio_ = cfg_.fixed_ratio >= 0 ? cfg_.fixed_ratio : rng.uniform(0.0, max);
  if (block) {
    generate_block_map(cfg_.size, ratio_, rng, map_, scratch_);
  } else {
    generate_maze_map(cfg_.size, ratio_, rng, map_);
  }
  install_map();
  place_agents(rng);
}

void GridWorld::place_agents(Rng& rng) {
  scratch_.clear();
  scratch_.reserve(map_.cells.size());  // warm resets then never allocate
  for (int i = 0; i < static_cast<int>(map_.cells.size()); ++i) {
    if (map_.cells[i] == 0) scratch_.push_back(i);
  }
  if (scratch_.empty()) {
    throw Error("gridworld: the generated " + map_kind() +
                " map has no free cell (r = " + num(ratio_) + ")");
  }
  const int t = scratch_[rng.uniform_int(uint64_t(scratch_.size()))];
  const Cell tracker{t % map_.width, t / map_.width};

  Cell candidates[9];
  int count = 0;
  if (cfg_.start == GridWorldConfig::StartRule::kPaper) {
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        if ((dx != 0 || dy != 0) && !map_.blocked(tracker.x + dx, tracker.y + dy)) {
          candidates[count++] = {tracker.x + dx, tracker.y + dy};
        }
      }
    }
    if (count == 0) candidates[count++] = tracker;  // walled in: share the tracker's cell
  } else {
    for (int dy = 0; dy <= 1; ++dy) {
      for (int dx = 0; dx <= 1; ++dx) {
        if (!map_.blocked(tracker.x + dx, tracker.y + dy)) {
          candidates[count++] = {tracker.x + dx, tracker.y + dy};
        }
      }
    }
  }
  pos_.tracker = tracker;
  pos_.target = candidates[rng.uniform_int(uint64_t(count))];
}

void GridWorld::set_state(const GridMap& map, Cell tracker, Cell target) {
  if (map.width <= 0 || map.height <= 0 ||
      map.cells.size() != size_t(map.width) * size_t(map.height)) {
    throw Error("gridworld: set_state needs a non-empty map with width * height cells");
  }
  for (Role r : kRoles) {
    const Cell c = r == Role::kTracker ? tracker : target;
    if (map.blocked(c.x, c.y)) {
      throw Error(std::string("gridworld: set_state puts the ") + role_name(r) + " on cell (" +
                  std::to_string(c.x) + ", " + std::to_string(c.y) +
                  "), which is off-map or an obstacle; expected a free cell");
    }
  }
  map_ = map;
  ratio_ = -1;
  install_map();
  pos_.tracker = tracker;
  pos_.target = target;
}

void GridWorld::move(Role r, int action) {
  if (static_cast<unsigned>(action) >= static_cast<unsigned>(spec_.num_actions[r])) {
    throw Error(std::string("gridworld: ") + role_name(r) + " action " + std::to_string(action) +
                " is out of range [0, " + std::to_string(spec_.num_actions[r]) + ")");
  }
  Cell& c = pos_[r];
  if (action == kStay) return;
  const Cell n = neighbour(c, action);
  if (!blocked_at(n.x, n.y)) c = n;
}

void GridWorld::step(const JointAction& a) {
  // Simultaneous moves: each agent's move depends only on the map, never on the other agent.
  move(Role::kTracker, a.tracker);
  move(Role::kTarget, a.target);
}

void GridWorld::observe(Role r, float* out) const {
  const int v = cfg_.view, h = half_;
  const Cell self = pos_[r], peer = pos_[other(r)];
  const float* src = padded_.data() + index_padded(self.x - h, self.y - h);
  for (int row = 0; row < v; ++row) {
    std::memcpy(out + row * v, src + size_t(row) * padded_w_, sizeof(float) * v);
  }
  const int dx = peer.x - self.x, dy = peer.y - self.y;
  const bool hidden_on_self =
      dx == 0 && dy == 0 && cfg_.shared_cell == GridWorldConfig::SharedCell::kOwn;
  const bool peer_visible = std::abs(dx) <= h && std::abs(dy) <= h && !hidden_on_self;
  const int centre = h * v + h, peer_at = (dy + h) * v + (dx + h);
  if (cfg_.encoding == GridWorldConfig::Encoding::kRaw) {
    // Agents stand on free cells (code 0), so adding codes gives 2, 4, or 6 when shared.
    out[centre] += r == Role::kTracker ? kCodeTracker : kCodeTarget;
    if (peer_visible) out[peer_at] += r == Role::kTracker ? kCodeTarget : kCodeTracker;
    return;
  }
  const int plane = v * v;
  float* self_plane = out + plane * (r == Role::kTracker ? 1 : 2);
  float* peer_plane = out + plane * (r == Role::kTracker ? 2 : 1);
  std::memset(out + plane, 0, sizeof(float) * 2 * plane);
  self_plane[centre] = 1.f;
  if (peer_visible) peer_plane[peer_at] = 1.f;
}

Pose GridWorld::pose(Role r) const { return {double(pos_[r].x), double(pos_[r].y), 0.0}; }

Relation GridWorld::relation() const {
  const int dx = pos_.target.x - pos_.tracker.x, dy = pos_.target.y - pos_.tracker.y;
  Relation rel;
  rel.rho = std::sqrt(double(dx) * dx + double(dy) * dy);
  // Angle from the +x axis (columns) toward +y (rows, downwards on the map picture).
  rel.theta =
      (dx == 0 && dy == 0) ? 0.0 : std::atan2(double(dy), double(dx)) * 180.0 / std::numbers::pi;
  if (rel.theta <= -180.0) rel.theta += 360.0;
  rel.in_view = std::abs(dx) <= half_ && std::abs(dy) <= half_;
  return rel;
}

int GridWorld::action_toward(Role r, double x, double y) const {
  const Cell goal = occupancy_.cell_of(x, y);
  const Cell c = pos_[r];
  if (goal == c) {
    if (spec_.noop_action >= 0) return spec_.noop_action;
    for (int m = 0; m < kMoves; ++m) {
      const Cell n = neighbour(c, m);
      if (blocked_at(n.x, n.y)) return m;  // bumping a wall stays put
    }
  }
  int best = -1, best_free = -1;
  long best_d = 0, best_free_d = 0;
  for (int m = 0; m < kMoves; ++m) {
    const Cell n = neighbour(c, m);
    const long ex = goal.x - n.x, ey = goal.y - n.y;
    const long d = ex * ex + ey * ey;
    if (best < 0 || d < best_d) best = m, best_d = d;
    if (!blocked_at(n.x, n.y) && (best_free < 0 || d < best_free_d)) {
      best_free = m, best_free_d = d;
    }
  }
  return best_free >= 0 ? best_free : best;
}

std::string GridWorld::map_kind() const {
  return cfg_.map == GridWorldConfig::MapKind::kBlock ? "block" : "maze";
}

TopDown GridWorld::top_down() const {
  TopDown td;
  td.image = Image(map_.width * kPixelsPerCell, map_.height * kPixelsPerCell, kFreeColor);
  for (int y = 0; y < map_.height; ++y) {
    for (int x = 0; x < map_.width; ++x) {
      if (map_.blocked(x, y)) {
        td.image.fill_rect(x * kPixelsPerCell, y * kPixelsPerCell, kPixelsPerCell, kPixelsPerCell,
                           kObstacleColor);
      }
    }
  }
  // Same frame as occupancy(): a pose (cell index) lands on its cell's centre pixel.
  td.origin_x = -0.5;
  td.origin_y = -0.5;
  td.pixels_per_unit = kPixelsPerCell;
  return td;
}

void GridWorld::render_view(Role r, uint8_t* rgb) const {
  const int v = cfg_.view, k = kViewPixelsPerCell;
  const Cell self = pos_[r], peer = pos_[other(r)];
  Image img(v * k, v * k, kFreeColor);
  for (int wy = 0; wy < v; ++wy)
    for (int wx = 0; wx < v; ++wx)
      if (blocked_at(self.x - half_ + wx, self.y - half_ + wy))
        img.fill_rect(wx * k, wy * k, k, k, kObstacleColor);
  // The agents as on the map, with the observation's rule for a shared cell: the other agent
  // drawn smaller on top (sum) or hidden (own).
  const double centre = (half_ + 0.5) * k;
  img.fill_circle(centre, centre, 0.45 * k, kAgentColor[r]);
  const int dx = peer.x - self.x, dy = peer.y - self.y;
  const bool shared = dx == 0 && dy == 0;
  if (std::abs(dx) <= half_ && std::abs(dy) <= half_ &&
      !(shared && cfg_.shared_cell == GridWorldConfig::SharedCell::kOwn))
    img.fill_circle(centre + dx * k, centre + dy * k, (shared ? 0.25 : 0.45) * k,
                    kAgentColor[other(r)]);
  std::memcpy(rgb, img.pixels.data(), img.pixels.size());
}

ADVAT_REGISTER_WORLD(WorldEntry{
    "gridworld",
    "2D grid world of the paper (sec. 4.1): 80x80 block or maze maps, egocentric 13x13 views "
    "of cell codes, 4 moves",
    GridWorldConfig::specs(), [](const Params& p) -> std::unique_ptr<World> {
      return std::make_unique<GridWorld>(GridWorldConfig::from(p));
    }});

}  // namespace advat::gridworld

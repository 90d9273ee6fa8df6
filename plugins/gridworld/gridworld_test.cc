#include "gridworld/gridworld.h"

#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>
#include <numbers>
#include <set>
#include <vector>

#include "advat/error.h"
#include "advat/picture.h"
#include "advat/registry.h"
#include "allocation_counter.h"
#include "world_conformance.h"

namespace advat::gridworld {
namespace {

using MapKind = GridWorldConfig::MapKind;
using Encoding = GridWorldConfig::Encoding;
using StartRule = GridWorldConfig::StartRule;

constexpr int kView = 13, kHalf = 6;

std::unique_ptr<RewardShape> make_reward() { return registered_reward("pzr", GridWorld().spec()); }

GridWorldConfig config(MapKind map, Encoding enc = Encoding::kRaw) {
  GridWorldConfig c;
  c.map = map;
  c.encoding = enc;
  return c;
}

void run_conformance(const GridWorldConfig& c) {
  ConformanceOptions opts;
  check_world_conformance([c] { return std::make_unique<GridWorld>(c); }, make_reward, opts);
}

// The window as the paper defines it, computed the slow way from the map: off-map cells
// are obstacles, agents add their codes.
std::vector<float> expected_raw_window(const GridWorld& w, Role r, int view) {
  const int h = view / 2;
  const Cell self = w.cell(r);
  std::vector<float> out(size_t(view) * view);
  for (int wy = 0; wy < view; ++wy) {
    for (int wx = 0; wx < view; ++wx) {
      const int mx = self.x - h + wx, my = self.y - h + wy;
      float v = w.map().blocked(mx, my) ? 1.f : 0.f;
      if (Cell{mx, my} == w.cell(Role::kTracker)) v += 2.f;
      if (Cell{mx, my} == w.cell(Role::kTarget)) v += 4.f;
      out[size_t(wy) * view + wx] = v;
    }
  }
  return out;
}

std::vector<float> observe(const GridWorld& w, Role r) {
  std::vector<float> out(w.spec().observation[r].size(), -99.f);
  w.observe(r, out.data());
  return out;
}

// A 10 x 8 bordered room with two inner obstacles.
GridMap room() {
  return GridMap::from_rows({
      "##########",
      "#........#",
      "#...#....#",
      "#........#",
      "#......#.#",
      "#........#",
      "#........#",
      "##########",
  });
}

// ---------------------------------------------------------------- registry and params

TEST(GridWorld, RegisteredWithPaperDefaults) {
  const WorldEntry& e = Registry::global().worlds.get("gridworld");
  auto w = e.make(Params::defaults(e.params, "world 'gridworld'"));
  const WorldSpec& s = w->spec();
  EXPECT_EQ(s.name, "gridworld");
  EXPECT_EQ(s.family, WorldFamily::kGrid2d);
  EXPECT_EQ(s.distance_unit, "cells");
  EXPECT_EQ(s.max_move_per_step, 1.0);
  EXPECT_EQ(s.noop_action, -1);
  for (Role r : kRoles) {
    EXPECT_EQ(s.observation[r], (Shape{1, 13, 13}));
    EXPECT_EQ(s.num_actions[r], 4);
    EXPECT_EQ(s.action_names[r], (std::vector<std::string>{"up", "down", "left", "right"}));
  }
  EXPECT_EQ(w->map_kind(), "block");
  Rng rng(3);
  w->reset(rng);
  EXPECT_EQ(w->occupancy().width(), 82);
  EXPECT_EQ(w->occupancy().height(), 82);
}

TEST(GridWorld, ParamsSelectMazeOnehotNoop) {
  const WorldEntry& e = Registry::global().worlds.get("gridworld");
  Params p = Params::defaults(e.params, "world 'gridworld'");
  p.set("map", std::string("maze"));
  p.set("encoding", std::string("onehot"));
  p.set("noop", true);
  auto w = e.make(p);
  EXPECT_EQ(w->spec().observation.tracker, (Shape{3, 13, 13}));
  EXPECT_EQ(w->spec().num_actions.target, 5);
  EXPECT_EQ(w->spec().action_names.target.back(), "stay");
  EXPECT_EQ(w->spec().noop_action, 4);
  EXPECT_EQ(w->map_kind(), "maze");
  Rng rng(3);
  w->reset(rng);
  EXPECT_EQ(w->occupancy().width(), 81);
}

TEST(GridWorld, RejectsBadConfig) {
  GridWorldConfig c;
  c.view = 12;
  EXPECT_THROW(GridWorld{c}, Error);
  c = {};
  c.fixed_ratio = -0.5;
  EXPECT_THROW(GridWorld{c}, Error);
  c = {};
  c.fixed_ratio = 0.95;  // a block map that full has almost no free cell
  EXPECT_THROW(GridWorld{c}, Error);
  try {
    c = {};
    c.view = 4;
    GridWorld w(c);
    FAIL() << "even view accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("view must be an odd"), std::string::npos) << e.what();
  }
}

// ---------------------------------------------------------------- conformance

TEST(GridWorldConformance, BlockRaw) { run_conformance(config(MapKind::kBlock)); }
TEST(GridWorldConformance, BlockOnehot) {
  run_conformance(config(MapKind::kBlock, Encoding::kOnehot));
}
TEST(GridWorldConformance, MazeRaw) { run_conformance(config(MapKind::kMaze)); }
TEST(GridWorldConformance, MazeOnehot) {
  run_conformance(config(MapKind::kMaze, Encoding::kOnehot));
}
TEST(GridWorldConformance, NoopCodeStartV1) {
  GridWorldConfig c = config(MapKind::kBlock);
  c.noop = true;
  c.start = StartRule::kCode;
  c.fixed_ratio = 0.05;
  run_conformance(c);
}
TEST(GridWorldConformance, SmallMapWideView) {
  GridWorldConfig c = config(MapKind::kMaze);
  c.size = 9;
  c.view = 25;
  c.maze_ratio_max = 1.0;
  run_conformance(c);
}

TEST(GridWorld, DeclaresObservationRange) {
  GridWorldConfig c = config(MapKind::kBlock);
  EXPECT_EQ(GridWorld(c).spec().observation_range.tracker.low, 0.f);
  EXPECT_EQ(GridWorld(c).spec().observation_range.tracker.high, 6.f);  // 2 + 4 on one cell
  c.shared_cell = GridWorldConfig::SharedCell::kOwn;
  EXPECT_EQ(GridWorld(c).spec().observation_range.target.high, 4.f);
  c.encoding = Encoding::kOnehot;
  EXPECT_EQ(GridWorld(c).spec().observation_range.target.high, 1.f);
}

// A grid world that claims raw observations stay in [0, 1]: the harness must catch the
// agents' codes 2 and 4.
class NarrowRangeWorld final : public World {
 public:
  NarrowRangeWorld() : spec_(w_.spec()) {
    spec_.observation_range = {{0.f, 1.f}, {0.f, 1.f}};
    spec_.view = {};  // no render_view here
  }
  const WorldSpec& spec() const override { return spec_; }
  Pose pose(Role r) const override { return w_.pose(r); }
  Relation relation() const override { return w_.relation(); }
  const Occupancy& occupancy() const override { return w_.occupancy(); }
  int action_toward(Role r, double x, double y) const override { return w_.action_toward(r, x, y); }
  void reset(Rng& rng) override { w_.reset(rng); }
  void step(const JointAction& a) override { w_.step(a); }
  void observe(Role r, float* out) const override { w_.observe(r, out); }
  std::string map_kind() const override { return w_.map_kind(); }
  TopDown top_down() const override { return w_.top_down(); }

 private:
  GridWorld w_;
  WorldSpec spec_;
};

TEST(GridWorldConformance, CatchesObservationOutsideDeclaredRange) {
  ::testing::TestPartResultArray failures;
  {
    ::testing::ScopedFakeTestPartResultReporter catcher(
        ::testing::ScopedFakeTestPartResultReporter::INTERCEPT_ONLY_CURRENT_THREAD, &failures);
    check_world_conformance([] { return std::make_unique<NarrowRangeWorld>(); }, make_reward);
  }
  ASSERT_GT(failures.size(), 0) << "the harness accepted codes above the declared range";
  const std::string first = failures.GetTestPartResult(0).message();
  EXPECT_NE(first.find("is outside spec().observation_range [0, 1]"), std::string::npos) << first;
}

// ---------------------------------------------------------------- observation windows

TEST(GridWindow, MatchesMapEverywhereInTheRoom) {
  GridWorld w;
  const GridMap m = room();
  for (int ty = 0; ty < m.height; ++ty) {
    for (int tx = 0; tx < m.width; ++tx) {
      if (m.blocked(tx, ty)) continue;
      w.set_state(m, {tx, ty}, {3, 5});
      for (Role r : kRoles) {
        ASSERT_EQ(observe(w, r), expected_raw_window(w, r, kView))
            << role_name(r) << " window, tracker at (" << tx << ", " << ty << ")";
      }
    }
  }
}

TEST(GridWindow, TopLeftCornerReadsOffMapAsObstacle) {
  GridWorld w;
  w.set_state(room(), {1, 1}, {3, 2});
  const auto obs = observe(w, Role::kTracker);
  auto at = [&](int dx, int dy) { return obs[(kHalf + dy) * kView + kHalf + dx]; };
  EXPECT_EQ(at(0, 0), kCodeTracker);
  EXPECT_EQ(at(-6, -6), kCodeObstacle);  // off-map
  EXPECT_EQ(at(-2, 3), kCodeObstacle);   // off-map left
  EXPECT_EQ(at(-1, 0), kCodeObstacle);   // border
  EXPECT_EQ(at(0, -1), kCodeObstacle);   // border
  EXPECT_EQ(at(1, 0), kCodeFree);
  EXPECT_EQ(at(3, 1), kCodeObstacle);  // inner obstacle at (4, 2)
  EXPECT_EQ(at(2, 1), kCodeTarget);    // target at (3, 2)
  EXPECT_EQ(at(6, 6), kCodeObstacle);  // (7, 7) is the bottom border
  EXPECT_EQ(at(6, 3), kCodeObstacle);  // (7, 4) inner obstacle
  EXPECT_EQ(at(6, 2), kCodeFree);      // (7, 3)
}

TEST(GridWindow, BorderlessMapCornerAndFarCorner) {
  const GridMap open(5, 5, false);
  GridWorld w;
  w.set_state(open, {0, 0}, {4, 4});
  auto obs = observe(w, Role::kTracker);
  for (int wy = 0; wy < kView; ++wy) {
    for (int wx = 0; wx < kView; ++wx) {
      const int mx = wx - kHalf, my = wy - kHalf;
      float expect = (mx < 0 || my < 0 || mx > 4 || my > 4) ? 1.f : 0.f;
      if (mx == 0 && my == 0) expect = kCodeTracker;
      if (mx == 4 && my == 4) expect = kCodeTarget;
      ASSERT_EQ(obs[wy * kView + wx], expect) << "window cell (" << wx << ", " << wy << ")";
    }
  }
  obs = observe(w, Role::kTarget);
  EXPECT_EQ(obs[kHalf * kView + kHalf], kCodeTarget);
  EXPECT_EQ(obs[(kHalf - 4) * kView + kHalf - 4], kCodeTracker);
  EXPECT_EQ(obs[(kHalf + 1) * kView + kHalf], kCodeObstacle);  // below the map
  EXPECT_EQ(obs[kHalf * kView + kHalf + 1], kCodeObstacle);    // right of the map
}

TEST(GridWindow, OtherAgentOnlyInsideWindow) {
  GridMap open(30, 30, false);
  GridWorld w;
  w.set_state(open, {10, 10}, {16, 4});  // dx = 6, dy = -6: the window's top-right corner
  EXPECT_EQ(observe(w, Role::kTracker)[0 * kView + 12], kCodeTarget);
  EXPECT_EQ(observe(w, Role::kTarget)[12 * kView + 0], kCodeTracker);
  EXPECT_TRUE(w.relation().in_view);
  w.set_state(open, {10, 10}, {17, 10});  // dx = 7: just outside
  for (Role r : kRoles) {
    const auto obs = observe(w, r);
    const float peer = r == Role::kTracker ? kCodeTarget : kCodeTracker;
    EXPECT_EQ(std::count(obs.begin(), obs.end(), peer), 0)
        << role_name(r) << " sees the other agent 7 cells away";
  }
  EXPECT_FALSE(w.relation().in_view);
}

TEST(GridWindow, SharedCellShowsBothCodes) {
  GridWorld w;
  w.set_state(room(), {5, 5}, {5, 5});
  for (Role r : kRoles) {
    const auto obs = observe(w, r);
    EXPECT_EQ(obs[kHalf * kView + kHalf], kCodeTracker + kCodeTarget) << role_name(r);
  }
  GridWorldConfig c;
  c.encoding = Encoding::kOnehot;
  GridWorld h(c);
  h.set_state(room(), {5, 5}, {5, 5});
  const auto obs = observe(h, Role::kTarget);
  EXPECT_EQ(obs[169 + kHalf * kView + kHalf], 1.f);
  EXPECT_EQ(obs[2 * 169 + kHalf * kView + kHalf], 1.f);
}

TEST(GridWindow, SharedCellOwnShowsOnlyTheObserver) {
  for (Encoding enc : {Encoding::kRaw, Encoding::kOnehot}) {
    GridWorldConfig c;
    c.encoding = enc;
    c.shared_cell = GridWorldConfig::SharedCell::kOwn;
    GridWorld w(c);
    w.set_state(room(), {5, 5}, {5, 5});
    for (Role r : kRoles) {
      const auto obs = observe(w, r);
      const int centre = kHalf * kView + kHalf;
      const float own = r == Role::kTracker ? kCodeTracker : kCodeTarget;
      if (enc == Encoding::kRaw) {
        EXPECT_EQ(obs[centre], own) << role_name(r);
      } else {
        EXPECT_EQ(obs[169 * (r == Role::kTracker ? 1 : 2) + centre], 1.f) << role_name(r);
        EXPECT_EQ(obs[169 * (r == Role::kTracker ? 2 : 1) + centre], 0.f) << role_name(r);
      }
    }
    // One cell apart, each sees the other as before.
    w.set_state(room(), {5, 5}, {6, 5});
    GridWorldConfig sum_cfg = c;
    sum_cfg.shared_cell = GridWorldConfig::SharedCell::kSum;
    GridWorld sum(sum_cfg);
    sum.set_state(room(), {5, 5}, {6, 5});
    for (Role r : kRoles) EXPECT_EQ(observe(w, r), observe(sum, r)) << role_name(r);
  }
}

TEST(GridWorld, CodeProfileDefaults) {
  const WorldEntry& e = Registry::global().worlds.get("gridworld");
  const Params code = Params::defaults(e.params, "world 'gridworld'", "code");
  EXPECT_EQ(code.get_string("start"), "code");
  EXPECT_EQ(code.get_string("shared_cell"), "own");
  const Params paper = Params::defaults(e.params, "world 'gridworld'");
  EXPECT_EQ(paper.get_string("start"), "paper");
  EXPECT_EQ(paper.get_string("shared_cell"), "sum");
  EXPECT_EQ(GridWorldConfig::from(code).shared_cell, GridWorldConfig::SharedCell::kOwn);
}

TEST(GridWindow, OnehotChannelsSplitTheRawCodes) {
  GridWorldConfig c;
  c.encoding = Encoding::kOnehot;
  GridWorld hot(c);
  GridWorld raw;
  const GridMap m = room();
  const std::vector<std::pair<Cell, Cell>> states = {
      {{1, 1}, {3, 2}}, {{8, 6}, {1, 6}}, {{5, 3}, {5, 3}}, {{2, 6}, {8, 1}}};
  for (const auto& [tr, tg] : states) {
    hot.set_state(m, tr, tg);
    raw.set_state(m, tr, tg);
    for (Role r : kRoles) {
      const auto h = observe(hot, r), w = observe(raw, r);
      ASSERT_EQ(h.size(), size_t(3 * 169));
      for (int i = 0; i < 169; ++i) {
        const int code = static_cast<int>(w[i]);
        ASSERT_EQ(h[i], (code & 1) ? 1.f : 0.f) << "obstacle channel, cell " << i;
        ASSERT_EQ(h[169 + i], (code & 2) ? 1.f : 0.f) << "tracker channel, cell " << i;
        ASSERT_EQ(h[338 + i], (code & 4) ? 1.f : 0.f) << "target channel, cell " << i;
      }
    }
  }
}

TEST(GridWindow, ViewOfOneIsTheOwnCell) {
  GridWorldConfig c;
  c.view = 1;
  GridWorld w(c);
  w.set_state(room(), {1, 1}, {2, 1});
  EXPECT_EQ(observe(w, Role::kTracker), std::vector<float>{kCodeTracker});
  EXPECT_EQ(observe(w, Role::kTarget), std::vector<float>{kCodeTarget});
  EXPECT_FALSE(w.relation().in_view);
}

TEST(GridWindow, WritesExactlyTheDeclaredSize) {
  GridWorld w;
  w.set_state(room(), {1, 1}, {8, 6});
  std::vector<float> buf(169 + 10, -7.f);
  w.observe(Role::kTracker, buf.data());
  for (int i = 169; i < 179; ++i) EXPECT_EQ(buf[i], -7.f);
}

// ---------------------------------------------------------------- generators

TEST(GridMaps, BlockFixedRatioIsExact) {
  GridWorldConfig c;
  c.fixed_ratio = 0.05;
  GridWorld w(c);
  for (uint64_t s = 0; s < 10; ++s) {
    Rng rng(s);
    w.reset(rng);
    const GridMap& m = w.map();
    ASSERT_EQ(m.width, 82);
    ASSERT_EQ(m.height, 82);
    EXPECT_EQ(w.ratio(), 0.05);
    EXPECT_EQ(m.count_obstacles(), 320 + 4 * 81) << "320 interior obstacles + the border";
  }
}

TEST(GridMaps, BlockRatioDrawnEachReset) {
  GridWorld w;
  double lo = 1, hi = 0;
  std::set<int> counts;
  for (uint64_t s = 0; s < 60; ++s) {
    Rng rng(s);
    w.reset(rng);
    const double r = w.ratio();
    ASSERT_GE(r, 0.0);
    ASSERT_LT(r, 0.15);
    lo = std::min(lo, r), hi = std::max(hi, r);
    const int interior = w.map().count_obstacles() - 4 * 81;
    EXPECT_NEAR(interior / 6400.0, r, 0.5 / 6400.0 + 1e-12);
    counts.insert(interior);
  }
  EXPECT_LT(lo, 0.03);
  EXPECT_GT(hi, 0.12);
  EXPECT_GT(counts.size(), 50u);
}

TEST(GridMaps, BlockObstaclesAreUniform) {
  // Each interior cell is an obstacle with probability r; over many maps no region of the
  // interior is favoured (a biased shuffle would show up as a skew between quadrants).
  GridMap m;
  std::vector<int> scratch;
  std::vector<int> hits(4, 0);
  Rng rng(11);
  for (int i = 0; i < 200; ++i) {
    generate_block_map(80, 0.1, rng, m, scratch);
    for (int y = 1; y <= 80; ++y)
      for (int x = 1; x <= 80; ++x)
        if (m.blocked(x, y)) ++hits[(x > 40) + 2 * (y > 40)];
  }
  for (int q = 0; q < 4; ++q) EXPECT_NEAR(hits[q] / (200.0 * 1600), 0.1, 0.003) << q;
}

TEST(GridMaps, BordersAreClosed) {
  for (MapKind kind : {MapKind::kBlock, MapKind::kMaze}) {
    GridWorld w(config(kind));
    for (uint64_t s = 0; s < 10; ++s) {
      Rng rng(s);
      w.reset(rng);
      const GridMap& m = w.map();
      for (int x = 0; x < m.width; ++x) {
        ASSERT_TRUE(m.blocked(x, 0) && m.blocked(x, m.height - 1)) << w.map_kind();
      }
      for (int y = 0; y < m.height; ++y) {
        ASSERT_TRUE(m.blocked(0, y) && m.blocked(m.width - 1, y)) << w.map_kind();
      }
    }
  }
}

TEST(GridMaps, MazeFreeCellsConnected) {
  GridMap m;
  for (double ratio : {0.0, 0.01, 0.02, 0.03, 0.2, 0.6, 1.0}) {
    for (uint64_t s = 0; s < 20; ++s) {
      Rng rng(derive_seed(s, 5));
      generate_maze_map(80, ratio, rng, m);
      ASSERT_EQ(m.width, 81);
      ASSERT_EQ(m.height, 81);
      ASSERT_EQ(count_free_components(m), 1) << "ratio " << ratio << " seed " << s;
    }
  }
}

TEST(GridMaps, MazeWallsScaleWithRatio) {
  GridMap m;
  Rng rng(4);
  generate_maze_map(80, 0.0, rng, m);
  EXPECT_EQ(m.count_obstacles(), 4 * 80) << "r = 0: only the border";
  double prev = m.count_obstacles();
  for (double ratio : {0.02, 0.2, 1.0}) {
    double total = 0;
    for (int i = 0; i < 10; ++i) {
      generate_maze_map(80, ratio, rng, m);
      total += m.count_obstacles();
    }
    EXPECT_GT(total / 10, prev + 10) << "ratio " << ratio;
    prev = total / 10;
  }
}

TEST(GridMaps, MazeFixedRatioV1) {
  GridWorldConfig c = config(MapKind::kMaze);
  c.fixed_ratio = 0.02;
  GridWorld w(c);
  Rng rng(9);
  w.reset(rng);
  EXPECT_EQ(w.ratio(), 0.02);
  EXPECT_GT(w.map().count_obstacles(), 4 * 80);
  EXPECT_EQ(count_free_components(w.map()), 1);
}

TEST(GridMaps, CountFreeComponentsSeesSplits) {
  EXPECT_EQ(count_free_components(GridMap::from_rows({"..#..", "..#..", "#####", "....#"})), 3);
  EXPECT_EQ(count_free_components(GridMap::from_rows({"###"})), 0);
  EXPECT_THROW(GridMap::from_rows({"..", "..."}), Error);
  EXPECT_THROW(GridMap::from_rows({"..x"}), Error);
}

// ---------------------------------------------------------------- start rules

TEST(GridStart, PaperTargetAroundTheTracker) {
  GridWorld w;
  std::set<std::pair<int, int>> offsets;
  for (uint64_t s = 0; s < 400; ++s) {
    Rng rng(s);
    w.reset(rng);
    const Cell a = w.cell(Role::kTracker), b = w.cell(Role::kTarget);
    ASSERT_FALSE(w.map().blocked(a.x, a.y));
    ASSERT_FALSE(w.map().blocked(b.x, b.y));
    ASSERT_EQ(std::max(std::abs(b.x - a.x), std::abs(b.y - a.y)), 1)
        << "the target must start on one of the 8 cells around the tracker";
    offsets.insert({b.x - a.x, b.y - a.y});
  }
  EXPECT_EQ(offsets.size(), 8u);
}

TEST(GridStart, PaperFallsBackToTheTrackerCellWhenWalledIn) {
  GridWorldConfig c;
  c.fixed_ratio = 0.9;
  GridWorld w(c);
  int walled = 0, around = 0;
  for (uint64_t s = 0; s < 200; ++s) {
    Rng rng(s);
    w.reset(rng);
    const Cell a = w.cell(Role::kTracker), b = w.cell(Role::kTarget);
    int free_nbrs = 0;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx)
        free_nbrs += (dx || dy) && !w.map().blocked(a.x + dx, a.y + dy);
    if (free_nbrs == 0) {
      ASSERT_EQ(a, b);
      ++walled;
    } else {
      ASSERT_EQ(std::max(std::abs(b.x - a.x), std::abs(b.y - a.y)), 1);
      ++around;
    }
  }
  EXPECT_GT(walled, 10);
  EXPECT_GT(around, 10);
}

TEST(GridStart, CodeTargetInTwoByTwoWithTracker) {
  GridWorldConfig c;
  c.start = StartRule::kCode;
  GridWorld w(c);
  std::set<std::pair<int, int>> offsets;
  for (uint64_t s = 0; s < 300; ++s) {
    Rng rng(s);
    w.reset(rng);
    const Cell a = w.cell(Role::kTracker), b = w.cell(Role::kTarget);
    const int dx = b.x - a.x, dy = b.y - a.y;
    ASSERT_TRUE((dx == 0 || dx == 1) && (dy == 0 || dy == 1)) << dx << ", " << dy;
    ASSERT_FALSE(w.map().blocked(b.x, b.y));
    offsets.insert({dx, dy});
  }
  EXPECT_EQ(offsets.size(), 4u);
  EXPECT_TRUE(offsets.count({0, 0}));
}

TEST(GridStart, TrackerStartCoversTheMap) {
  GridWorld w;
  std::set<int> quadrants;
  for (uint64_t s = 0; s < 40; ++s) {
    Rng rng(s);
    w.reset(rng);
    const Cell a = w.cell(Role::kTracker);
    quadrants.insert((a.x > 41) + 2 * (a.y > 41));
  }
  EXPECT_EQ(quadrants.size(), 4u);
}

// ---------------------------------------------------------------- moves

TEST(GridMoves, ObstaclesStopAgentsInPlace) {
  GridWorld w;
  w.set_state(room(), {3, 2}, {1, 1});  // obstacle at (4, 2), right of the tracker
  w.step({kRight, kUp});                // the target bumps the border
  EXPECT_EQ(w.cell(Role::kTracker), (Cell{3, 2}));
  EXPECT_EQ(w.cell(Role::kTarget), (Cell{1, 1}));
  w.step({kUp, kLeft});
  EXPECT_EQ(w.cell(Role::kTracker), (Cell{3, 1}));
  EXPECT_EQ(w.cell(Role::kTarget), (Cell{1, 1}));
  w.step({kDown, kDown});
  w.step({kLeft, kRight});
  EXPECT_EQ(w.cell(Role::kTracker), (Cell{2, 2}));
  EXPECT_EQ(w.cell(Role::kTarget), (Cell{2, 2}));
}

TEST(GridMoves, AgentsDoNotBlockEachOther) {
  GridWorld w;
  w.set_state(room(), {2, 5}, {3, 5});
  w.step({kRight, kLeft});  // swap through each other
  EXPECT_EQ(w.cell(Role::kTracker), (Cell{3, 5}));
  EXPECT_EQ(w.cell(Role::kTarget), (Cell{2, 5}));
  w.step({kLeft, kDown});  // the tracker steps onto the target's old cell
  EXPECT_EQ(w.cell(Role::kTracker), (Cell{2, 5}));
  EXPECT_EQ(w.cell(Role::kTarget), (Cell{2, 6}));
}

TEST(GridMoves, OffMapIsBlockedWithoutBorder) {
  GridWorld w;
  w.set_state(GridMap(3, 3, false), {0, 0}, {2, 2});
  w.step({kUp, kDown});
  w.step({kLeft, kRight});
  EXPECT_EQ(w.cell(Role::kTracker), (Cell{0, 0}));
  EXPECT_EQ(w.cell(Role::kTarget), (Cell{2, 2}));
}

TEST(GridMoves, ActionsOutOfRangeThrow) {
  GridWorld w;
  w.set_state(room(), {2, 5}, {3, 5});
  EXPECT_THROW(w.step({4, 0}), Error);
  EXPECT_THROW(w.step({0, -1}), Error);
  GridWorldConfig c;
  c.noop = true;
  GridWorld n(c);
  n.set_state(room(), {2, 5}, {3, 5});
  n.step({kStay, kStay});
  EXPECT_EQ(n.cell(Role::kTracker), (Cell{2, 5}));
  EXPECT_EQ(n.cell(Role::kTarget), (Cell{3, 5}));
  EXPECT_THROW(n.step({5, 0}), Error);
}

TEST(GridMoves, SetStateRejectsObstacleCells) {
  GridWorld w;
  EXPECT_THROW(w.set_state(room(), {4, 2}, {1, 1}), Error);
  EXPECT_THROW(w.set_state(room(), {1, 1}, {-1, 1}), Error);
}

// ---------------------------------------------------------------- geometry

TEST(GridGeometry, PoseCellAndCentreRoundTrip) {
  GridWorld w;
  Rng rng(21);
  w.reset(rng);
  const Occupancy& occ = w.occupancy();
  for (Role r : kRoles) {
    const Pose p = w.pose(r);
    EXPECT_EQ(p.yaw_deg, 0.0);
    const Cell c = occ.cell_of(p.x, p.y);
    EXPECT_EQ(c, w.cell(r));
    EXPECT_EQ(occ.center_x(c), p.x);
    EXPECT_EQ(occ.center_y(c), p.y);
  }
  for (int y = 0; y < occ.height(); ++y)
    for (int x = 0; x < occ.width(); ++x) ASSERT_EQ(occ.blocked({x, y}), w.map().blocked(x, y));
}

TEST(GridGeometry, ActionTowardNeighbourCentreReachesIt) {
  GridWorld w;
  const GridMap m = room();
  const Occupancy* occ = &w.occupancy();
  for (int y = 1; y < m.height - 1; ++y) {
    for (int x = 1; x < m.width - 1; ++x) {
      if (m.blocked(x, y)) continue;
      const Cell nbrs[4] = {{x, y - 1}, {x, y + 1}, {x - 1, y}, {x + 1, y}};
      for (const Cell n : nbrs) {
        if (m.blocked(n.x, n.y)) continue;
        w.set_state(m, {x, y}, {1, 1});
        occ = &w.occupancy();
        const int a = w.action_toward(Role::kTracker, occ->center_x(n), occ->center_y(n));
        w.step({a, kUp});
        ASSERT_EQ(occ->cell_of(w.pose(Role::kTracker).x, w.pose(Role::kTracker).y), n);
      }
    }
  }
}

TEST(GridGeometry, ActionTowardPrefersLongAxisAndFreeMoves) {
  GridWorld w;
  w.set_state(room(), {3, 2}, {1, 1});
  EXPECT_EQ(w.action_toward(Role::kTracker, 3, 6), kDown);
  EXPECT_EQ(w.action_toward(Role::kTracker, 1, 2), kLeft);
  EXPECT_EQ(w.action_toward(Role::kTracker, 8, 1), kUp) << "right is blocked by (4, 2)";
  EXPECT_EQ(w.action_toward(Role::kTracker, 8, 2.4), kUp) << "any point in cell (8, 2)";
  EXPECT_EQ(w.action_toward(Role::kTarget, 1, 1), kUp) << "at the goal: bump the border";
  GridWorldConfig c;
  c.noop = true;
  GridWorld n(c);
  n.set_state(room(), {3, 2}, {1, 1});
  EXPECT_EQ(n.action_toward(Role::kTarget, 1, 1), kStay);
  EXPECT_EQ(n.action_toward(Role::kTarget, 1, 3), kDown);
}

TEST(GridGeometry, RelationInCells) {
  GridWorld w;
  GridMap open(40, 40, false);
  w.set_state(open, {10, 10}, {13, 6});
  Relation rel = w.relation();
  EXPECT_DOUBLE_EQ(rel.rho, 5.0);
  EXPECT_NEAR(rel.theta, std::atan2(-4.0, 3.0) * 180 / std::numbers::pi, 1e-12);
  EXPECT_TRUE(rel.in_view);
  w.set_state(open, {10, 10}, {9, 10});
  EXPECT_EQ(w.relation().theta, 180.0);
  w.set_state(open, {10, 10}, {10, 11});
  EXPECT_EQ(w.relation().theta, 90.0);  // +y: one row down
  w.set_state(open, {10, 10}, {10, 10});
  rel = w.relation();
  EXPECT_EQ(rel.rho, 0.0);
  EXPECT_EQ(rel.theta, 0.0);
  EXPECT_TRUE(rel.in_view);
  w.set_state(open, {10, 10}, {16, 17});
  EXPECT_FALSE(w.relation().in_view);
  EXPECT_DOUBLE_EQ(w.relation().rho, std::sqrt(36.0 + 49.0));
}

TEST(GridGeometry, TopDownShowsTheMapUnderThePoses) {
  GridWorld w;
  w.set_state(room(), {3, 2}, {8, 6});
  const TopDown td = w.top_down();
  ASSERT_EQ(td.image.width, 10 * 4);
  ASSERT_EQ(td.image.height, 8 * 4);
  const Rgb obstacle = td.image.get(int(td.px(4)), int(td.py(2)));
  const Rgb free = td.image.get(int(td.px(3)), int(td.py(2)));
  EXPECT_LT(obstacle.r + obstacle.g + obstacle.b, 200);
  EXPECT_GT(free.r + free.g + free.b, 600);
  EXPECT_EQ(td.px(3.0), 3 * 4 + 2.0) << "a pose lands on its cell's centre pixel";
}

// The egocentric window drawn for people (render_view): 12 pixels per cell, cell (wx, wy)
// of the window at pixels [12 wx, 12 wx + 12), its centre pixel showing what is there.
TEST(GridView, DrawsTheWindowWithTheAgentsInTheirColours) {
  GridWorld w;
  ASSERT_TRUE(w.has_view(Role::kTracker));
  ASSERT_EQ(w.spec().view.tracker.width, kView * 12);
  ASSERT_EQ(w.spec().view.target.height, kView * 12);
  w.set_state(room(), {3, 2}, {8, 6});
  const Image tracker = view_image(w, Role::kTracker);
  ASSERT_EQ(tracker.width, kView * 12);
  auto at = [](const Image& img, int wx, int wy) { return img.get(wx * 12 + 6, wy * 12 + 6); };
  auto same = [](Rgb a, Rgb b) { return a.r == b.r && a.g == b.g && a.b == b.b; };
  const Rgb obstacle{40, 40, 40}, free{235, 235, 235};
  EXPECT_TRUE(same(at(tracker, kHalf, kHalf), kAgentColor.tracker)) << "the observer at the centre";
  EXPECT_TRUE(same(at(tracker, kHalf + 5, kHalf + 4), kAgentColor.target)) << "target at (8, 6)";
  EXPECT_TRUE(same(at(tracker, kHalf + 1, kHalf), obstacle)) << "the obstacle at (4, 2)";
  EXPECT_TRUE(same(at(tracker, kHalf + 1, kHalf + 1), free)) << "(4, 3) is free";
  EXPECT_TRUE(same(at(tracker, kHalf - 4, kHalf), obstacle)) << "off the map is an obstacle";
  const Image target = view_image(w, Role::kTarget);
  EXPECT_TRUE(same(at(target, kHalf, kHalf), kAgentColor.target));
  EXPECT_TRUE(same(at(target, kHalf - 5, kHalf - 4), kAgentColor.tracker));
  // Out of the window the other agent is not drawn: nowhere a pixel of its colour.
  GridMap open(30, 30, false);
  w.set_state(open, {10, 10}, {17, 10});
  const Image alone = view_image(w, Role::kTracker);
  for (int i = 0; i < alone.width * alone.height; ++i)
    ASSERT_FALSE(same(alone.get(i % alone.width, i / alone.width), kAgentColor.target)) << i;
}

TEST(GridView, SharedCellFollowsTheObservationRule) {
  for (auto rule : {GridWorldConfig::SharedCell::kSum, GridWorldConfig::SharedCell::kOwn}) {
    GridWorldConfig c;
    c.shared_cell = rule;
    GridWorld w(c);
    w.set_state(room(), {5, 5}, {5, 5});
    const Image img = view_image(w, Role::kTracker);
    const int centre = kHalf * 12 + 6;
    const Rgb middle = img.get(centre, centre), edge = img.get(centre - 4, centre);
    EXPECT_EQ(middle.b, rule == GridWorldConfig::SharedCell::kSum ? kAgentColor.target.b
                                                                  : kAgentColor.tracker.b);
    EXPECT_EQ(edge.b, kAgentColor.tracker.b) << "the observer around the other agent";
  }
}

// ---------------------------------------------------------------- determinism and cost

TEST(GridDeterminism, SameSeedSameMapAndStart) {
  for (MapKind kind : {MapKind::kBlock, MapKind::kMaze}) {
    GridWorld a(config(kind)), b(config(kind));
    Rng ra(77), rb(77);
    a.reset(ra);
    b.reset(rb);
    EXPECT_EQ(a.map().cells, b.map().cells);
    EXPECT_EQ(a.cell(Role::kTracker), b.cell(Role::kTracker));
    EXPECT_EQ(a.cell(Role::kTarget), b.cell(Role::kTarget));
    Rng rc(78);
    b.reset(rc);
    EXPECT_NE(a.map().cells, b.map().cells);
  }
}

TEST(GridCost, StepObserveAndWarmResetDoNotAllocate) {
  for (MapKind kind : {MapKind::kBlock, MapKind::kMaze}) {
    GridWorld w(config(kind));
    Rng rng(5);
    w.reset(rng);
    std::vector<float> a(169), b(169);
    const long before = advat::testing::allocations();
    for (int i = 0; i < 1000; ++i) {
      w.step({i % 4, (i / 3) % 4});
      w.observe(Role::kTracker, a.data());
      w.observe(Role::kTarget, b.data());
      (void)w.relation();
      (void)w.action_toward(Role::kTracker, 40, 40);
      if (i % 250 == 0) w.reset(rng);
    }
    EXPECT_EQ(advat::testing::allocations() - before, 0) << w.map_kind();
  }
}

}  // namespace
}  // namespace advat::gridworld

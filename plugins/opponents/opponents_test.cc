#include "opponents/opponents.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <deque>
#include <new>
#include <set>
#include <string>
#include <vector>

#include "advat/error.h"
#include "advat/registry.h"
#include "allocation_counter.h"
#include "opponents/astar.h"

namespace advat::opponents {
namespace {

// ------------------------------------------------------------------ a tiny hand-built world

// A grid from strings ('#' obstacle, '.' free, 'T' tracker start, 'G' target start; row 0 is
// y = 0). Actions 0 up (-y), 1 down (+y), 2 left (-x), 3 right (+x), optionally 4 no-op.
// Cells may be any size with any origin, so the policies are seen to use only the
// Occupancy's geometry, as they must in a 3D world.
class FakeWorld : public World {
 public:
  explicit FakeWorld(std::vector<std::string> rows, double cell = 1.0, double ox = 0, double oy = 0,
                     bool noop = false)
      : rows_(std::move(rows)),
        occ_(static_cast<int>(rows_[0].size()), static_cast<int>(rows_.size()), cell, ox, oy) {
    spec_.name = "fake";
    const int n = noop ? 5 : 4;
    spec_.num_actions = {n, n};
    spec_.observation = {{1, 1, 1}, {1, 1, 1}};
    spec_.noop_action = noop ? 4 : -1;
    std::vector<std::string> names = {"up", "down", "left", "right"};
    if (noop) names.push_back("noop");
    spec_.action_names = {names, names};  // the oracle bumps a wall by the move's name
    for (int y = 0; y < occ_.height(); ++y) {
      for (int x = 0; x < occ_.width(); ++x) {
        const char ch = rows_[y][x];
        occ_.set_blocked({x, y}, ch == '#');
        if (ch == 'T') start_.tracker = {x, y};
        if (ch == 'G') start_.target = {x, y};
      }
    }
    pos_ = start_;
  }

  const WorldSpec& spec() const override { return spec_; }
  Pose pose(Role r) const override { return {occ_.center_x(pos_[r]), occ_.center_y(pos_[r]), 0}; }
  Relation relation() const override {
    const Pose a = pose(Role::kTracker), b = pose(Role::kTarget);
    const double rho = std::hypot(b.x - a.x, b.y - a.y);
    return {rho, 0, rho <= 6 * occ_.cell_size()};
  }
  const Occupancy& occupancy() const override { return occ_; }
  int action_toward(Role r, double x, double y) const override {
    const Pose p = pose(r);
    const double dx = x - p.x, dy = y - p.y;
    if (dx == 0 && dy == 0 && spec_.noop_action >= 0) return spec_.noop_action;
    if (std::abs(dx) >= std::abs(dy)) return dx > 0 ? 3 : 2;
    return dy > 0 ? 1 : 0;
  }
  void reset(Rng&) override { pos_ = start_; }
  void step(const JointAction& a) override {
    for (Role r : kRoles) {
      if (frozen_[r] || a[r] == spec_.noop_action || a[r] >= 5) continue;  // 5, 6: turns
      ASSERT_TRUE(a[r] >= 0 && a[r] < 4) << "action " << a[r];
      const Cell n = neighbour(pos_[r], a[r]);
      if (occ_.free(n)) pos_[r] = n;
    }
  }
  void observe(Role, float* out) const override { out[0] = 0; }
  std::string map_kind() const override { return "fake"; }
  TopDown top_down() const override { return {}; }

  Cell cell(Role r) const { return pos_[r]; }
  void place(Role r, Cell c) { pos_[r] = c; }
  // Adds a no-op and turns in place (which change nothing here: the fake has no heading),
  // the actions the oracle's 3D standoff needs.
  void add_turn_actions() {
    spec_.num_actions = {7, 7};
    spec_.noop_action = 4;
    const std::vector<std::string> names = {"up",   "down",      "left",      "right",
                                            "noop", "turn_left", "turn_right"};
    spec_.action_names = {names, names};
  }
  void freeze(Role r, bool f = true) { frozen_[r] = f; }

 private:
  std::vector<std::string> rows_;
  Occupancy occ_;
  WorldSpec spec_;
  PerRole<Cell> start_, pos_;
  PerRole<bool> frozen_;
};

PolicyInput input_for(const World& w, Role r, int t = 0) {
  PolicyInput in;
  in.role = r;
  in.t = t;
  in.world = &w;
  return in;
}

// Builds a registered policy for `spec` with its adapted defaults plus overrides.
std::unique_ptr<Policy> make(const std::string& name, const WorldSpec& spec, Role role,
                             const std::vector<std::pair<std::string, ParamValue>>& set = {}) {
  const PolicyEntry& e = Registry::global().policies.get(name);
  ParamSpecs specs = e.params;
  if (e.adapt_defaults) e.adapt_defaults(spec, specs);
  Params p = Params::defaults(specs, "policy '" + name + "'");
  for (const auto& [k, v] : set) p.set(k, v);
  return e.make(p, PolicyContext{&spec, role});
}

Occupancy occupancy_from(const std::vector<std::string>& rows) {
  Occupancy o(static_cast<int>(rows[0].size()), static_cast<int>(rows.size()));
  for (int y = 0; y < o.height(); ++y) {
    for (int x = 0; x < o.width(); ++x) o.set_blocked({x, y}, rows[y][x] == '#');
  }
  return o;
}

// Breadth-first distance in moves, or -1: the reference A* must agree with.
int bfs_distance(const Occupancy& o, Cell s, Cell g) {
  if (!o.inside(s) || o.blocked(g)) return -1;
  std::vector<int> d(o.width() * o.height(), -1);
  std::deque<Cell> q{s};
  d[s.y * o.width() + s.x] = 0;
  while (!q.empty()) {
    Cell c = q.front();
    q.pop_front();
    if (c == g) return d[c.y * o.width() + c.x];
    for (Cell n :
         {Cell{c.x, c.y - 1}, Cell{c.x, c.y + 1}, Cell{c.x - 1, c.y}, Cell{c.x + 1, c.y}}) {
      if (o.blocked(n) || d[n.y * o.width() + n.x] >= 0) continue;
      d[n.y * o.width() + n.x] = d[c.y * o.width() + c.x] + 1;
      q.push_back(n);
    }
  }
  return -1;
}

void expect_valid_path(const Occupancy& o, const std::vector<Cell>& p, Cell s, Cell g) {
  ASSERT_FALSE(p.empty());
  EXPECT_EQ(p.front(), s);
  EXPECT_EQ(p.back(), g);
  for (size_t i = 0; i < p.size(); ++i) {
    if (i > 0) {
      EXPECT_TRUE(o.free(p[i])) << "cell " << i << " blocked";
    }
    if (i + 1 < p.size()) {
      EXPECT_EQ(std::abs(p[i].x - p[i + 1].x) + std::abs(p[i].y - p[i + 1].y), 1)
          << "cells " << i << " and " << i + 1 << " not 4-adjacent";
    }
  }
}

// ------------------------------------------------------------------------------ A*

const std::vector<std::string> kSnake = {
    "T....", "####.", ".....", ".####", "....G",
};

TEST(AStar, ShortestPathOnHandMaps) {
  AStar a;
  Occupancy open = occupancy_from({".....", ".....", ".....", ".....", "....."});
  const auto& p = a.find_path(open, {0, 0}, {4, 4});
  EXPECT_EQ(p.size(), 9u);  // 8 moves
  expect_valid_path(open, p, {0, 0}, {4, 4});

  Occupancy snake = occupancy_from(kSnake);
  const auto& q = a.find_path(snake, {0, 0}, {4, 4});
  EXPECT_EQ(q.size(), 17u);  // 4 + 2 + 4 + 2 + 4 moves, the only way through
  expect_valid_path(snake, q, {0, 0}, {4, 4});

  // A wall with one gap: around through the gap at (2, 4).
  Occupancy gap = occupancy_from({".....", "..#..", "..#..", "..#..", "....."});
  EXPECT_EQ(a.find_path(gap, {0, 2}, {4, 2}).size(), 9u);
  EXPECT_EQ(a.find_path(gap, {1, 2}, {1, 2}), std::vector<Cell>({{1, 2}}));
}

TEST(AStar, UnreachableBlockedOrOffGridGoalGivesEmpty) {
  AStar a;
  Occupancy o = occupancy_from({"..#..", "..#..", "###..", ".....", "....."});
  EXPECT_TRUE(a.find_path(o, {0, 0}, {4, 4}).empty());  // (0,0) is walled in
  EXPECT_TRUE(a.find_path(o, {4, 4}, {0, 0}).empty());
  EXPECT_TRUE(a.find_path(o, {4, 4}, {2, 1}).empty());   // goal is an obstacle
  EXPECT_TRUE(a.find_path(o, {4, 4}, {9, 9}).empty());   // goal off the grid
  EXPECT_TRUE(a.find_path(o, {-1, 0}, {4, 4}).empty());  // start off the grid
  Occupancy walls(4, 4);
  walls.fill(true);
  EXPECT_TRUE(a.find_path(walls, {0, 0}, {3, 3}).empty());
  // A blocked start is allowed: the agent stands there.
  EXPECT_EQ(a.find_path(o, {2, 2}, {3, 2}).size(), 2u);
}

class AStarBothHeuristics : public ::testing::TestWithParam<Heuristic> {};

TEST_P(AStarBothHeuristics, AgreesWithBreadthFirstSearchOnRandomMaps) {
  AStar a(GetParam());
  Rng rng(7);
  int reachable = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const int w = 3 + static_cast<int>(rng.uniform_int(uint64_t{25}));
    const int h = 3 + static_cast<int>(rng.uniform_int(uint64_t{25}));
    Occupancy o(w, h);
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) o.set_blocked({x, y}, rng.bernoulli(0.3));
    }
    Cell s{int(rng.uniform_int(uint64_t(w))), int(rng.uniform_int(uint64_t(h)))};
    Cell g{int(rng.uniform_int(uint64_t(w))), int(rng.uniform_int(uint64_t(h)))};
    o.set_blocked(s, false);
    const int d = bfs_distance(o, s, g);
    const auto& p = a.find_path(o, s, g);
    if (d < 0) {
      EXPECT_TRUE(p.empty()) << "trial " << trial;
    } else {
      ++reachable;
      ASSERT_EQ(static_cast<int>(p.size()), d + 1) << "trial " << trial;
      expect_valid_path(o, p, s, g);
    }
  }
  EXPECT_GT(reachable, 100);
}

INSTANTIATE_TEST_SUITE_P(Heuristics, AStarBothHeuristics,
                         ::testing::Values(Heuristic::kManhattan, Heuristic::kEuclidean));

// Direction changes along a path of 4-adjacent cells.
int turns_of(const std::vector<Cell>& p) {
  int turns = 0;
  for (size_t i = 2; i < p.size(); ++i)
    turns += (p[i].x - p[i - 1].x != p[i - 1].x - p[i - 2].x) ||
             (p[i].y - p[i - 1].y != p[i - 1].y - p[i - 2].y);
  return turns;
}

TEST(AStar, EuclideanGivesStaircasesManhattanLShapes) {
  Occupancy o(30, 30);
  AStar manhattan, euclidean(Heuristic::kEuclidean);
  const std::vector<Cell> l = manhattan.find_path(o, {2, 2}, {22, 22});
  const std::vector<Cell> stairs = euclidean.find_path(o, {2, 2}, {22, 22});
  ASSERT_EQ(l.size(), 41u);
  ASSERT_EQ(stairs.size(), 41u);  // equally short
  EXPECT_EQ(turns_of(l), 1);
  // Nearest the diagonal: runs of about one cell (the reference code's paths).
  EXPECT_GE(turns_of(stairs), 30);
}

TEST(AStar, DeterministicAcrossCallsAndInstances) {
  Occupancy o(30, 30);  // open: very many shortest paths, so tie-breaking decides
  for (int i = 5; i < 25; ++i) o.set_blocked({i, 15}, true);
  AStar a, b;
  const std::vector<Cell> first = a.find_path(o, {2, 28}, {27, 1});
  a.find_path(occupancy_from(kSnake), {0, 0}, {4, 4});  // reuse buffers on another map
  EXPECT_EQ(a.find_path(o, {2, 28}, {27, 1}), first);
  EXPECT_EQ(b.find_path(o, {2, 28}, {27, 1}), first);
  EXPECT_GT(a.expanded(), 0);
}

TEST(AStar, TieBreakingIsFixed) {
  // Among the 6 shortest paths across an open 3 x 3 grid, the order (f, then h, then cell
  // index) and the neighbour order (up, down, left, right) pick this one on every platform.
  AStar a;
  Occupancy o(3, 3);
  EXPECT_EQ(a.find_path(o, {0, 0}, {2, 2}),
            std::vector<Cell>({{0, 0}, {1, 0}, {2, 0}, {2, 1}, {2, 2}}));
}

// ------------------------------------------------------------------- random and still

TEST(RandomPolicy, UniformOverActions) {
  FakeWorld w(kSnake);
  auto p = make("random", w.spec(), Role::kTarget);
  Rng rng(1);
  std::vector<int> count(4);
  const int n = 40000;
  for (int i = 0; i < n; ++i) ++count.at(p->act(input_for(w, Role::kTarget), rng));
  for (int c : count) EXPECT_NEAR(c, n / 4, n / 40);
}

TEST(StillPolicy, PlaysNoopOrRefusesAWorldWithout) {
  FakeWorld without(kSnake);
  try {
    make("still", without.spec(), Role::kTarget);
    FAIL() << "expected advat::Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("needs a world with a no-op action"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("world.noop=true"), std::string::npos);
  }
  FakeWorld with(kSnake, 1.0, 0, 0, /*noop=*/true);
  auto p = make("still", with.spec(), Role::kTarget);
  Rng rng(2);
  for (int i = 0; i < 50; ++i) EXPECT_EQ(p->act(input_for(with, Role::kTarget), rng), 4);
}

// ---------------------------------------------------------------------------- rambler

struct Holds {
  std::vector<int> lengths;
  bool constant_within = true;
};

// Plays `steps` actions and splits them into holds by remaining().
Holds record_holds(Policy& p, const World& w, int steps, uint64_t seed) {
  auto& ram = dynamic_cast<RamblerPolicy&>(p);
  Rng rng(seed);
  Holds h;
  int left = 0, action = -1;
  for (int i = 0; i < steps; ++i) {
    const int a = p.act(input_for(w, Role::kTarget, i), rng);
    if (left == 0) {
      h.lengths.push_back(ram.remaining() + 1);
      action = a;
    } else if (a != action) {
      h.constant_within = false;
    }
    left = ram.remaining();
  }
  if (left != 0) h.lengths.pop_back();  // the last hold was cut short
  return h;
}

TEST(RamblerPolicy, HoldsEachActionForNInRange) {
  FakeWorld w(kSnake);
  auto p = make("rambler", w.spec(), Role::kTarget);
  Holds h = record_holds(*p, w, 50000, 3);
  EXPECT_TRUE(h.constant_within);
  std::vector<int> hist(12);
  double sum = 0;
  for (int n : h.lengths) {
    ASSERT_GE(n, 1);
    ASSERT_LE(n, 9);
    ++hist[n];
    sum += n;
  }
  for (int n = 1; n <= 9; ++n) EXPECT_GT(hist[n], 0.8 * h.lengths.size() / 9) << "n=" << n;
  EXPECT_NEAR(sum / h.lengths.size(), 5.0, 0.1);
}

TEST(RamblerPolicy, FixedHoldAndSequenceMode) {
  FakeWorld w(kSnake);
  auto fixed = make("rambler", w.spec(), Role::kTarget,
                    {{"hold_min", int64_t{3}}, {"hold_max", int64_t{3}}});
  Holds h = record_holds(*fixed, w, 3000, 4);
  EXPECT_TRUE(h.constant_within);
  for (int n : h.lengths) ASSERT_EQ(n, 3);

  auto seq = make("rambler", w.spec(), Role::kTarget, {{"sequence_prob", 1.0}});
  Holds s = record_holds(*seq, w, 3000, 4);
  EXPECT_FALSE(s.constant_within);  // fresh actions inside a hold
  for (int n : s.lengths) ASSERT_LE(n, 9);
}

// The reference code draws the next plan on the last step of the current one, and a new hold
// takes that step: with n = 3 and holds only, the first plan keeps 2 steps, every later one 3,
// each starting a step early.
TEST(RamblerPolicy, HoldOverlapStartsEachHoldOnTheLastStepOfThePlanBefore) {
  FakeWorld w(kSnake);
  for (bool overlap : {false, true}) {
    auto p = make("rambler", w.spec(), Role::kTarget,
                  {{"hold_min", int64_t{3}}, {"hold_max", int64_t{3}}, {"hold_overlap", overlap}});
    Rng rng(6);
    std::vector<int> a;
    for (int i = 0; i < 3000; ++i) a.push_back(p->act(input_for(w, Role::kTarget, i), rng));
    const int first = overlap ? 2 : 3;  // blocks [0, first), then every 3 steps
    for (int i = 1; i < first; ++i) ASSERT_EQ(a[i], a[0]);
    int changes_off_boundary = 0;
    for (int i = first; i + 2 < int(a.size()); i += 3) {
      ASSERT_EQ(a[i + 1], a[i]) << "overlap " << overlap << " step " << i;
      ASSERT_EQ(a[i + 2], a[i]) << "overlap " << overlap << " step " << i;
    }
    // A block boundary one step later would show changes inside these blocks.
    for (int i = first + 1; i + 2 < int(a.size()); i += 3) changes_off_boundary += a[i + 2] != a[i];
    EXPECT_GT(changes_off_boundary, 500) << overlap;
  }
}

TEST(RamblerPolicy, FirstSequenceMakesOnlyTheFirstPlanRandom) {
  FakeWorld w(kSnake);
  auto p = make("rambler", w.spec(), Role::kTarget,
                {{"hold_min", int64_t{9}}, {"hold_max", int64_t{9}}, {"first_sequence", true}});
  int first_plan_changes = 0, later_changes = 0;
  for (uint64_t episode = 0; episode < 50; ++episode) {
    p->reset();
    Rng rng(100 + episode);
    std::vector<int> a;
    for (int i = 0; i < 27; ++i) a.push_back(p->act(input_for(w, Role::kTarget, i), rng));
    for (int i = 1; i < 9; ++i) first_plan_changes += a[i] != a[i - 1];
    for (int i = 10; i < 27; ++i) later_changes += i % 9 != 0 && a[i] != a[i - 1];
  }
  EXPECT_GT(first_plan_changes, 200);  // about 3/4 of 400 steps
  EXPECT_EQ(later_changes, 0);         // holds after the first plan
}

TEST(RamblerPolicy, CodeProfileIsACoinFlipIn2dOnly) {
  const PolicyEntry& e = Registry::global().policies.get("rambler");
  for (WorldFamily f : {WorldFamily::kGrid2d, WorldFamily::kPhysics3d}) {
    WorldSpec ws;
    ws.family = f;
    ParamSpecs specs = e.params;
    e.adapt_defaults(ws, specs);
    const Params code = Params::defaults(specs, "r", "code");
    const bool grid = f == WorldFamily::kGrid2d;
    EXPECT_EQ(code.get_double("sequence_prob"), grid ? 0.5 : 0.0);
    EXPECT_EQ(code.get_bool("hold_overlap"), grid);
    EXPECT_EQ(code.get_bool("first_sequence"), grid);
    EXPECT_EQ(Params::defaults(specs, "r").get_double("sequence_prob"), 0.0);
  }
}

TEST(RamblerPolicy, Defaults3dAndErrorsAndDeterminism) {
  WorldSpec ws3;
  ws3.name = "three_d";
  ws3.family = WorldFamily::kPhysics3d;
  ws3.num_actions = {7, 7};
  const PolicyEntry& e = Registry::global().policies.get("rambler");
  ParamSpecs specs = e.params;
  e.adapt_defaults(ws3, specs);
  EXPECT_EQ(Params::defaults(specs, "r").get_int("hold_max"), 20);
  EXPECT_EQ(Params::defaults(e.params, "r").get_int("hold_max"), 9);

  EXPECT_THROW(
      make("rambler", ws3, Role::kTarget, {{"hold_min", int64_t{5}}, {"hold_max", int64_t{4}}}),
      Error);

  FakeWorld w(kSnake);
  auto a = make("rambler", w.spec(), Role::kTarget);
  auto b = make("rambler", w.spec(), Role::kTarget);
  Rng ra(9), rb(9);
  for (int i = 0; i < 500; ++i) {
    ASSERT_EQ(a->act(input_for(w, Role::kTarget), ra), b->act(input_for(w, Role::kTarget), rb));
  }
}

// -------------------------------------------------------------------------- navigator

const std::vector<std::string> kRooms = {
    "##########", "#....#...#", "#.G..#...#", "#....#...#",
    "#.##...#.#", "#....#...#", "#.T..#...#", "##########",
};

// Runs the navigator as the target. Checks that every goal is reached along a shortest path
// (no wasted step) before the next one is drawn; returns how many goals were reached.
int run_navigator(FakeWorld& w, int steps, uint64_t seed) {
  auto p = make("navigator", w.spec(), Role::kTarget);
  auto& nav = dynamic_cast<NavigatorPolicy&>(*p);
  w.freeze(Role::kTracker);
  Rng rng(seed);
  p->reset();
  int reached = 0, goals = 0, since_goal = 0, planned_moves = 0;
  Cell goal{};
  AStar check;
  for (int t = 0; t < steps; ++t) {
    const Cell here = w.cell(Role::kTarget);
    const int a = p->act(input_for(w, Role::kTarget, t), rng);
    if (nav.goals_set() != goals) {
      if (goals > 0) {
        EXPECT_EQ(here, goal) << "new goal before reaching the old one, t=" << t;
        EXPECT_EQ(since_goal, planned_moves) << "not a shortest path, t=" << t;
        ++reached;
      }
      goals = nav.goals_set();
      goal = nav.goal();
      EXPECT_TRUE(w.occupancy().free(goal));
      EXPECT_NE(goal, here);
      planned_moves = static_cast<int>(check.find_path(w.occupancy(), here, goal).size()) - 1;
      EXPECT_EQ(static_cast<int>(nav.path().size()) - 1, planned_moves);
      since_goal = 0;
    }
    EXPECT_EQ(nav.goals_set(), goals);
    w.step({0, a});
    ++since_goal;
  }
  EXPECT_EQ(nav.random_steps(), 0);
  return reached;
}

TEST(NavigatorPolicy, ReachesGoalsAlongShortestPathsAndReplans) {
  FakeWorld w(kRooms);
  EXPECT_GE(run_navigator(w, 400, 11), 20);
}

TEST(NavigatorPolicy, GoalRadiusCountsInWorldUnits) {
  FakeWorld w(kRooms, 0.25, -3.0, 2.0);
  auto p = make("navigator", w.spec(), Role::kTarget);
  auto& nav = dynamic_cast<NavigatorPolicy&>(*p);
  Rng rng(12);
  int goals = 0, reached = 0;
  Cell goal{};
  for (int t = 0; t < 400; ++t) {
    const Pose me = w.pose(Role::kTarget);
    const int a = p->act(input_for(w, Role::kTarget, t), rng);
    if (nav.goals_set() != goals) {
      if (goals > 0) {
        const double d =
            std::hypot(me.x - w.occupancy().center_x(goal), me.y - w.occupancy().center_y(goal));
        EXPECT_LE(d, 0.5 + 1e-9);
        EXPECT_GT(d, 0.0) << "with 0.25 cells a 0.5 radius ends two cells early";
        ++reached;
      }
      goals = nav.goals_set();
      goal = nav.goal();
    }
    w.step({0, a});
  }
  EXPECT_GE(reached, 20);
}

TEST(NavigatorPolicy, FallsBackToRandomStepsWhenNothingIsReachable) {
  FakeWorld walls({"###", "#T#", "###"});  // only its own cell is free
  auto p = make("navigator", walls.spec(), Role::kTarget);
  auto& nav = dynamic_cast<NavigatorPolicy&>(*p);
  Rng rng(5);
  std::set<int> actions;
  for (int t = 0; t < 200; ++t) {
    const int a = p->act(input_for(walls, Role::kTarget, t), rng);
    ASSERT_TRUE(a >= 0 && a < 4);
    actions.insert(a);
    walls.step({0, a});
  }
  EXPECT_EQ(nav.random_steps(), 200);
  EXPECT_EQ(nav.goals_set(), 0);
  EXPECT_EQ(actions.size(), 4u);  // random, not a fixed move

  // Everything blocked, even the agent's own cell.
  FakeWorld all({"###", "###"});
  auto q = make("navigator", all.spec(), Role::kTarget);
  for (int t = 0; t < 20; ++t) q->act(input_for(all, Role::kTarget, t), rng);
  EXPECT_EQ(dynamic_cast<NavigatorPolicy&>(*q).random_steps(), 20);

  // Walled into a pocket while free cells exist elsewhere: draws fail, it walks randomly,
  // and it plans again as soon as it is released.
  FakeWorld pocket({"#####.....", "#T#.......", "#####....."});
  auto r = make("navigator", pocket.spec(), Role::kTarget);
  auto& rn = dynamic_cast<NavigatorPolicy&>(*r);
  for (int t = 0; t < 30; ++t) pocket.step({0, r->act(input_for(pocket, Role::kTarget, t), rng)});
  EXPECT_EQ(rn.random_steps(), 30);
  pocket.place(Role::kTarget, {5, 1});
  r->act(input_for(pocket, Role::kTarget, 30), rng);
  EXPECT_EQ(rn.goals_set(), 1);
  EXPECT_EQ(rn.random_steps(), 30);
}

TEST(NavigatorPolicy, DrawsANewGoalWhenStuck) {
  FakeWorld w(kRooms);
  auto p = make("navigator", w.spec(), Role::kTarget, {{"stuck_steps", int64_t{4}}});
  auto& nav = dynamic_cast<NavigatorPolicy&>(*p);
  w.freeze(Role::kTarget);  // its moves never happen
  Rng rng(6);
  for (int t = 0; t < 40; ++t) w.step({0, p->act(input_for(w, Role::kTarget, t), rng)});
  // A goal at t = 0, then a new one every 4 steps without progress.
  EXPECT_EQ(nav.goals_set(), 10);
}

TEST(NavigatorPolicy, RockingAcrossACellBoundaryIsNotProgress) {
  // In 3D a navigator pressed against an obstacle can rock across one cell boundary for
  // ever: into the next cells of its path and back. Only a cell further along the path than
  // it has ever been counts as progress, so it gives up the goal after stuck_steps.
  FakeWorld w(kRooms);
  auto p = make("navigator", w.spec(), Role::kTarget, {{"stuck_steps", int64_t{4}}});
  auto& nav = dynamic_cast<NavigatorPolicy&>(*p);
  Rng rng(6);
  Cell back = w.cell(Role::kTarget);
  for (int t = 0; t < 60; ++t) {
    if (t % 3 == 0) back = w.cell(Role::kTarget);
    w.step({0, p->act(input_for(w, Role::kTarget, t), rng)});
    if (t % 3 == 2) w.place(Role::kTarget, back);  // pushed back two cells
  }
  // Each goal: two steps forward, pushed back, then four steps without new ground.
  EXPECT_GE(nav.goals_set(), 6);
}

TEST(NavigatorPolicy, DeterministicGivenRngAndResetClearsThePlan) {
  std::vector<int> runs[2];
  for (auto& actions : runs) {
    FakeWorld w(kRooms);
    auto p = make("navigator", w.spec(), Role::kTarget);
    Rng rng(21);
    for (int t = 0; t < 300; ++t) {
      actions.push_back(p->act(input_for(w, Role::kTarget, t), rng));
      w.step({0, actions.back()});
    }
    p->reset();
    EXPECT_FALSE(dynamic_cast<NavigatorPolicy&>(*p).has_goal());
  }
  EXPECT_EQ(runs[0], runs[1]);
}

// ----------------------------------------------------------------------------- oracle

TEST(OraclePolicy, ReachesAStillTargetAndStaysOnIt) {
  for (bool noop : {false, true}) {
    FakeWorld w(kSnake, 1.0, 0, 0, noop);
    auto p = make("oracle", w.spec(), Role::kTracker);
    w.freeze(Role::kTarget);
    Rng rng(8);
    int t = 0;
    for (; t < 100 && w.cell(Role::kTracker) != w.cell(Role::kTarget); ++t) {
      w.step({p->act(input_for(w, Role::kTracker, t), rng), 0});
    }
    EXPECT_EQ(t, 16) << "the snake's only path is 16 moves";
    for (int k = 0; k < 20; ++k) {
      const int a = p->act(input_for(w, Role::kTracker, t + k), rng);
      if (noop) {
        EXPECT_EQ(a, 4);
      }
      w.step({a, 0});
      ASSERT_EQ(w.cell(Role::kTracker), w.cell(Role::kTarget)) << "left the target, noop=" << noop;
    }
  }
}

TEST(OraclePolicy, StandoffChaseGoesAroundAWallBetweenItAndTheTarget) {
  // The target is in view (within 6 cells) but a wall stands on the straight line: heading
  // straight for it would push into the wall for ever, so the oracle follows A* around.
  FakeWorld w({"...#....", ".T.#..G.", "...#....", "........"});
  w.add_turn_actions();
  auto p = make("oracle", w.spec(), Role::kTracker, {{"standoff", 1.0}});
  w.freeze(Role::kTarget);
  Rng rng(3);
  int t = 0;
  for (; t < 40 && w.relation().rho > 1.5; ++t)
    w.step({p->act(input_for(w, Role::kTracker, t), rng), 4});
  EXPECT_LE(w.relation().rho, 1.5)
      << "stuck at x " << w.cell(Role::kTracker).x << " y " << w.cell(Role::kTracker).y;
  EXPECT_LE(t, 12) << "A* around the wall is 9 moves";
}

TEST(OraclePolicy, CatchesARamblerAndNeverLetsItGetAway) {
  FakeWorld w(kRooms);
  auto oracle = make("oracle", w.spec(), Role::kTracker);
  auto ram = make("rambler", w.spec(), Role::kTarget);
  Rng ro(1), rr(2);
  AStar a;
  int caught_at = -1;
  for (int t = 0; t < 500; ++t) {
    const int a1 = oracle->act(input_for(w, Role::kTracker, t), ro);
    const int a2 = ram->act(input_for(w, Role::kTarget, t), rr);
    w.step({a1, a2});
    const int d =
        static_cast<int>(
            a.find_path(w.occupancy(), w.cell(Role::kTracker), w.cell(Role::kTarget)).size()) -
        1;
    if (caught_at < 0 && d == 0) caught_at = t;
    // Once caught, the target is never more than two moves away: one for its step, one for
    // the oracle's hold when it has no blocked neighbour to bump into.
    if (caught_at >= 0) {
      ASSERT_LE(d, 2) << "t=" << t;
    }
  }
  EXPECT_GE(caught_at, 0);
  EXPECT_LT(caught_at, 100);
}

TEST(ScriptedPolicies, NoAllocationPerStepAfterWarmUp) {
  FakeWorld w(kRooms);
  auto oracle = make("oracle", w.spec(), Role::kTracker);
  auto nav = make("navigator", w.spec(), Role::kTarget);
  Rng ro(3), rn(4);
  auto play = [&](int steps) {
    for (int t = 0; t < steps; ++t) {
      const int a1 = oracle->act(input_for(w, Role::kTracker, t), ro);
      const int a2 = nav->act(input_for(w, Role::kTarget, t), rn);
      w.step({a1, a2});
    }
  };
  play(2000);
  const long before = advat::testing::allocations();
  play(2000);
  EXPECT_EQ(advat::testing::allocations() - before, 0);
  EXPECT_GT(dynamic_cast<NavigatorPolicy&>(*nav).goals_set(), 100);
}

TEST(OraclePolicy, TrackerOnly) {
  FakeWorld w(kSnake);
  EXPECT_FALSE(Registry::global().policies.get("oracle").for_target);
  EXPECT_THROW(make("oracle", w.spec(), Role::kTarget), Error);
}

}  // namespace
}  // namespace advat::opponents

// Scripted policies (paper 4.2): the baseline targets Rambler and Navigator, a uniform random
// and a standing agent, and the oracle tracker used as a privileged upper bound. They read
// true state only through PolicyInput::world (WorldView), so they drive any world that
// implements it: the 2D grid, or a 3D world whose occupancy cells are a fraction of a metre.
// All randomness comes from the Rng passed to act(), so same seed, same moves.
#pragma once

#include <vector>

#include "advat/policy.h"
#include "opponents/astar.h"

namespace advat::opponents {

// A uniformly random action every step.
class RandomPolicy : public Policy {
 public:
  explicit RandomPolicy(int num_actions) : num_actions_(num_actions) {}
  int act(const PolicyInput& in, Rng& rng) override;

 private:
  int num_actions_;
};

// Always the world's no-op action.
class StillPolicy : public Policy {
 public:
  explicit StillPolicy(int noop_action) : noop_(noop_action) {}
  int act(const PolicyInput& in, Rng& rng) override { return noop_; }

 private:
  int noop_;
};

struct RamblerParams {
  int hold_min = 1, hold_max = 9;  // n is uniform in [hold_min, hold_max]
  double sequence_prob = 0;        // chance a plan is a fresh random sequence instead
  // The next plan is drawn on the last step of the current one, and a held action takes that
  // step over: it lasts n + 1 steps and the plan before it one step less (reference code).
  bool hold_overlap = false;
  bool first_sequence = false;  // an episode's first plan is a random sequence (reference code)
};

// Ram: plans of n steps, n uniform in [hold_min, hold_max] (paper: [1, 10)): one random action
// repeated n times or, with probability sequence_prob, n fresh random actions (the reference
// code flips a coin: 0.5, with hold_overlap).
class RamblerPolicy : public Policy {
 public:
  RamblerPolicy(int num_actions, const RamblerParams& p) : num_actions_(num_actions), p_(p) {}
  void reset() override {
    remaining_ = 0;
    first_plan_ = true;
  }
  int act(const PolicyInput& in, Rng& rng) override;
  // Steps left in the current plan, after the last act().
  int remaining() const { return remaining_; }

 private:
  void start_plan(Rng& rng);
  int num_actions_;
  RamblerParams p_;
  int action_ = 0, remaining_ = 0;
  bool sequence_ = false, first_plan_ = true;
};

struct NavigatorParams {
  double goal_radius = 0.5;  // world units; the goal's own cell always counts as reached
  int stuck_steps = 10;      // steps without moving along the path before a new goal
  int goal_draws = 5;        // goals tried per planning attempt before walking randomly
  Heuristic heuristic = Heuristic::kManhattan;  // which of the shortest paths it walks
};

// Nav: A* to a uniform random free goal cell, followed waypoint by waypoint with
// WorldView::action_toward; a new goal on arrival or when stuck. If none of goal_draws goals
// is reachable it takes one random step and tries again on the next step. The free cells are
// collected once per episode (the map is taken to be static within an episode).
class NavigatorPolicy : public Policy {
 public:
  NavigatorPolicy(int num_actions, const NavigatorParams& p)
      : num_actions_(num_actions), p_(p), astar_(p.heuristic) {}
  void reset() override;
  int act(const PolicyInput& in, Rng& rng) override;

  bool has_goal() const { return has_goal_; }
  Cell goal() const { return goal_; }
  int goals_set() const { return goals_set_; }             // since reset()
  int random_steps() const { return random_steps_; }       // fallback steps since reset()
  const std::vector<Cell>& path() const { return path_; }  // current plan, start to goal

 private:
  void collect_free_cells(const Occupancy& occ);
  bool new_goal(const Occupancy& occ, const Pose& me, Cell from, Rng& rng);
  bool reached(const Occupancy& occ, const Pose& me, Cell cur, Cell goal) const;
  // Moves pos_ to cur's place on the path; false when cur is not on it.
  bool locate(Cell cur);

  int num_actions_;
  NavigatorParams p_;
  AStar astar_;
  std::vector<int> free_cells_;  // indices y * width + x
  int free_w_ = -1, free_h_ = -1;
  std::vector<Cell> path_;
  size_t pos_ = 0;  // index of the agent's cell in path_
  // Fewest cells left to the goal so far (across replans to it): progress means beating it,
  // so rocking back and forth across a cell boundary is no progress.
  size_t best_left_ = 0;
  Cell goal_;
  bool has_goal_ = false;
  int since_progress_ = 0, goals_set_ = 0, random_steps_ = 0;
};

// The oracle tracker: A* from its cell to the target's current cell every step, one action
// along the path. On the target's cell it holds: the no-op if the world has one, else a move
// into a blocked neighbour, else a random move. When no path exists (the target is cut off,
// or stands in a cell the map calls blocked) it heads straight for the target.
// With standoff > 0 (3D, where rho* = 2.5 m) the oracle keeps that distance instead of
// driving onto the target: near it, it turns to face it, backs up when too close and
// otherwise waits; farther away it heads straight for a target it sees with no blocked cell
// in between, and follows A* otherwise. This needs the world's turn_left, turn_right, backward and
// no-op actions; without them it only approaches.
struct OracleStandoff {
  double distance = 0, band = 0.5, face_deg = 15;  // half a 30-degree turn: no overshoot
  int turn_left = -1, turn_right = -1, backward = -1, noop = -1;
  bool usable() const { return distance > 0 && turn_left >= 0 && turn_right >= 0 && noop >= 0; }
};

class OraclePolicy : public Policy {
 public:
  explicit OraclePolicy(int num_actions, OracleStandoff standoff = {})
      : num_actions_(num_actions), standoff_(standoff) {}
  int act(const PolicyInput& in, Rng& rng) override;

 private:
  int hold(const WorldView& w, Role self, Cell at, Rng& rng) const;
  int num_actions_;
  OracleStandoff standoff_;
  AStar astar_;
};

}  // namespace advat::opponents

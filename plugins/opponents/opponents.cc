#include "opponents/opponents.h"

#include <cmath>
#include <memory>
#include <string>

#include "advat/error.h"
#include "advat/registry.h"

namespace advat::opponents {
namespace {


const WorldView& privileged(const PolicyInput& in, const char* policy) {
  if (in.world == nullptr) {
    throw Error(std::string("policy '") + policy +
                "' reads the world's true state, but PolicyInput::world is null");
  }
  return *in.world;
}

int random_action(int num_actions, Rng& rng) {
  return static_cast<int>(rng.uniform_int(static_cast<uint64_t>(num_actions)));
}

}  // namespace

int RandomPolicy::act(const PolicyInput& in, Rng& rng) { return random_action(num_actions_, rng); }

void RamblerPolicy::start_plan(Rng& rng) {
  remaining_ = static_cast<int>(rng.uniform_int(int64_t{p_.hold_min}, int64_t{p_.hold_max}));
  // Only draw when the switch is on, so the paper's default consumes the same stream as a
  // rambler that has no such switch.
  sequence_ = p_.sequence_prob > 0 && rng.bernoulli(p_.sequence_prob);
  action_ = random_action(num_actions_, rng);
}

int RamblerPolicy::act(const PolicyInput& in, Rng& rng) {
  if (remaining_ == 0) {
    start_plan(rng);
    if (first_plan_ && p_.first_sequence) sequence_ = true;
  } else if (sequence_) {
    action_ = random_action(num_actions_, rng);
  }
  first_plan_ = false;
  --remaining_;
  const int action = action_;
  if (p_.hold_overlap && remaining_ == 0) {
    start_plan(rng);
    if (!sequence_) return action_;  // the new hold takes this step over
  }
  return action;
}

// ---------------------------------------------------------------------------- navigator

void NavigatorPolicy::reset() {
  has_goal_ = false;
  free_w_ = free_h_ = -1;  // the map may change between episodes
  path_.clear();
  pos_ = 0;
  since_progress_ = goals_set_ = random_steps_ = 0;
}

void NavigatorPolicy::collect_free_cells(const Occupancy& occ) {
  free_cells_.clear();
  for (int y = 0; y < occ.height(); ++y) {
    for (int x = 0; x < occ.width(); ++x) {
      if (occ.free({x, y})) free_cells_.push_back(y * occ.width() + x);
    }
  }
  free_w_ = occ.width();
  free_h_ = occ.height();
}

bool NavigatorPolicy::new_goal(const Occupancy& occ, const Pose& me, Cell from, Rng& rng) {
  has_goal_ = false;
  if (free_cells_.empty()) return false;
  for (int draw = 0; draw < p_.goal_draws; ++draw) {
    const int i = free_cells_[rng.uniform_int(static_cast<uint64_t>(free_cells_.size()))];
    const Cell g{i % occ.width(), i / occ.width()};
    if (reached(occ, me, from, g)) continue;  // nowhere to go: counts as a failed draw
    const std::vector<Cell>& p = astar_.find_path(occ, from, g);
    if (p.size() < 2) continue;
    path_.assign(p.begin(), p.end());
    pos_ = 0;
    best_left_ = path_.size() - 1;
    goal_ = g;
    has_goal_ = true;
    since_progress_ = 0;
    ++goals_set_;
    return true;
  }
  return false;
}

bool NavigatorPolicy::reached(const Occupancy& occ, const Pose& me, Cell cur, Cell goal) const {
  return cur == goal ||
         std::hypot(me.x - occ.center_x(goal), me.y - occ.center_y(goal)) <= p_.goal_radius;
}

bool NavigatorPolicy::locate(Cell cur) {
  // Usually the agent is where it was or one cell further; a shortest path has no repeated
  // cells, so the first match is the place.
  for (size_t k = pos_; k < path_.size(); ++k) {
    if (path_[k] == cur) {
      pos_ = k;
      return true;
    }
  }
  for (size_t k = 0; k < pos_; ++k) {
    if (path_[k] == cur) {
      pos_ = k;
      return true;
    }
  }
  return false;
}

int NavigatorPolicy::act(const PolicyInput& in, Rng& rng) {
  const WorldView& w = privileged(in, "navigator");
  const Occupancy& occ = w.occupancy();
  const Pose me = w.pose(in.role);
  const Cell cur = occ.cell_of(me.x, me.y);
  if (free_w_ != occ.width() || free_h_ != occ.height()) collect_free_cells(occ);

  if (has_goal_) {
    const bool on_path = locate(cur);
    const size_t left = path_.size() - 1 - pos_;
    if (on_path && left < best_left_) {
      best_left_ = left;
      since_progress_ = 0;
    } else {
      ++since_progress_;
    }
    if (reached(occ, me, cur, goal_) || since_progress_ >= p_.stuck_steps) {
      has_goal_ = false;
    } else if (!on_path) {  // pushed off the plan (3D drift): replan to the same goal
      const std::vector<Cell>& p = astar_.find_path(occ, cur, goal_);
      has_goal_ = p.size() >= 2;
      if (has_goal_) {
        path_.assign(p.begin(), p.end());
        pos_ = 0;
      }
    }
  }
  if (!has_goal_ && !new_goal(occ, me, cur, rng)) {
    ++random_steps_;
    return random_action(num_actions_, rng);
  }
  const Cell next = path_[pos_ + 1];
  return w.action_toward(in.role, occ.center_x(next), occ.center_y(next));
}

// ---------------------------------------------------------------------------- oracle

int OraclePolicy::hold(const WorldView& w, Role self, Cell at, Rng& rng) const {
  if (w.spec().noop_action >= 0) return w.spec().noop_action;
  // action_toward never picks a blocked move while a free one exists, so the bump into a
  // blocked neighbour is chosen by the action's name; the grid's moves go up (y-1), down,
  // left (x-1), right.
  static constexpr const char* kMoveNames[4] = {"up", "down", "left", "right"};
  const Occupancy& occ = w.occupancy();
  const std::vector<std::string>& names = w.spec().action_names[self];
  for (int k = 0; k < 4; ++k) {
    if (!occ.blocked(neighbour(at, k))) continue;
    for (size_t a = 0; a < names.size() && int(a) < num_actions_; ++a)
      if (names[a] == kMoveNames[k]) return int(a);
  }
  return random_action(num_actions_, rng);
}

int OraclePolicy::act(const PolicyInput& in, Rng& rng) {
  const WorldView& w = privileged(in, "oracle");
  if (standoff_.usable()) {
    const Relation rel = w.relation();
    if (rel.rho <= standoff_.distance + standoff_.band) {
      if (std::abs(rel.theta) > standoff_.face_deg)
        return rel.theta > 0 ? standoff_.turn_left : standoff_.turn_right;
      if (rel.rho < standoff_.distance - standoff_.band && standoff_.backward >= 0)
        return standoff_.backward;
      return standoff_.noop;
    }
    // In sight with nothing in between: head straight for it (the cell path zigzags off
    // the bearing). Seen past an obstacle's edge, straight would push into the obstacle.
    const Pose me = w.pose(in.role), t = w.pose(other(in.role));
    if (rel.in_view && w.occupancy().segment_free(me.x, me.y, t.x, t.y))
      return w.action_toward(in.role, t.x, t.y);
  }
  const Occupancy& occ = w.occupancy();
  const Pose me = w.pose(in.role);
  const Pose target = w.pose(other(in.role));
  const Cell from = occ.cell_of(me.x, me.y);
  const Cell to = occ.cell_of(target.x, target.y);
  if (from == to) return hold(w, in.role, from, rng);
  const std::vector<Cell>& p = astar_.find_path(occ, from, to);
  if (p.size() < 2) return w.action_toward(in.role, target.x, target.y);
  return w.action_toward(in.role, occ.center_x(p[1]), occ.center_y(p[1]));
}

// ---------------------------------------------------------------------------- registry

namespace {

const WorldSpec& spec_of(const PolicyContext& ctx, const char* policy) {
  if (ctx.world == nullptr) {
    throw Error(std::string("policy '") + policy + "' needs the world's spec to be built");
  }
  return *ctx.world;
}

int actions_of(const PolicyContext& ctx, const char* policy) {
  const int n = spec_of(ctx, policy).num_actions[ctx.role];
  if (n <= 0) {
    throw Error(std::string("policy '") + policy + "': world '" + ctx.world->name + "' gives the " +
                role_name(ctx.role) + " " + std::to_string(n) + " actions; expected at least 1");
  }
  return n;
}

PolicyEntry entry(std::string name, std::string summary, ParamSpecs params) {
  PolicyEntry e;
  e.name = std::move(name);
  e.summary = std::move(summary);
  e.params = std::move(params);
  return e;
}

PolicyEntry random_entry() {
  PolicyEntry e = entry("random", "uniformly random action every step", {});
  e.make = [](const Params&, const PolicyContext& ctx) -> std::unique_ptr<Policy> {
    return std::make_unique<RandomPolicy>(actions_of(ctx, "random"));
  };
  return e;
}

PolicyEntry still_entry() {
  PolicyEntry e = entry("still", "always the world's no-op action", {});
  e.make = [](const Params&, const PolicyContext& ctx) -> std::unique_ptr<Policy> {
    const WorldSpec& ws = spec_of(ctx, "still");
    if (ws.noop_action < 0) {
      throw Error("policy 'still' needs a world with a no-op action, and world '" + ws.name +
                  "' has none; gridworld has one with world.noop=true");
    }
    return std::make_unique<StillPolicy>(ws.noop_action);
  };
  return e;
}

PolicyEntry rambler_entry() {
  PolicyEntry e =
      entry("rambler",
            "Ram (paper 4.2): a random action repeated n times, n uniform in [hold_min, hold_max]",
            {ParamSpec::Int("hold_min", 1, 1, 100000, "shortest hold, steps"),
             ParamSpec::Int("hold_max", 9, 1, 100000,
                            "longest hold, steps (paper: n in [1, 10); 3D reference code: 1-20)"),
             ParamSpec::Double("sequence_prob", 0.0, 0.0, 1.0,
                               "chance that a plan is a fresh random sequence of that length "
                               "instead of one repeated action (paper: 0; reference code: a "
                               "coin flip, 0.5)")
                 .profile("code", 0.5),
             ParamSpec::Bool("hold_overlap", false,
                             "draw the next plan on the last step of the current one; a held "
                             "action takes that step over and lasts n + 1 steps (reference "
                             "code)")
                 .profile("code", true),
             ParamSpec::Bool("first_sequence", false,
                             "an episode's first plan is a fresh random sequence (reference code)")
                 .profile("code", true)});
  e.adapt_defaults = [](const WorldSpec& ws, ParamSpecs& specs) {
    const bool physics = ws.family == WorldFamily::kPhysics3d;
    set_default(specs, "hold_max", int64_t{physics ? 20 : 9});
    if (physics)  // the code profile describes the 2D reference; its 3D agent only holds
      for (const char* n : {"sequence_prob", "hold_overlap", "first_sequence"})
        clear_profile_defaults(specs, n);
  };
  e.make = [](const Params& p, const PolicyContext& ctx) -> std::unique_ptr<Policy> {
    RamblerParams rp;
    rp.hold_min = static_cast<int>(p.get_int("hold_min"));
    rp.hold_max = static_cast<int>(p.get_int("hold_max"));
    rp.sequence_prob = p.get_double("sequence_prob");
    rp.hold_overlap = p.get_bool("hold_overlap");
    rp.first_sequence = p.get_bool("first_sequence");
    if (rp.hold_min > rp.hold_max) {
      throw Error("policy 'rambler': hold_min " + std::to_string(rp.hold_min) + " > hold_max " +
                  std::to_string(rp.hold_max) + "; expected hold_min <= hold_max");
    }
    return std::make_unique<RamblerPolicy>(actions_of(ctx, "rambler"), rp);
  };
  return e;
}

PolicyEntry navigator_entry() {
  PolicyEntry e = entry(
      "navigator", "Nav (paper 4.2): A* shortest path to a random free goal, a new goal on arrival",
      {ParamSpec::Double("goal_radius", 0.5, 0.0, 1e9,
                         "goal counts as reached within this distance, world units (its own "
                         "cell always counts)"),
       ParamSpec::Int("stuck_steps", 10, 1, 1000000,
                      "steps without progress along the path before drawing a new goal"),
       ParamSpec::Int("goal_draws", 5, 1, 1000,
                      "goals tried per attempt before one random step (paper: 5)"),
       ParamSpec::Choice("heuristic", "manhattan", {"manhattan", "euclidean"},
                         "A* heuristic, which picks among equally short paths: manhattan gives "
                         "L-shaped paths, euclidean staircases (reference code)")
           .profile("code", std::string("euclidean"))});
  e.adapt_defaults = [](const WorldSpec& ws, ParamSpecs& specs) {
    const bool physics = ws.family == WorldFamily::kPhysics3d;
    // A 3D agent may spend several steps turning on the spot before it changes cell.
    set_default(specs, "stuck_steps", int64_t{physics ? 20 : 10});
    if (physics) clear_profile_defaults(specs, "heuristic");  // the code profile is 2D's
  };
  e.make = [](const Params& p, const PolicyContext& ctx) -> std::unique_ptr<Policy> {
    NavigatorParams np;
    np.goal_radius = p.get_double("goal_radius");
    np.stuck_steps = static_cast<int>(p.get_int("stuck_steps"));
    np.goal_draws = static_cast<int>(p.get_int("goal_draws"));
    np.heuristic =
        p.get_string("heuristic") == "euclidean" ? Heuristic::kEuclidean : Heuristic::kManhattan;
    return std::make_unique<NavigatorPolicy>(actions_of(ctx, "navigator"), np);
  };
  return e;
}

PolicyEntry oracle_entry() {
  PolicyEntry e = entry("oracle",
                        "privileged tracker: A* to the target's current cell every step "
                        "(reference, not a learned policy); in 3D it keeps a standoff distance",
                        {ParamSpec::Double("standoff", 0.0, 0.0, 1e9,
                                           "distance to keep from the target, facing it (needs "
                                           "turn_left/turn_right/noop actions); 0: drive onto "
                                           "it. 3D default: rho* = 2.5 m")});
  e.for_target = false;
  e.adapt_defaults = [](const WorldSpec& ws, ParamSpecs& specs) {
    if (ws.family == WorldFamily::kPhysics3d) set_default(specs, "standoff", 2.5);
  };
  e.make = [](const Params& p, const PolicyContext& ctx) -> std::unique_ptr<Policy> {
    if (ctx.role != Role::kTracker) {
      throw Error("policy 'oracle' plays only the tracker; it was asked to play the target");
    }
    OracleStandoff st;
    st.distance = p.get_double("standoff");
    const auto& names = spec_of(ctx, "oracle").action_names[ctx.role];
    auto find = [&](const char* n) {
      for (size_t i = 0; i < names.size(); ++i)
        if (names[i] == n) return int(i);
      return -1;
    };
    st.turn_left = find("turn_left"), st.turn_right = find("turn_right");
    st.backward = find("backward");
    st.noop = ctx.world->noop_action;
    return std::make_unique<OraclePolicy>(actions_of(ctx, "oracle"), st);
  };
  return e;
}

}  // namespace

ADVAT_REGISTER_POLICY(random_entry());
ADVAT_REGISTER_POLICY(still_entry());
ADVAT_REGISTER_POLICY(rambler_entry());
ADVAT_REGISTER_POLICY(navigator_entry());
ADVAT_REGISTER_POLICY(oracle_entry());

}  // namespace advat::opponents

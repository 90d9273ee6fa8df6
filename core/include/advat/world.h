// The world API: a static descriptor (WorldSpec), the narrow read-only view that scripted
// policies may use (WorldView), and the mutable simulation (World) with its pictures for
// people (top-down map, optional per-role view). Worlds know nothing of rewards, policies or
// episodes; the game loop (match.h) composes them.
#pragma once

#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "advat/image.h"
#include "advat/occupancy.h"
#include "advat/rng.h"
#include "advat/types.h"

namespace advat {

// Which column of the paper's Table 2 (and which episode rules) a world's defaults follow.
enum class WorldFamily { kGrid2d, kPhysics3d };

struct PictureSize {
  int width = 0, height = 0;  // pixels
};

// The closed interval every value of an observation lies in. The default, unbounded, is for
// worlds that cannot promise a range; Python's observation spaces are Box(low, high).
struct ValueRange {
  float low = -std::numeric_limits<float>::infinity();
  float high = std::numeric_limits<float>::infinity();
};

struct WorldSpec {
  std::string name;  // registry name, e.g. gridworld
  WorldFamily family = WorldFamily::kGrid2d;
  PerRole<Shape> observation;             // per-role observation tensor shape
  PerRole<ValueRange> observation_range;  // bounds of every observation value, per role
  PerRole<int> num_actions;               // discrete actions per role
  PerRole<std::vector<std::string>> action_names;
  std::string distance_unit = "cells";  // "cells" or "m"
  double max_move_per_step = 1.0;       // bound on |pose change| per step, world units
  int noop_action = -1;                 // the action that leaves an agent in place, or -1
  PerRole<PictureSize> view;            // render_view()'s picture per role; 0 x 0: none
};

// What a scripted policy may read of the true state. Worlds implement it; policies get a
// const pointer and never downcast.
class WorldView {
 public:
  virtual ~WorldView() = default;
  virtual const WorldSpec& spec() const = 0;
  virtual Pose pose(Role r) const = 0;
  // The target in the tracker's polar frame (see types.h).
  virtual Relation relation() const = 0;
  virtual const Occupancy& occupancy() const = 0;
  // The action that moves `r` most directly toward world point (x, y) this step; lets
  // planners (A* + waypoints) drive any world without knowing its action set.
  virtual int action_toward(Role r, double x, double y) const = 0;
};

// A world that needs randomness during an episode keeps its own Rng, seeded in reset().
class World : public WorldView {
 public:
  // New episode: new map/scene as the world's parameters say, new start poses.
  virtual void reset(Rng& rng) = 0;
  // Both agents move at once (paper 3.1). Actions are in [0, num_actions).
  virtual void step(const JointAction& a) = 0;
  // Writes observation(r).size() floats into a caller-owned buffer; never allocates.
  virtual void observe(Role r, float* out) const = 0;
  // Label of the map kind of the current episode for result tables ("block", "maze", ...).
  virtual std::string map_kind() const = 0;
  // The scene seen from above, for pictures.
  virtual TopDown top_down() const = 0;
  // What `r` sees, drawn for a person (a first-person render, a coloured window): writes
  // spec().view[r] as row-major RGB, top row first, into a caller-owned buffer. Worlds
  // without views keep spec().view at 0 x 0 and this default, which draws nothing.
  virtual void render_view(Role /*r*/, uint8_t* /*rgb*/) const {}
  bool has_view(Role r) const { return spec().view[r].width > 0 && spec().view[r].height > 0; }
  // Steps since construction on which the physics engine could not solve its constraints
  // exactly (the 3D world: ODE's LCP messages); a health figure for metrics.csv, 0 for
  // worlds without an engine.
  virtual int64_t physics_warnings() const { return 0; }
};

}  // namespace advat

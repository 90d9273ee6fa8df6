// The paper's 3D worlds (section 4.1) without Unreal: rooms and streets simulated with ODE
// and seen through first-person OSMesa renders, with per-episode domain randomisation.
// Registered as "odeworld"; knobs and scenes in plugins/odeworld/README.md.
//
// Coordinates: metres, z up, the walkable area is [0, size_x] x [0, size_y]; yaw in degrees
// counter-clockwise from +x. Agents are upright bodies moved kinematically (commanded
// velocity each physics sub-step, rotation locked to yaw) so that ODE's contacts keep them
// out of walls, obstacles and each other; they are drawn as capsule-like figures.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "advat/params.h"
#include "advat/world.h"
#include "odeworld/scene.h"

namespace advat::odeworld {

class Renderer;  // renderer.h

// The 7 discrete actions of the reference code: linear cm/s, angular degrees per step.
enum OdeAction : int {
  kForward = 0,
  kBackward = 1,
  kForwardLeft = 2,
  kForwardRight = 3,
  kTurnLeft = 4,
  kTurnRight = 5,
  kNoop = 6,
  kNumActions = 7
};

struct OdeWorldConfig {
  enum class Layout { kFixed, kPerEpisode };
  enum class RenderPath { kDirect, kReference };

  SceneParams scene;
  bool randomize = true;           // domain randomisation of textures and lights per episode
  Layout layout = Layout::kFixed;  // obstacles drawn once (from layout_seed) or every episode
  uint64_t layout_seed = 1;
  double agent_radius = 0.25, agent_height = 1.7, eye_height = 1.5;
  double fov_deg = 90, view_distance = 10;
  double step_seconds = 0.1;                // simulated time per env step (forward: 10 cm per step)
  int substeps = 4;                         // dWorldStep calls per env step
  double reset_distance = 2.5;              // tracker-target distance at reset (reference code)
  double cell_size = 0.25;                  // occupancy grid
  int obs_size = 80;                        // observation is obs_size x obs_size
  bool color = false;                       // 3 channels RGB instead of grey
  RenderPath render = RenderPath::kDirect;  // kReference: 160x120 render, bilinear resize

  static ParamSpecs specs();
  static OdeWorldConfig from(const Params& p);  // throws advat::Error on bad combinations
  void validate() const;
};

class OdeWorld final : public World {
 public:
  explicit OdeWorld(const OdeWorldConfig& cfg = {});
  ~OdeWorld() override;
  OdeWorld(const OdeWorld&) = delete;
  OdeWorld& operator=(const OdeWorld&) = delete;

  const WorldSpec& spec() const override { return spec_; }
  Pose pose(Role r) const override { return pose_[r]; }
  Relation relation() const override { return relation_; }
  const Occupancy& occupancy() const override { return occupancy_; }
  int action_toward(Role r, double x, double y) const override;
  void reset(Rng& rng) override;
  void step(const JointAction& a) override;
  void observe(Role r, float* out) const override;
  std::string map_kind() const override { return scene_kind_name(cfg_.scene.kind); }
  TopDown top_down() const override;
  // The first-person view at the render resolution, in colour even when observations are grey.
  void render_view(Role r, uint8_t* rgb) const override;
  int64_t physics_warnings() const override { return lcp_messages(); }

  // Places both agents (z follows the ground) and recomputes the relation; for tests and
  // hand-made situations. Does not check for collisions.
  void set_poses_for_test(const Pose& tracker, const Pose& target);

  const OdeWorldConfig& config() const { return cfg_; }
  const Scene& scene() const { return scene_; }
  // ODE's "LCP internal error" messages (the Dantzig solver gave up on a step and kept a
  // partial solution) during this world's steps. ODE prints none of them: they are counted
  // instead.
  int64_t lcp_messages() const;
  // "core" or "compatibility" profile of this world's OpenGL context (creates it).
  std::string renderer_profile() const;

 private:
  struct Physics;  // ODE handles, kept out of this header
  void build_physics();
  void build_occupancy();
  void place_agents(Rng& rng);
  void sync_bodies();
  void update_relation();
  bool line_of_sight(double x0, double y0, double z0, double x1, double y1, double z1) const;
  bool clear_of_obstacles(double x, double y, double margin) const;
  void ensure_renderer() const;
  void render(Role r) const;  // into rgba_

  OdeWorldConfig cfg_;
  WorldSpec spec_;
  Scene scene_;
  Occupancy occupancy_;
  std::unique_ptr<Physics> phys_;
  double skin_ = 0, contact_radius_ = 0;
  PerRole<Pose> pose_;
  Relation relation_;
  Rng rng_;                      // in-episode randomness (snowflakes)
  PerRole<uint64_t> snow_seed_;  // this step's snowflakes, so observe() is repeatable
  uint64_t geometry_counter_ = 0;

  // Rendering state; observe() is const but renders, so these are mutable.
  mutable std::unique_ptr<Renderer> renderer_;
  mutable std::vector<uint8_t> rgba_;
  mutable std::vector<float> scratch_;
  int render_w_ = 0, render_h_ = 0;
};

}  // namespace advat::odeworld

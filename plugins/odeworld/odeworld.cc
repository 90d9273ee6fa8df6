// ODE physics, relation, occupancy and observations of the 3D world, and its registration.
//
// ODE and threads: every OdeWorld owns its dWorld, spaces, contact group and geoms and steps
// with dWorldStep (the Dantzig LCP stepper, which draws no random numbers; only QuickStep's
// constraint reordering uses ODE's global dRand state), so worlds in different threads do
// not interact. dRandSetSeed is still called at every reset for any ODE path that might use
// it, but no result of this world depends on it (a test perturbs dRand between steps). This
// Debian build of ODE has no ODE_EXT_ou (no thread-local collider caches); only the trimesh
// colliders keep global caches and this world uses none. dInitODE2 runs once per process.
#include "odeworld/odeworld.h"

#include <ode/ode.h>
#include <ode/threading_impl.h>

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <mutex>
#include <numbers>

#include "advat/error.h"
#include "advat/registry.h"
#include "odeworld/renderer.h"

namespace advat::odeworld {
namespace {

struct ActionDef {
  const char* name;
  double linear_cm_s, angular_deg;
};
constexpr ActionDef kActions[kNumActions] = {{"forward", 100, 0},
                                             {"backward", -100, 0},
                                             {"forward_left", 50, 15},
                                             {"forward_right", 50, -15},
                                             {"turn_left", 0, 30},
                                             {"turn_right", 0, -30},
                                             {"noop", 0, 0}};
constexpr double kMaxSpeed = 1.0;  // m/s, the fastest action
constexpr int kMaxContacts = 4;
constexpr double kRestingDepth = 1e-9, kRestingSpeed = 1e-9;  // m, m/s
constexpr int kReferenceWidth = 160, kReferenceHeight = 120;

constexpr double kDeg = std::numbers::pi / 180;
// Physics is planar: bodies stay at this height whatever the ground's bumps (those only move
// the camera and the drawn agents), inside collision prisms spanning z in [-1, 3].
constexpr double kBodyHeight = 1.0;

// Wraps degrees into (-180, 180].
double wrap_deg(double a) {
  double w = std::fmod(a + 180.0, 360.0);
  if (w <= 0) w += 360.0;
  return w - 180.0;
}

// ODE's message handler is process-wide; the world stepping on this thread (if any) gets
// the LCP messages of its dWorldStep attributed to it, and none is printed.
thread_local int64_t* t_stepping_world_count = nullptr;

void on_ode_message(int num, const char* msg, va_list ap) {
  if (num == d_ERR_LCP) {
    if (t_stepping_world_count) ++*t_stepping_world_count;
    return;
  }
  // Anything else keeps ODE's own wording on stderr.
  std::fprintf(stderr, "ODE Message %d: ", num);
  std::vfprintf(stderr, msg, ap);
  std::fprintf(stderr, "\n");
}

void ensure_ode() {
  static std::once_flag once;
  std::call_once(once, [] {
    dInitODE2(0);
    dSetMessageHandler(&on_ode_message);
  });
  thread_local bool allocated = false;
  if (!allocated) {
    dAllocateODEDataForThread(dAllocateMaskAll);
    allocated = true;
  }
}

// Signed distance from (x, y) to a solid's footprint (negative inside).
double footprint_distance(const Solid& s, double x, double y) {
  if (s.kind == Solid::Kind::kBox) {
    const double qx = std::fabs(x - s.x) - s.sx / 2, qy = std::fabs(y - s.y) - s.sy / 2;
    return std::hypot(std::max(qx, 0.0), std::max(qy, 0.0)) + std::min(std::max(qx, qy), 0.0);
  }
  return std::hypot(x - s.x, y - s.y) - s.sx;
}

bool blocks_agents(const Solid& s) {
  return s.collides && (s.kind == Solid::Kind::kBox || s.kind == Solid::Kind::kCylinder ||
                        s.kind == Solid::Kind::kSphere);
}

}  // namespace

// ---- configuration ----

ParamSpecs OdeWorldConfig::specs() {
  return {
      ParamSpec::Choice("scene", "dr_room",
                        {"dr_room", "urban_street", "snow_village", "parking_lot"},
                        "scene kind (paper 4.1): DR Room, Urban City, Snow Village, Parking Lot"),
      ParamSpec::Bool("randomize", true,
                      "domain randomisation: new textures and lights every episode"),
      ParamSpec::Choice("layout", "fixed", {"fixed", "per_episode"},
                        "obstacle layout drawn once from layout_seed, or every episode"),
      ParamSpec::Int("layout_seed", 1, 0, 2147483647, "seed of the fixed layout"),
      ParamSpec::Double("size_x", 0, 0, 500, "walkable area along x in m (0 = scene default)"),
      ParamSpec::Double("size_y", 0, 0, 500, "walkable area along y in m (0 = scene default)"),
      ParamSpec::Double("wall_height", 0, 0, 100, "wall height in m (0 = scene default)"),
      ParamSpec::Int("obstacles", 0, 0, 200, "extra random boxes and pillars"),
      ParamSpec::Int("bumps", -1, -1, 200, "ground bumps (-1 = scene default)"),
      ParamSpec::Int("puddles", -1, -1, 50, "shiny puddles on the street (-1 = scene default)"),
      ParamSpec::Double("snow", -1, -1, 0.5,
                        "fraction of pixels turned into snowflakes per frame (-1 = scene "
                        "default)"),
      ParamSpec::Double("agent_radius", 0.25, 0.05, 1.0, "agent capsule radius in m"),
      ParamSpec::Double("agent_height", 1.7, 0.5, 3.0, "agent height in m"),
      ParamSpec::Double("eye_height", 1.5, 0.1, 3.0, "camera height above the ground in m"),
      ParamSpec::Double("fov_deg", 90, 10, 170, "horizontal field of view in degrees"),
      ParamSpec::Double("view_distance", 10, 0.5, 1000, "in_view needs rho below this, in m"),
      ParamSpec::Double("step_seconds", 0.1, 0.01, 1.0,
                        "simulated seconds per step (forward at 100 cm/s moves 10 cm)"),
      ParamSpec::Int("substeps", 4, 1, 100, "physics sub-steps (dWorldStep) per step"),
      ParamSpec::Double("reset_distance", 2.5, 0.0, 50, "tracker-target distance at reset, m"),
      ParamSpec::Double("cell_size", 0.25, 0.05, 2.0, "occupancy grid cell size in m"),
      ParamSpec::Int("obs_size", 80, 8, 512, "observation side in pixels"),
      ParamSpec::Bool("color", false, "RGB observation (3 channels) instead of grey"),
      ParamSpec::Choice("render", "direct", {"direct", "reference"},
                        "direct: render at obs_size; reference: render 160x120 and resize "
                        "(reference code)"),
  };
}

OdeWorldConfig OdeWorldConfig::from(const Params& p) {
  OdeWorldConfig c;
  c.scene.kind = scene_kind_from_name(p.get_string("scene"));
  c.scene.size_x = p.get_double("size_x");
  c.scene.size_y = p.get_double("size_y");
  c.scene.wall_height = p.get_double("wall_height");
  c.scene.obstacles = int(p.get_int("obstacles"));
  c.scene.bumps = int(p.get_int("bumps"));
  c.scene.puddles = int(p.get_int("puddles"));
  c.scene.snow = p.get_double("snow");
  c.randomize = p.get_bool("randomize");
  c.layout = p.get_string("layout") == "per_episode" ? Layout::kPerEpisode : Layout::kFixed;
  c.layout_seed = uint64_t(p.get_int("layout_seed"));
  c.agent_radius = p.get_double("agent_radius");
  c.agent_height = p.get_double("agent_height");
  c.eye_height = p.get_double("eye_height");
  c.fov_deg = p.get_double("fov_deg");
  c.view_distance = p.get_double("view_distance");
  c.step_seconds = p.get_double("step_seconds");
  c.substeps = int(p.get_int("substeps"));
  c.reset_distance = p.get_double("reset_distance");
  c.cell_size = p.get_double("cell_size");
  c.obs_size = int(p.get_int("obs_size"));
  c.color = p.get_bool("color");
  c.render = p.get_string("render") == "reference" ? RenderPath::kReference : RenderPath::kDirect;
  c.validate();
  return c;
}

void OdeWorldConfig::validate() const {
  const double skin = 1.5 * kMaxSpeed * step_seconds / substeps;
  if (agent_height <= 2 * (agent_radius + skin)) {
    throw Error("odeworld: agent_height " + std::to_string(agent_height) +
                " must exceed twice agent_radius plus the contact skin (" +
                std::to_string(2 * (agent_radius + skin)) + " m)");
  }
  const double min_size = 2 * (agent_radius + skin) + 0.5;
  for (double s : {scene.size_x, scene.size_y}) {
    if (s > 0 && s < std::max(min_size, reset_distance / std::sqrt(2.0) + min_size)) {
      throw Error("odeworld: size_x/size_y " + std::to_string(s) +
                  " m is too small for two agents " + std::to_string(reset_distance) +
                  " m apart; expected 0 (scene default) or at least " +
                  std::to_string(reset_distance / std::sqrt(2.0) + min_size));
    }
  }
}

// ---- physics ----

struct OdeWorld::Physics {
  dWorldID world = nullptr;
  // A world's own threading implementation: without one dWorldStep uses ODE's process-wide
  // default, whose job list is not safe when two threads step their worlds at once (seen as
  // "ODE INTERNAL ERROR 1 ... ReleaseAJob" and a crash with two training workers).
  dThreadingImplementationID threading = nullptr;
  dSpaceID statics = nullptr;  // footprint prisms the agents collide with
  dJointGroupID contacts = nullptr;
  std::vector<dGeomID> occluders;  // true shapes for line-of-sight rays, in no space
  dGeomID ray = nullptr;
  PerRole<dBodyID> body{};
  PerRole<dGeomID> geom{};
  int64_t lcp_messages = 0;  // ODE's "LCP internal error" messages of this world's steps

  Physics() {
    world = dWorldCreate();
    threading = dThreadingAllocateSelfThreadedImplementation();
    dWorldSetStepThreadingImplementation(world, dThreadingImplementationGetFunctions(threading),
                                         threading);
    dWorldSetGravity(world, 0, 0, 0);  // heights are kinematic
    contacts = dJointGroupCreate(0);
    ray = dCreateRay(nullptr, 1);
    dGeomRaySetFirstContact(ray, 1);  // any hit will do
    dGeomRaySetBackfaceCull(ray, 0);
  }
  ~Physics() {
    clear_statics();
    for (Role r : kRoles) {
      if (geom[r]) dGeomDestroy(geom[r]);
    }
    dGeomDestroy(ray);
    dJointGroupDestroy(contacts);
    dWorldSetStepThreadingImplementation(world, nullptr, nullptr);
    dWorldDestroy(world);  // destroys the bodies
    dThreadingFreeImplementation(threading);
  }
  void clear_statics() {
    if (statics) dSpaceDestroy(statics);  // destroys the geoms it holds
    statics = nullptr;
    for (dGeomID g : occluders) dGeomDestroy(g);
    occluders.clear();
  }

  void add_contacts(dGeomID a, dGeomID b) {
    dContact c[kMaxContacts];
    const int n = dCollide(a, b, kMaxContacts, &c[0].geom, sizeof(dContact));
    for (int i = 0; i < n; ++i) {
      if (resting(c[i].geom)) continue;
      // Frictionless, stiff contacts: an agent pushed into a wall slides along it.
      c[i].surface.mode = dContactSoftERP | dContactSoftCFM;
      c[i].surface.mu = 0;
      c[i].surface.soft_erp = 0.9;
      c[i].surface.soft_cfm = 1e-7;
      dJointID j = dJointCreateContact(world, contacts, &c[i]);
      dJointAttach(j, dGeomGetBody(a), dGeomGetBody(b));
    }
  }
  // A touch without overlap that nothing drives deeper needs no force. An agent that stops
  // at a wall, in a corner or against the other agent leaves such contacts (ERP shrinks the
  // depth to rounding noise); their rows have a zero right-hand side, Dantzig's pivoting then
  // meets a zero step, prints "LCP internal error, s <= 0" and drops the rest of the
  // solution. Left out, they are picked up again as soon as an agent moves into them.
  static bool resting(const dContactGeom& g) {
    if (g.depth > kRestingDepth) return false;
    dReal v[3] = {0, 0, 0};
    for (auto [geom, sign] : {std::pair{g.g1, 1.0}, std::pair{g.g2, -1.0}}) {
      if (dBodyID body = dGeomGetBody(geom)) {
        const dReal* u = dBodyGetLinearVel(body);
        for (int k = 0; k < 3; ++k) v[k] += sign * u[k];
      }
    }
    // The normal points the way g1 leaves g2.
    return v[0] * g.normal[0] + v[1] * g.normal[1] + v[2] * g.normal[2] > -kRestingSpeed;
  }
  static void near_callback(void* data, dGeomID a, dGeomID b) {
    static_cast<Physics*>(data)->add_contacts(a, b);
  }
};

OdeWorld::OdeWorld(const OdeWorldConfig& cfg) : cfg_(cfg) {
  cfg_.validate();
  ensure_ode();
  skin_ = 1.5 * kMaxSpeed * cfg_.step_seconds / cfg_.substeps;
  contact_radius_ = cfg_.agent_radius + skin_;

  spec_.name = "odeworld";
  spec_.family = WorldFamily::kPhysics3d;
  const Shape shape{cfg_.color ? 3 : 1, cfg_.obs_size, cfg_.obs_size};
  spec_.observation = {shape, shape};
  // Pixels map to x / 127.5 - 1; the bilinear resize only averages them.
  spec_.observation_range = {{-1.f, 1.f}, {-1.f, 1.f}};
  spec_.num_actions = {kNumActions, kNumActions};
  std::vector<std::string> names;
  for (const ActionDef& a : kActions) names.push_back(a.name);
  spec_.action_names = {names, names};
  spec_.distance_unit = "m";
  // Own motion plus a push by the other agent plus the contacts' depth correction.
  spec_.max_move_per_step = 2 * kMaxSpeed * cfg_.step_seconds + skin_;
  spec_.noop_action = kNoop;

  if (cfg_.render == OdeWorldConfig::RenderPath::kReference) {
    render_w_ = kReferenceWidth, render_h_ = kReferenceHeight;
  } else {
    render_w_ = render_h_ = cfg_.obs_size;
  }
  spec_.view = {{render_w_, render_h_}, {render_w_, render_h_}};

  Rng layout_rng(cfg_.layout_seed);
  scene_ = build_scene(cfg_.scene, 2 * contact_radius_ + 0.3, layout_rng);
  scene_.geometry_version = ++geometry_counter_;
  dress_scene(scene_, false, layout_rng);
  scene_.look.version = ++geometry_counter_;
  phys_ = std::make_unique<Physics>();
  for (Role r : kRoles) {
    phys_->body[r] = dBodyCreate(phys_->world);
    // Every obstacle is a vertical prism, so a sphere at a fixed height collides exactly like
    // the agent's upright cylinder, and its contact normals pass through the centre of mass:
    // no torque, so locking the rotation to the yaw loses none of the contact's push.
    dMass m;
    dMassSetSphereTotal(&m, 70, contact_radius_);
    dBodySetMass(phys_->body[r], &m);
    phys_->geom[r] = dCreateSphere(nullptr, contact_radius_);
    dGeomSetBody(phys_->geom[r], phys_->body[r]);
  }
  build_physics();
  build_occupancy();
  place_agents(layout_rng);
  snow_seed_ = {layout_rng.next_u64(), layout_rng.next_u64()};
}

OdeWorld::~OdeWorld() = default;

void OdeWorld::build_physics() {
  Physics& ph = *phys_;
  ph.clear_statics();
  ph.statics = dSimpleSpaceCreate(nullptr);  // deterministic order, few geoms
  // Collision uses vertical prisms over the footprints, tall enough for any agent, so that
  // contact normals are horizontal and the kinematic heights cannot be pushed around.
  const double prism = 4;
  for (const Solid& s : scene_.solids) {
    if (blocks_agents(s)) {
      dGeomID g = s.kind == Solid::Kind::kBox ? dCreateBox(ph.statics, s.sx, s.sy, prism)
                                              : dCreateCylinder(ph.statics, s.sx, prism);
      dGeomSetPosition(g, s.x, s.y, prism / 2 - 1);
    }
    if (!s.occludes) continue;
    dGeomID o = nullptr;
    switch (s.kind) {
      case Solid::Kind::kBox:
        o = dCreateBox(nullptr, s.sx, s.sy, s.sz);
        break;
      case Solid::Kind::kCylinder:
        o = dCreateCylinder(nullptr, s.sx, s.sz);
        break;
      case Solid::Kind::kSphere:
        o = dCreateSphere(nullptr, s.sx);
        break;
      default:
        break;
    }
    if (!o) continue;
    dGeomSetPosition(o, s.x, s.y, s.z);
    ph.occluders.push_back(o);
  }
}

bool OdeWorld::clear_of_obstacles(double x, double y, double margin) const {
  if (std::min({x, y, scene_.size_x - x, scene_.size_y - y}) < margin) return false;
  for (const Solid& s : scene_.solids) {
    if (blocks_agents(s) && footprint_distance(s, x, y) < margin) return false;
  }
  return true;
}

void OdeWorld::build_occupancy() {
  const double c = cfg_.cell_size;
  const int w = std::max(1, int(std::ceil(scene_.size_x / c - 1e-9)));
  const int h = std::max(1, int(std::ceil(scene_.size_y / c - 1e-9)));
  occupancy_ = Occupancy(w, h, c, 0.0, 0.0);
  // A cell is blocked when no point of it can hold an agent's centre, which the contacts
  // keep at least agent_radius from every footprint: planners then never start in a blocked
  // cell. Footprint distances are 1-Lipschitz, so the centre's distance plus the cell's half
  // diagonal bounds every point of the cell (half a side for the axis-aligned walls).
  const double r = cfg_.agent_radius, half_diag = c * std::sqrt(0.5), half = c / 2;
  for (int iy = 0; iy < h; ++iy) {
    for (int ix = 0; ix < w; ++ix) {
      const Cell cell{ix, iy};
      const double x = occupancy_.center_x(cell), y = occupancy_.center_y(cell);
      bool blocked = std::min({x, y, scene_.size_x - x, scene_.size_y - y}) + half <= r;
      for (const Solid& s : scene_.solids) {
        if (blocked) break;
        blocked = blocks_agents(s) && footprint_distance(s, x, y) + half_diag <= r;
      }
      occupancy_.set_blocked(cell, blocked);
    }
  }
}

bool OdeWorld::line_of_sight(double x0, double y0, double z0, double x1, double y1,
                             double z1) const {
  const double dx = x1 - x0, dy = y1 - y0, dz = z1 - z0;
  const double len = std::sqrt(dx * dx + dy * dy + dz * dz);
  if (len < 1e-9) return true;
  dGeomID ray = phys_->ray;
  dGeomRaySetLength(ray, len);
  dGeomRaySet(ray, x0, y0, z0, dx / len, dy / len, dz / len);
  dContactGeom cg;
  for (dGeomID g : phys_->occluders) {
    if (dCollide(ray, g, 1, &cg, sizeof(dContactGeom)) > 0) return false;
  }
  return true;
}

void OdeWorld::place_agents(Rng& rng) {
  const double margin = contact_radius_ + 0.05;  // no contact at the start
  const double d = cfg_.reset_distance;
  for (int attempt = 0; attempt < 4000; ++attempt) {
    const double tx = rng.uniform(margin, scene_.size_x - margin);
    const double ty = rng.uniform(margin, scene_.size_y - margin);
    const double bearing = rng.uniform(-180, 180);
    const double gx = tx + d * std::cos(bearing * kDeg), gy = ty + d * std::sin(bearing * kDeg);
    const double target_yaw = rng.uniform(-180, 180);
    if (!clear_of_obstacles(tx, ty, margin) || !clear_of_obstacles(gx, gy, margin)) continue;
    if (d < 2 * margin && d > 0) continue;
    // Prefer starts where the tracker sees the target, as the reference's reset does.
    const double eye = scene_.ground_height(tx, ty) + cfg_.eye_height;
    const double mid = scene_.ground_height(gx, gy) + 0.5 * cfg_.agent_height;
    if (attempt < 2000 && !line_of_sight(tx, ty, eye, gx, gy, mid)) continue;
    pose_[Role::kTracker] = {tx, ty, wrap_deg(bearing)};
    pose_[Role::kTarget] = {gx, gy, wrap_deg(target_yaw)};
    sync_bodies();
    update_relation();
    return;
  }
  throw Error(std::string("odeworld: no free start positions ") + std::to_string(d) +
              " m apart in scene '" + scene_kind_name(scene_.kind) +
              "'; expected a larger area or fewer obstacles");
}

void OdeWorld::sync_bodies() {
  for (Role r : kRoles) {
    const Pose& p = pose_[r];
    dBodyID b = phys_->body[r];
    dBodySetPosition(b, p.x, p.y, kBodyHeight);
    const dQuaternion q = {std::cos(p.yaw_deg * kDeg / 2), 0, 0, std::sin(p.yaw_deg * kDeg / 2)};
    dBodySetQuaternion(b, q);
    dBodySetLinearVel(b, 0, 0, 0);
    dBodySetAngularVel(b, 0, 0, 0);
  }
}

void OdeWorld::update_relation() {
  const Pose& t = pose_[Role::kTracker];
  const Pose& g = pose_[Role::kTarget];
  const double dx = g.x - t.x, dy = g.y - t.y;
  relation_.rho = std::hypot(dx, dy);
  relation_.theta = wrap_deg(std::atan2(dy, dx) / kDeg - t.yaw_deg);
  relation_.in_view = false;
  if (std::fabs(relation_.theta) <= cfg_.fov_deg / 2 && relation_.rho <= cfg_.view_distance) {
    // Visible when a ray from the eye reaches the target's waist or its head.
    const double eye = scene_.ground_height(t.x, t.y) + cfg_.eye_height;
    const double base = scene_.ground_height(g.x, g.y);
    relation_.in_view = line_of_sight(t.x, t.y, eye, g.x, g.y, base + 0.4 * cfg_.agent_height) ||
                        line_of_sight(t.x, t.y, eye, g.x, g.y, base + 0.85 * cfg_.agent_height);
  }
}

void OdeWorld::reset(Rng& rng) {
  ensure_ode();
  if (cfg_.layout == OdeWorldConfig::Layout::kPerEpisode) {
    Look look = std::move(scene_.look);
    scene_ = build_scene(cfg_.scene, 2 * contact_radius_ + 0.3, rng);
    scene_.look = std::move(look);
    scene_.geometry_version = ++geometry_counter_;
    build_physics();
    build_occupancy();
  }
  if (cfg_.randomize) {
    dress_scene(scene_, true, rng);
    scene_.look.version = ++geometry_counter_;
  }
  place_agents(rng);
  rng_.reseed(rng.next_u64());
  dRandSetSeed(static_cast<unsigned long>(rng.next_u64() & 0xffffffffu));
  snow_seed_ = {rng_.next_u64(), rng_.next_u64()};
}

void OdeWorld::step(const JointAction& a) {
  ensure_ode();
  Physics& ph = *phys_;
  const double dt = cfg_.step_seconds / cfg_.substeps;
  PerRole<const ActionDef*> act;
  for (Role r : kRoles) {
    const int i = a[r];
    if (i < 0 || i >= kNumActions) {
      throw Error("odeworld: " + std::string(role_name(r)) + " action " + std::to_string(i) +
                  " out of range; expected 0.." + std::to_string(kNumActions - 1));
    }
    act[r] = &kActions[i];
  }
  for (int sub = 0; sub < cfg_.substeps; ++sub) {
    for (Role r : kRoles) {
      Pose& p = pose_[r];
      p.yaw_deg = wrap_deg(p.yaw_deg + act[r]->angular_deg / cfg_.substeps);
      dBodyID b = ph.body[r];
      const dQuaternion q = {std::cos(p.yaw_deg * kDeg / 2), 0, 0, std::sin(p.yaw_deg * kDeg / 2)};
      dBodySetQuaternion(b, q);
      const double v = act[r]->linear_cm_s / 100;
      dBodySetLinearVel(b, v * std::cos(p.yaw_deg * kDeg), v * std::sin(p.yaw_deg * kDeg), 0);
      dBodySetAngularVel(b, 0, 0, 0);
    }
    for (Role r : kRoles) {
      dSpaceCollide2(ph.geom[r], reinterpret_cast<dGeomID>(ph.statics), &ph,
                     &Physics::near_callback);
    }
    ph.add_contacts(ph.geom[Role::kTracker], ph.geom[Role::kTarget]);
    t_stepping_world_count = &ph.lcp_messages;
    dWorldStep(ph.world, dt);
    t_stepping_world_count = nullptr;
    dJointGroupEmpty(ph.contacts);
    for (Role r : kRoles) {
      dBodyID b = ph.body[r];
      const dReal* pos = dBodyGetPosition(b);
      pose_[r].x = pos[0], pose_[r].y = pos[1];
      dBodySetPosition(b, pos[0], pos[1], kBodyHeight);
    }
  }
  for (Role r : kRoles) {
    dBodySetLinearVel(ph.body[r], 0, 0, 0);
    dBodySetAngularVel(ph.body[r], 0, 0, 0);
  }
  snow_seed_ = {rng_.next_u64(), rng_.next_u64()};
  update_relation();
}

int64_t OdeWorld::lcp_messages() const { return phys_->lcp_messages; }

void OdeWorld::set_poses_for_test(const Pose& tracker, const Pose& target) {
  ensure_ode();
  pose_ = {tracker, target};
  sync_bodies();
  update_relation();
}

int OdeWorld::action_toward(Role r, double x, double y) const {
  const Pose& p = pose_[r];
  const double dist = std::hypot(x - p.x, y - p.y);
  if (dist < 0.5 * kMaxSpeed * cfg_.step_seconds) return kNoop;
  const double err = wrap_deg(std::atan2(y - p.y, x - p.x) / kDeg - p.yaw_deg);
  const double turn = kActions[kTurnLeft].angular_deg;  // 30 degrees per step
  // Turn on the spot for large errors (and near the point, where arcs would circle it),
  // arc for moderate ones, go straight when aligned.
  if (std::fabs(err) > 1.5 * turn || (dist < 0.4 && std::fabs(err) > turn / 2)) {
    return err > 0 ? kTurnLeft : kTurnRight;
  }
  if (std::fabs(err) > turn / 4) return err > 0 ? kForwardLeft : kForwardRight;
  return kForward;
}

// ---- rendering ----

void OdeWorld::ensure_renderer() const {
  if (renderer_) return;
  renderer_ =
      std::make_unique<Renderer>(render_w_, render_h_, cfg_.agent_radius, cfg_.agent_height);
  rgba_.assign(size_t(render_w_) * render_h_ * 4, 0);
  scratch_.assign(size_t(render_w_) * render_h_ * (cfg_.color ? 3 : 1), 0);
}

std::string OdeWorld::renderer_profile() const {
  ensure_renderer();
  return renderer_->profile();
}

void OdeWorld::render(Role r) const {
  ensure_renderer();
  const Pose& p = pose_[r];
  Camera cam;
  cam.x = p.x, cam.y = p.y, cam.yaw_deg = p.yaw_deg, cam.hfov_deg = cfg_.fov_deg;
  cam.z = scene_.ground_height(p.x, p.y) + cfg_.eye_height;
  const Pose& o = pose_[other(r)];
  AgentDraw agent;
  agent.x = o.x, agent.y = o.y, agent.z = scene_.ground_height(o.x, o.y), agent.yaw_deg = o.yaw_deg;
  agent.material = other(r) == Role::kTracker ? kTrackerSkin : kTargetSkin;
  renderer_->render_view(scene_, cam, &agent, 1, rgba_.data());
}

void OdeWorld::observe(Role r, float* out) const {
  render(r);
  const int channels = cfg_.color ? 3 : 1;
  const int w = render_w_, h = render_h_;
  const bool direct = cfg_.render == OdeWorldConfig::RenderPath::kDirect;
  float* planes = direct ? out : scratch_.data();  // channel planes at render size, top row first
  for (int row = 0; row < h; ++row) {
    const uint8_t* src = rgba_.data() + size_t(h - 1 - row) * w * 4;  // GL rows are bottom-up
    for (int col = 0; col < w; ++col, src += 4) {
      const size_t i = size_t(row) * w + col;
      if (channels == 1) {
        planes[i] = (0.299f * src[0] + 0.587f * src[1] + 0.114f * src[2]) / 127.5f - 1.0f;
      } else {
        for (int c = 0; c < 3; ++c) planes[size_t(c) * w * h + i] = src[c] / 127.5f - 1.0f;
      }
    }
  }
  const int n = cfg_.obs_size;
  if (!direct) {  // bilinear resize with pixel centres aligned, as cv2.resize does
    const float sx = float(w) / n, sy = float(h) / n;
    for (int c = 0; c < channels; ++c) {
      const float* src = scratch_.data() + size_t(c) * w * h;
      float* dst = out + size_t(c) * n * n;
      for (int y = 0; y < n; ++y) {
        const float fy = std::clamp((y + 0.5f) * sy - 0.5f, 0.0f, float(h - 1));
        const int y0 = int(fy), y1 = std::min(y0 + 1, h - 1);
        const float ty = fy - y0;
        for (int x = 0; x < n; ++x) {
          const float fx = std::clamp((x + 0.5f) * sx - 0.5f, 0.0f, float(w - 1));
          const int x0 = int(fx), x1 = std::min(x0 + 1, w - 1);
          const float tx = fx - x0;
          const float top = src[y0 * w + x0] + tx * (src[y0 * w + x1] - src[y0 * w + x0]);
          const float bot = src[y1 * w + x0] + tx * (src[y1 * w + x1] - src[y1 * w + x0]);
          dst[y * n + x] = top + ty * (bot - top);
        }
      }
    }
  }
  if (scene_.snow > 0) {  // falling snow: white specks, fixed by this step's seed
    Rng flakes(snow_seed_[r]);
    const int count = int(std::lround(scene_.snow * n * n));
    for (int k = 0; k < count; ++k) {
      const size_t i = size_t(flakes.uniform_int(uint64_t(n) * n));
      const float v = float(flakes.uniform(0.7, 1.0));
      for (int c = 0; c < channels; ++c) out[size_t(c) * n * n + i] = v;
    }
  }
}

void OdeWorld::render_view(Role r, uint8_t* rgb) const {
  render(r);
  for (int row = 0; row < render_h_; ++row) {
    const uint8_t* src = rgba_.data() + size_t(render_h_ - 1 - row) * render_w_ * 4;
    for (int col = 0; col < render_w_; ++col, src += 4, rgb += 3) {
      rgb[0] = src[0], rgb[1] = src[1], rgb[2] = src[2];
    }
  }
}

TopDown OdeWorld::top_down() const {
  ensure_renderer();
  TopDown td;
  const double margin = kWallThickness;  // the outer walls stand just outside [0, size]
  td.pixels_per_unit = 320.0 / (std::max(scene_.size_x, scene_.size_y) + 2 * margin);
  td.origin_x = td.origin_y = -margin;
  AgentDraw agents[2];
  for (Role r : kRoles) {
    const Pose& p = pose_[r];
    AgentDraw& a = agents[index(r)];
    a.x = p.x, a.y = p.y, a.z = scene_.ground_height(p.x, p.y), a.yaw_deg = p.yaw_deg;
    a.material = r == Role::kTracker ? kTrackerSkin : kTargetSkin;
  }
  td.image = renderer_->render_top_down(scene_, agents, 2, td.pixels_per_unit, margin);
  for (Role r : kRoles) {  // heading marks
    const Pose& p = pose_[r];
    const double len = 2 * cfg_.agent_radius;
    const Rgb c = r == Role::kTracker ? Rgb{40, 220, 255} : Rgb{255, 230, 40};
    td.image.draw_line(td.px(p.x), td.py(p.y), td.px(p.x + len * std::cos(p.yaw_deg * kDeg)),
                       td.py(p.y + len * std::sin(p.yaw_deg * kDeg)), c, 2);
  }
  return td;
}

ADVAT_REGISTER_WORLD(WorldEntry{
    "odeworld",
    "3D worlds of the paper (sec. 4.1) without Unreal: ODE physics, OSMesa first-person views "
    "(80x80 grey), DR Room / urban street / snow village / parking lot, 7 actions",
    OdeWorldConfig::specs(), [](const Params& p) -> std::unique_ptr<World> {
      return std::make_unique<OdeWorld>(OdeWorldConfig::from(p));
    }});

}  // namespace advat::odeworld

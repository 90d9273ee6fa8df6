// A complete advat plugin in one file (docs/plugins.md): a world, a reward shape and two
// scripted policies, registered through the shared-library entry point ADVAT_PLUGIN.
//
//   open_field  world   an empty walled square, egocentric windows of cell codes, 5 moves
//   gaussian    reward  r1 = A (2 exp(-(rho - rho_star)^2 / (2 sigma^2)) - 1), r2 = -r1
//   zigzag      policy  (target only) alternates two named actions, `leg` steps each
//   chaser      policy  (tracker only) privileged: steps toward the target's true position
//
// Built out of tree against an installed advat (CMakeLists.txt here, docs/plugins.md):
//   cmake -S examples/plugin -B build-example -DCMAKE_PREFIX_PATH=<advat prefix>
//   cmake --build build-example
// Use:
//   advat --plugin build-example/example_plugin.so list
//   advat eval build-example/open_field.yaml --episodes 5 --out /tmp/ex
#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "advat/error.h"
#include "advat/picture.h"
#include "advat/plugin.h"

namespace {

using advat::Role;

// ------------------------------------------------------------------------------ open_field

// Cell codes as in the paper's grid world: 0 free, 1 wall, 2 tracker, 4 target.
constexpr float kWall = 1, kTrackerCode = 2, kTargetCode = 4;
constexpr int kDx[5] = {0, 0, -1, 1, 0}, kDy[5] = {-1, 1, 0, 0, 0};  // up down left right stay
constexpr int kStay = 4;
constexpr int kPixelsPerCell = 4, kViewPixelsPerCell = 16;

class OpenField final : public advat::World {
 public:
  OpenField(int size, int view) : size_(size), half_(view / 2), occ_(size, size, 1.0, -0.5, -0.5) {
    spec_.name = "open_field";
    spec_.family = advat::WorldFamily::kGrid2d;  // rewards and episode rules use 2D defaults
    for (Role r : advat::kRoles) {
      spec_.observation[r] = advat::Shape{1, view, view};
      spec_.observation_range[r] = {0, kTrackerCode + kTargetCode};  // optional: unbounded
      spec_.num_actions[r] = 5;
      spec_.action_names[r] = {"up", "down", "left", "right", "stay"};
    }
    spec_.distance_unit = "cells";
    spec_.max_move_per_step = 1.0;
    spec_.noop_action = kStay;
    const int side = view * kViewPixelsPerCell;  // optional: a world without views keeps 0 x 0
    spec_.view = {{side, side}, {side, side}};
  }

  const advat::WorldSpec& spec() const override { return spec_; }
  advat::Pose pose(Role r) const override { return {double(pos_[r].x), double(pos_[r].y), 0}; }
  const advat::Occupancy& occupancy() const override { return occ_; }  // all free

  advat::Relation relation() const override {
    const int dx = pos_.target.x - pos_.tracker.x, dy = pos_.target.y - pos_.tracker.y;
    advat::Relation rel;
    rel.rho = std::hypot(double(dx), double(dy));
    rel.theta = (dx == 0 && dy == 0) ? 0.0 : std::atan2(dy, dx) * 180.0 / std::numbers::pi;
    if (rel.theta <= -180.0) rel.theta += 360.0;  // keep (-180, 180]
    rel.in_view = std::abs(dx) <= half_ && std::abs(dy) <= half_;
    return rel;
  }

  // The move that most reduces the larger coordinate gap; stay on the goal cell.
  int action_toward(Role r, double x, double y) const override {
    const advat::Cell goal = occ_.cell_of(x, y), c = pos_[r];
    const int dx = goal.x - c.x, dy = goal.y - c.y;
    if (dx == 0 && dy == 0) return kStay;
    if (std::abs(dx) >= std::abs(dy)) return dx < 0 ? 2 : 3;
    return dy < 0 ? 0 : 1;
  }

  void reset(advat::Rng& rng) override {
    // Everything random comes from rng: same seed, same episode.
    pos_.tracker = {int(rng.uniform_int(0, size_ - 1)), int(rng.uniform_int(0, size_ - 1))};
    pos_.target = {clamp(pos_.tracker.x + int(rng.uniform_int(-2, 2))),
                   clamp(pos_.tracker.y + int(rng.uniform_int(-2, 2)))};
  }

  void step(const advat::JointAction& a) override {
    for (Role r : advat::kRoles) {  // both move at once; walls stop, agents never block
      advat::Cell& c = pos_[r];
      c = {clamp(c.x + kDx[a[r]]), clamp(c.y + kDy[a[r]])};
    }
  }

  // Writes view*view floats into the caller's buffer; no allocation.
  void observe(Role r, float* out) const override {
    const int v = 2 * half_ + 1;
    const advat::Cell self = pos_[r], peer = pos_[advat::other(r)];
    for (int wy = 0; wy < v; ++wy)
      for (int wx = 0; wx < v; ++wx)
        out[wy * v + wx] = occ_.blocked({self.x - half_ + wx, self.y - half_ + wy}) ? kWall : 0;
    out[half_ * v + half_] += r == Role::kTracker ? kTrackerCode : kTargetCode;
    const int dx = peer.x - self.x, dy = peer.y - self.y;
    if (std::abs(dx) <= half_ && std::abs(dy) <= half_)
      out[(dy + half_) * v + dx + half_] += r == Role::kTracker ? kTargetCode : kTrackerCode;
  }

  std::string map_kind() const override { return "open"; }

  advat::TopDown top_down() const override {
    advat::TopDown td;
    td.image = advat::Image(size_ * kPixelsPerCell, size_ * kPixelsPerCell, {235, 235, 235});
    td.origin_x = td.origin_y = -0.5;  // the occupancy frame: a pose is its cell's centre
    td.pixels_per_unit = kPixelsPerCell;
    return td;
  }

  // Optional: what `r` sees, for people (Python's render("tracker"), pictures). Writes
  // spec().view[r] as RGB into the caller's buffer: the window, walls dark, agents as discs.
  void render_view(Role r, uint8_t* rgb) const override {
    const int v = 2 * half_ + 1, k = kViewPixelsPerCell;
    const advat::Cell self = pos_[r], peer = pos_[advat::other(r)];
    advat::Image img(v * k, v * k, {235, 235, 235});
    for (int wy = 0; wy < v; ++wy)
      for (int wx = 0; wx < v; ++wx)
        if (occ_.blocked({self.x - half_ + wx, self.y - half_ + wy}))
          img.fill_rect(wx * k, wy * k, k, k, {40, 40, 40});
    const double c = (half_ + 0.5) * k;
    const int dx = peer.x - self.x, dy = peer.y - self.y;
    if (std::abs(dx) <= half_ && std::abs(dy) <= half_)
      img.fill_circle(c + dx * k, c + dy * k, 0.4 * k, advat::kAgentColor[advat::other(r)]);
    img.fill_circle(c, c, 0.3 * k, advat::kAgentColor[r]);  // on top where they share a cell
    std::copy(img.pixels.begin(), img.pixels.end(), rgb);
  }

 private:
  int clamp(int v) const { return v < 0 ? 0 : (v >= size_ ? size_ - 1 : v); }

  int size_, half_;
  advat::WorldSpec spec_;
  advat::Occupancy occ_;
  advat::PerRole<advat::Cell> pos_;
};

// -------------------------------------------------------------------------------- gaussian

// Dense tracker reward peaking at rho_star; zero-sum everywhere.
class GaussianReward final : public advat::RewardShape {
 public:
  GaussianReward(double a, double sigma, double rho_star) : a_(a), sigma_(sigma), rho_(rho_star) {}
  advat::JointReward operator()(const advat::Relation& rel) const override {
    const double e = (rel.rho - rho_) / sigma_;
    const double r1 = a_ * (2.0 * std::exp(-0.5 * e * e) - 1.0);  // in [-A, A]
    return {r1, -r1};
  }
  double bound() const override { return a_; }

 private:
  double a_, sigma_, rho_;
};

// ---------------------------------------------------------------------------------- zigzag

class ZigzagPolicy final : public advat::Policy {
 public:
  ZigzagPolicy(int first, int second, int leg) : first_(first), second_(second), leg_(leg) {}
  int act(const advat::PolicyInput& in, advat::Rng&) override {
    return (in.t / leg_) % 2 == 0 ? first_ : second_;  // stateless: reset() has nothing to do
  }

 private:
  int first_, second_, leg_;
};

// Index of a named action of the role's world; a user error names the policy and the choices.
int action_index(const advat::PolicyContext& ctx, const std::string& name) {
  const std::vector<std::string>& names = ctx.world->action_names[ctx.role];
  for (size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return int(i);
  std::string known;
  for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
  throw advat::Error(std::string(advat::role_name(ctx.role)) + " policy 'zigzag': world '" +
                     ctx.world->name + "' has no action '" + name + "'" +
                     advat::did_you_mean(name, names) + "; its actions: " + known);
}

// ---------------------------------------------------------------------------------- chaser

// A privileged tracker: reads the true state through PolicyInput::world (a WorldView) and
// lets the world translate "go there" into one of its actions.
class ChaserPolicy final : public advat::Policy {
 public:
  int act(const advat::PolicyInput& in, advat::Rng&) override {
    const advat::Pose target = in.world->pose(advat::other(in.role));
    return in.world->action_toward(in.role, target.x, target.y);
  }
};

// ------------------------------------------------------------------------------ registration

void register_all(advat::Registry& r) {
  using advat::ParamSpec;

  advat::WorldEntry w;
  w.name = "open_field";
  w.summary = "example plugin: an empty walled square, egocentric windows of cell codes, 5 moves";
  w.params = {ParamSpec::Int("size", 20, 3, 1000, "side of the square in cells"),
              ParamSpec::Int("view", 5, 1, 99, "side of the egocentric window, odd")};
  w.make = [](const advat::Params& p) -> std::unique_ptr<advat::World> {
    const int view = int(p.get_int("view"));
    if (view % 2 == 0)  // a check the spec cannot express
      throw advat::Error("view must be odd, got " + std::to_string(view));
    return std::make_unique<OpenField>(int(p.get_int("size")), view);
  };
  r.worlds.add(std::move(w));

  advat::RewardEntry g;
  g.name = "gaussian";
  g.summary = "example plugin: r1 = A (2 exp(-(rho - rho_star)^2 / (2 sigma^2)) - 1), r2 = -r1";
  g.params = {ParamSpec::Double("A", 1, 1e-9, 1e9, "reward bound"),
              ParamSpec::Double("sigma", 2, 1e-6, 1e9, "width of the bump, world units"),
              ParamSpec::Double("rho_star", 0, 0, 1e9, "distance of the peak, world units")};
  // Per-family defaults: 3D worlds measure in metres and want the target 2.5 m ahead.
  g.adapt_defaults = [](const advat::WorldSpec& world, advat::ParamSpecs& specs) {
    if (world.family == advat::WorldFamily::kPhysics3d) advat::set_default(specs, "rho_star", 2.5);
  };
  g.make = [](const advat::Params& p) -> std::unique_ptr<advat::RewardShape> {
    return std::make_unique<GaussianReward>(p.get_double("A"), p.get_double("sigma"),
                                            p.get_double("rho_star"));
  };
  r.rewards.add(std::move(g));

  advat::PolicyEntry z;
  z.name = "zigzag";
  z.summary = "example plugin: alternates two named actions, `leg` steps each";
  z.params = {
      ParamSpec::String("first", "right",
                        "action of legs 1, 3, 5, ... (a name from the world's action_names)"),
      ParamSpec::String("second", "down", "action of legs 2, 4, 6, ..."),
      ParamSpec::Int("leg", 4, 1, 100000, "steps per leg")};
  z.for_tracker = false;  // a target behaviour
  z.make = [](const advat::Params& p,
              const advat::PolicyContext& ctx) -> std::unique_ptr<advat::Policy> {
    return std::make_unique<ZigzagPolicy>(action_index(ctx, p.get_string("first")),
                                          action_index(ctx, p.get_string("second")),
                                          int(p.get_int("leg")));
  };
  r.policies.add(std::move(z));

  advat::PolicyEntry c;
  c.name = "chaser";
  c.summary = "example plugin: privileged tracker, one action_toward the target's pose per step";
  c.for_target = false;
  c.make = [](const advat::Params&, const advat::PolicyContext&) -> std::unique_ptr<advat::Policy> {
    return std::make_unique<ChaserPolicy>();
  };
  r.policies.add(std::move(c));
}

}  // namespace

ADVAT_PLUGIN("example", register_all)

#include "fakes.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include "advat/registry.h"

namespace advat::testing {
namespace {

class LineWorld : public World {
 public:
  LineWorld(const Params& p, WorldFamily family, const std::string& name)
      : size_(static_cast<int>(p.get_int("size"))), occ_(size_, 1) {
    spec_.name = name;
    spec_.family = family;
    spec_.observation = {Shape{1, 1, 2}, Shape{1, 1, 2}};
    spec_.num_actions = {3, 3};
    spec_.action_names = {{"left", "right", "stay"}, {"left", "right", "stay"}};
    spec_.noop_action = 2;
    kind_ = p.get_string("kind");
  }
  const WorldSpec& spec() const override { return spec_; }
  Pose pose(Role r) const override { return {double(pos_[r]), 0, 0}; }
  Relation relation() const override {
    double rho = std::abs(pos_.target - pos_.tracker);
    return {rho, 0, rho <= 3};
  }
  const Occupancy& occupancy() const override { return occ_; }
  int action_toward(Role r, double x, double) const override {
    return x < pos_[r] ? 0 : x > pos_[r] ? 1 : 2;
  }
  void reset(Rng&) override { pos_ = {0, 1}; }
  void step(const JointAction& a) override {
    for (Role r : kRoles) {
      int d = a[r] == 0 ? -1 : a[r] == 1 ? 1 : 0;
      pos_[r] = std::clamp(pos_[r] + d, 0, size_ - 1);
    }
  }
  void observe(Role r, float* out) const override {
    out[0] = float(pos_[r]);
    out[1] = float(pos_[other(r)]);
  }
  std::string map_kind() const override { return kind_; }
  TopDown top_down() const override { return {Image(size_, 1), 0, 0, 1}; }

 private:
  int size_;
  Occupancy occ_;
  WorldSpec spec_;
  std::string kind_;
  PerRole<int> pos_{0, 1};
};

WorldEntry line_world(const char* name, WorldFamily family) {
  WorldEntry e;
  e.name = name;
  e.summary = "test-only line world";
  e.params = {
      ParamSpec::Int("size", 10, 2, 1000, "cells on the line"),
      ParamSpec::Choice("kind", "block", {"block", "maze"}, "map kind label"),
      ParamSpec::Double("speed", 1.5, 0, 1e9, "unused"),
      ParamSpec::Bool("verbose", false, "unused"),
      ParamSpec::String("label", "none", "unused"),
  };
  e.make = [name = std::string(name), family](const Params& p) {
    return std::make_unique<LineWorld>(p, family, name);
  };
  return e;
}

class FakeReward : public RewardShape {
 public:
  explicit FakeReward(const Params& p) : a_(p.get_double("A")), zeta_(p.get_double("zeta")) {}
  JointReward operator()(const Relation& rel) const override {
    double r1 = a_ - zeta_ * rel.rho / 100.0;
    return {r1, -r1};
  }
  double bound() const override { return a_; }

 private:
  double a_, zeta_;
};

class FixedPolicy : public Policy {
 public:
  explicit FixedPolicy(int action) : action_(action) {}
  int act(const PolicyInput&, Rng&) override { return action_; }

 private:
  int action_;
};

RewardEntry fake_reward() {
  RewardEntry e;
  e.name = kFakeReward;
  e.summary = "test-only reward";
  e.params = {ParamSpec::Double("A", 1, 0, 100, "bound"),
              ParamSpec::Double("zeta", 2, -1e9, 1e9, "distance weight"),
              ParamSpec::Double("mu", 1, 0, 1e9, "target penalty")};
  e.adapt_defaults = [](const WorldSpec& w, ParamSpecs& specs) {
    set_default(specs, "zeta", w.family == WorldFamily::kGrid2d ? 2.0 : 5.0);
  };
  e.make = [](const Params& p) -> std::unique_ptr<RewardShape> {
    return std::make_unique<FakeReward>(p);
  };
  return e;
}

// A policy that plays the integer parameter `action_param`, or `fixed` when that is empty.
PolicyEntry fake_policy(const char* name, ParamSpec param, const std::string& action_param,
                        int fixed) {
  PolicyEntry e;
  e.name = name;
  e.summary = "test-only fixed action";
  e.params = {std::move(param)};
  e.make = [action_param, fixed](const Params& p, const PolicyContext&) -> std::unique_ptr<Policy> {
    return std::make_unique<FixedPolicy>(
        action_param.empty() ? fixed : static_cast<int>(p.get_int(action_param)));
  };
  return e;
}

PolicyEntry fake_oracle() {
  PolicyEntry e = fake_policy(kFakeOracle, ParamSpec::Double("gain", 1.0, 0, 10, "unused"), "", 1);
  e.for_target = false;
  e.adapt_defaults = [](const WorldSpec& w, ParamSpecs& specs) {
    if (w.family == WorldFamily::kPhysics3d) set_default(specs, "gain", 3.0);
  };
  return e;
}

PolicyEntry fake_other() {
  PolicyEntry e = fake_policy(kFakeOther, ParamSpec::Int("speed", 7, 1, 100, "unused"), "", 1);
  e.adapt_role_defaults = [](Role r, const WorldSpec&, ParamSpecs& specs) {
    if (r == Role::kTarget) set_default(specs, "speed", int64_t{9});
  };
  return e;
}

}  // namespace

std::string fake_scenario_text() {
  return "world:\n"
         "  name: fake_line\n"
         "reward:\n"
         "  name: fake_pzr\n"
         "tracker:\n"
         "  policy: fake_still\n"
         "target:\n"
         "  policy: fake_still\n";
}

ADVAT_REGISTER_WORLD(line_world(kFakeWorld, WorldFamily::kGrid2d));
ADVAT_REGISTER_WORLD(line_world(kFakeWorld3d, WorldFamily::kPhysics3d));
ADVAT_REGISTER_REWARD(fake_reward());
ADVAT_REGISTER_POLICY(fake_policy(kFakeStill,
                                  ParamSpec::Int("action", 2, 0, 2, "the action played every step"),
                                  "action", 0));
ADVAT_REGISTER_POLICY(fake_oracle());
ADVAT_REGISTER_POLICY(fake_other());

}  // namespace advat::testing

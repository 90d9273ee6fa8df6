#include "rewards/rewards.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>

#include "advat/error.h"
#include "advat/registry.h"

namespace advat::rewards {
namespace {

// |a - b| for angles in degrees, as the shorter way round: a tracker facing 170 deg off its
// expected bearing of -170 deg is 20 deg off, not 340.
double angle_error(double a, double b) {
  double d = std::fmod(std::abs(a - b), 360.0);
  return d > 180.0 ? 360.0 - d : d;
}

const char* kPenaltyChoices[] = {"paper", "normalized"};

}  // namespace

PzrParams PzrParams::from(const Params& p, bool zero_sum) {
  PzrParams r;
  r.A = p.get_double("A");
  r.zeta = p.get_double("zeta");
  r.xi = p.get_double("xi");
  r.rho_star = p.get_double("rho_star");
  r.rho_max = p.get_double("rho_max");
  r.theta_star = p.get_double("theta_star");
  r.theta_max = p.get_double("theta_max");
  // The config layer enforces the spec ranges; this guards Params built in code.
  if (!(r.A > 0 && r.rho_max > 0 && r.theta_max > 0)) {
    throw Error(p.owner() + ": A, rho_max and theta_max must be > 0; got A " + std::to_string(r.A) +
                ", rho_max " + std::to_string(r.rho_max) + ", theta_max " +
                std::to_string(r.theta_max));
  }
  if (zero_sum) {
    r.mu = r.nu = 0;
    r.target_penalty = TargetPenalty::kNone;
    return r;
  }
  r.mu = p.get_double("mu");
  r.nu = p.get_double("nu");
  const std::string& tp = p.get_string("target_penalty");
  if (tp == kPenaltyChoices[0]) {
    r.target_penalty = TargetPenalty::kPaper;
  } else if (tp == kPenaltyChoices[1]) {
    r.target_penalty = TargetPenalty::kNormalized;
  } else {
    throw Error(p.owner() + ": target_penalty '" + tp + "' is not one of paper, normalized");
  }
  return r;
}

double PzrReward::tracker_reward(const Relation& rel) const {
  double r1 = p_.A - p_.zeta * std::abs(rel.rho - p_.rho_star) / p_.rho_max -
              p_.xi * angle_error(rel.theta, p_.theta_star) / p_.theta_max;
  return std::clamp(r1, -p_.A, p_.A);
}

double PzrReward::penalty(const Relation& rel) const {
  if (p_.target_penalty == PzrParams::TargetPenalty::kNone) return 0;
  const double half_fov = p_.theta_max / 2;
  double far = std::max(rel.rho - p_.rho_max, 0.0);
  double aside = std::max(std::abs(rel.theta) - half_fov, 0.0);
  if (p_.target_penalty == PzrParams::TargetPenalty::kNormalized) {
    far /= p_.rho_max;
    aside /= half_fov;
  }
  return p_.mu * far + p_.nu * aside;
}

JointReward PzrReward::operator()(const Relation& rel) const {
  const double r1 = tracker_reward(rel);
  JointReward r;
  r.tracker = r1;
  if (p_.target_penalty == PzrParams::TargetPenalty::kNone) {
    r.target = -r1;
    return r;
  }
  // Inside the observable zone both penalties are exactly 0.0, so r2 is exactly -r1 there.
  r.target = std::clamp(-r1 - penalty(rel), -p_.A, p_.A);
  return r;
}

ParamSpecs reward_specs(WorldFamily family, bool zero_sum) {
  const bool d3 = family == WorldFamily::kPhysics3d;
  // Table 2: 2D column | 3D column.
  ParamSpecs s = {
      ParamSpec::Double("A", 1.0, 1e-9, 1e9, "reward bound: r1, r2 are clipped to [-A, A]"),
      ParamSpec::Double("zeta", 2.0, 0, 1e9, "weight of the distance error in r1 (eq. 5)"),
      ParamSpec::Double("xi", d3 ? 2.0 : 0.0, 0, 1e9, "weight of the angle error in r1 (eq. 5)"),
      ParamSpec::Double("rho_star", d3 ? 2.5 : 0.0, 0, 1e9,
                        "expected distance of the target, world units"),
      ParamSpec::Double("rho_max", d3 ? 5.0 : 6.0, 1e-9, 1e9,
                        "max observable distance, world units"),
      ParamSpec::Double("theta_star", 0.0, -180, 180,
                        "expected angle of the target from the tracker's front, degrees"),
      ParamSpec::Double("theta_max", d3 ? 90.0 : 360.0, 1e-9, 360,
                        "max view angle (field of view), degrees"),
  };
  if (!zero_sum) {
    s.push_back(ParamSpec::Double("mu", d3 ? 2.0 : 1.0, 0, 1e9,
                                  "target penalty per unit of distance beyond rho_max (eq. 6)"));
    s.push_back(ParamSpec::Double("nu", d3 ? 2.0 : 0.0, 0, 1e9,
                                  "target penalty per degree beyond theta_max/2 (eq. 6)"));
    s.push_back(ParamSpec::Choice(
        "target_penalty", kPenaltyChoices[0], {kPenaltyChoices[0], kPenaltyChoices[1]},
        "paper: eq. 6 as printed; normalized: the reference code's form, penalties divided "
        "by rho_max and theta_max/2"));
  }
  return s;
}

namespace {

RewardEntry reward_entry(const char* name, const char* summary, bool zero_sum) {
  RewardEntry e;
  e.name = name;
  e.summary = summary;
  e.params = reward_specs(WorldFamily::kGrid2d, zero_sum);
  e.adapt_defaults = [zero_sum](const WorldSpec& world, ParamSpecs& specs) {
    for (const ParamSpec& d : reward_specs(world.family, zero_sum)) {
      set_default(specs, d.name, d.default_value);
    }
  };
  e.make = [zero_sum](const Params& p) -> std::unique_ptr<RewardShape> {
    return std::make_unique<PzrReward>(PzrParams::from(p, zero_sum));
  };
  return e;
}

}  // namespace

ADVAT_REGISTER_REWARD(reward_entry(
    "pzr",
    "partial zero-sum reward (paper eq. 5-6): zero-sum inside the observable zone, the "
    "target penalised beyond it",
    false));
ADVAT_REGISTER_REWARD(reward_entry("zero_sum", "r1 of paper eq. 5 for the tracker, r2 = -r1",
                                   true));

}  // namespace advat::rewards

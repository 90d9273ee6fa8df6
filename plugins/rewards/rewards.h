// The tracker/target reward shapes of the paper: the partial zero-sum reward `pzr` (eq. 5-6,
// Table 2) and the plain `zero_sum` baseline, both from one parameterised implementation.
#pragma once

#include "advat/params.h"
#include "advat/reward.h"
#include "advat/world.h"

namespace advat::rewards {

struct PzrParams {
  // How the target's out-of-range penalties of eq. 6 are scaled.
  enum class TargetPenalty {
    kPaper,       // mu * max(rho - rho_max, 0) + nu * max(|theta| - theta_max/2, 0)
    kNormalized,  // the reference code: the two terms divided by rho_max and theta_max/2
    kNone,        // zero-sum: r2 = -r1 everywhere
  };

  // Defaults are Table 2's 2D column; theta in degrees, distances in world units.
  double A = 1, zeta = 2, xi = 0, mu = 1, nu = 0;
  double rho_star = 0, rho_max = 6, theta_star = 0, theta_max = 360;
  TargetPenalty target_penalty = TargetPenalty::kPaper;

  // Reads the parameters declared by reward_specs(); kNone when `zero_sum`.
  static PzrParams from(const Params& p, bool zero_sum);
};

class PzrReward : public RewardShape {
 public:
  explicit PzrReward(const PzrParams& p) : p_(p) {}

  // r1 of eq. 5, clipped to [-A, A].
  double tracker_reward(const Relation& rel) const;
  JointReward operator()(const Relation& rel) const override;
  double bound() const override { return p_.A; }
  // Eq. 6's mu and nu terms (0 inside the observable zone and for zero_sum); r2 is
  // clip(-r1 - penalty, -A, A).
  double penalty(const Relation& rel) const override;
  const PzrParams& params() const { return p_; }

 private:
  PzrParams p_;
};

// Parameter specs with the defaults of Table 2's column for `family`. zero_sum shapes declare
// only the tracker's terms (no mu, nu, target_penalty).
ParamSpecs reward_specs(WorldFamily family, bool zero_sum);

}  // namespace advat::rewards

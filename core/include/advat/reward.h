// Reward shapes score the relation after each step (paper eq. 5-6); zero_sum and pzr live in
// plugins/rewards.
#pragma once

#include "advat/types.h"

namespace advat {

class RewardShape {
 public:
  virtual ~RewardShape() = default;
  virtual JointReward operator()(const Relation& rel) const = 0;
  // A of eq. 5: both rewards lie in [-bound(), bound()].
  virtual double bound() const = 0;
  // The penalty term this step charges the target on top of the zero-sum part, before any
  // clipping (pzr: eq. 6's out-of-range penalties): what makes the game general-sum. Shapes
  // without one keep the default 0. Summed per episode into eval.csv's `penalty`.
  virtual double penalty(const Relation& /*rel*/) const { return 0; }
};

}  // namespace advat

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
};

}  // namespace advat

// The `mixture` policy: a mixed strategy over policies (a PSRO meta-strategy, a population's
// Nash mixture). At each episode start it draws one member by its weight from the episode's
// own stream (Policy::start_episode), and that member plays the whole episode with the
// randomness it would have had playing alone.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "advat/policy.h"

namespace advat::opponents {

class MixturePolicy : public Policy {
 public:
  // `weights` are non-negative with a positive sum (normalised here); `labels` name the
  // members in result tables.
  MixturePolicy(std::vector<std::unique_ptr<Policy>> members, const std::vector<double>& weights,
                std::vector<std::string> labels);
  void start_episode(Rng& episode_rng) override;
  void reset() override { members_[current_]->reset(); }
  int act(const PolicyInput& in, Rng& rng) override { return members_[current_]->act(in, rng); }
  // "i:label" of the member playing this episode (index in `members:` from 0); a nested
  // mixture adds its own: "2/0:rambler".
  std::string played() const override;
  size_t current() const { return current_; }

 private:
  std::vector<std::unique_ptr<Policy>> members_;
  std::vector<double> cumulative_;  // normalised, the last exactly 1
  std::vector<std::string> labels_;
  size_t current_ = 0;
};

}  // namespace advat::opponents

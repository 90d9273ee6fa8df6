// Accumulators for the paper's metrics: AR (summed tracker reward), EL (episode length) and
// the success rate (episodes that reached the maximum length), as mean and std.
#pragma once

#include <cmath>
#include <cstdint>

#include "advat/match.h"

namespace advat {

// Welford's running mean and (population) standard deviation, as the paper's "mean +- std
// over 100 runs".
class RunningStat {
 public:
  void add(double x) {
    ++n_;
    double d = x - mean_;
    mean_ += d / double(n_);
    m2_ += d * (x - mean_);
  }
  int64_t count() const { return n_; }
  double mean() const { return n_ ? mean_ : 0.0; }
  double std() const { return n_ ? std::sqrt(m2_ / double(n_)) : 0.0; }

 private:
  int64_t n_ = 0;
  double mean_ = 0, m2_ = 0;
};

struct EvalSummary {
  RunningStat ar, el, target_return, penalty, success;
  void add(const EpisodeStats& e) {
    ar.add(e.tracker_return);
    el.add(e.length);
    target_return.add(e.target_return);
    penalty.add(e.penalty);
    success.add(e.success ? 1.0 : 0.0);
  }
};

}  // namespace advat

// The statistics of every lab table: a summary of one trial's validation curve (best, final,
// steps to a threshold, area under the curve), the percentile of sorted values, and
// percentile-bootstrap confidence intervals of a mean (over seeds, or over episodes) and of
// paired differences (arms on the same seeds, or trackers on the same test episodes).
#pragma once

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "advat/metrics.h"

namespace advat::lab {

// One validation row of metrics.csv.
struct CurvePoint {
  double global_updates = 0, env_steps = 0, wall_seconds = 0, ar = 0, el = 0;
};

// The validation curve of a run's metrics.csv (columns global_updates, env_steps,
// wall_seconds, val_ar_mean, val_el_mean). Throws advat::Error naming the file and line on a
// missing column or a field that is not a number.
std::vector<CurvePoint> read_validation_curve(const std::string& metrics_csv);

struct ThresholdReach {
  double ar = 0;                           // the threshold on the validation AR
  double env_steps = 0, wall_seconds = 0;  // at the first row with ar >= threshold; NaN if none
};

struct CurveSummary {
  int validations = 0;
  double global_updates = 0, env_steps = 0, wall_seconds = 0;  // at the last row
  double best_ar = 0, best_el = 0;    // the row with the highest AR (the first if tied)
  double final_ar = 0, final_el = 0;  // the last row
  double auc_ar = 0;                  // normalised_area(curve)
  std::vector<ThresholdReach> reach;  // one per threshold, in the order given
};

// Everything NaN (validations 0) for an empty curve.
CurveSummary summarize_curve(const std::vector<CurvePoint>& curve,
                             const std::vector<double>& thresholds);

// The trapezoid-rule area under AR over env_steps, from the first to the last validation,
// divided by that env-step span: the curve's mean height, in reward units. One point: its AR;
// none: NaN. Reads as "the mean validation AR over training", so a faster learner scores
// higher even when both end at the same level.
double normalised_area(const std::vector<CurvePoint>& curve);

// How far a validation curve was still moving at its end: the least-squares slope of the
// validation AR over global updates through the last quarter of its validations (rows with
// a NaN AR left out; at least 3 validations, so the last max(3, ceil(n/4)) of n), in AR per
// 10K global updates, with its standard error. slope and se are NaN below 3 validations.
struct CurveTrend {
  int points = 0;  // validations the slope was fitted to (0 below 3)
  double slope = std::nan(""), se = std::nan("");
  // The slope points the way `sign` (+1: AR rising, -1: falling) by more than two standard
  // errors: the curve was still improving that way at its end.
  bool moving(int sign) const { return points > 0 && sign * slope > 2 * se; }
};
constexpr double kTrendUpdates = 10000;  // CurveTrend::slope is AR per this many updates
CurveTrend end_trend(const std::vector<CurvePoint>& curve);

struct BootstrapOptions {
  int samples = 10000;  // B resamples
  uint64_t seed = 1;    // every interval draws from advat::Rng(seed), afresh
  double level = 0.95;
};

// A mean with its confidence interval over the finite values given (NaN values are left
// out and not counted in n). lo and hi are NaN when n < 2.
struct Interval {
  int n = 0;
  double mean = 0, lo = 0, hi = 0;
  bool resolved() const { return n >= 2 && (lo > 0 || hi < 0); }  // excludes 0
};

// The mean, sample standard deviation (n - 1) and standard error of values added one by one
// (a cell of payoff.csv); sd and se are NaN below 2 values.
struct SampleMoments {
  RunningStat s;
  double sd() const {
    const double n = double(s.count());
    return n > 1 ? s.std() * std::sqrt(n / (n - 1)) : std::nan("");
  }
  double se() const { return sd() / std::sqrt(double(s.count())); }
};

// The q-quantile of sorted values, linear interpolation between order statistics (the usual
// "type 7" percentile). Throws advat::Error on no values.
double percentile(const std::vector<double>& sorted, double q);

// Percentile bootstrap of the mean: B means of n values drawn with replacement, their
// (1-level)/2 and (1+level)/2 quantiles (linear interpolation between order statistics).
Interval bootstrap_mean(const std::vector<double>& values, const BootstrapOptions& o);

// The mean of a[i] - b[i] over the i where both are finite (the same seed in two arms) and
// its bootstrap interval: pairs are resampled, not the two arms separately.
Interval bootstrap_paired_difference(const std::vector<double>& a, const std::vector<double>& b,
                                     const BootstrapOptions& o);

}  // namespace advat::lab

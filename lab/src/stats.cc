#include "advat/lab/stats.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

#include "advat/csv.h"
#include "advat/error.h"
#include "advat/rng.h"

namespace advat::lab {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double parse_number(const std::string& text, const std::string& where) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size())
    throw Error(fmt::format("{}: '{}' is not a number", where, text));
  return v;
}

Interval bootstrap_finite(const std::vector<double>& x, const BootstrapOptions& o) {
  Interval r;
  r.n = int(x.size());
  if (x.empty()) return {0, kNaN, kNaN, kNaN};
  double sum = 0;
  for (double v : x) sum += v;
  r.mean = sum / double(x.size());
  if (x.size() < 2) {
    r.lo = r.hi = kNaN;
    return r;
  }
  Rng rng(o.seed);
  std::vector<double> means(size_t(std::max(1, o.samples)));
  for (double& m : means) {
    double s = 0;
    for (size_t k = 0; k < x.size(); ++k) s += x[rng.uniform_int(uint64_t(x.size()))];
    m = s / double(x.size());
  }
  std::sort(means.begin(), means.end());
  r.lo = percentile(means, (1 - o.level) / 2);
  r.hi = percentile(means, (1 + o.level) / 2);
  return r;
}

}  // namespace

double percentile(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) throw Error("percentile of no values");
  const double pos = q * double(sorted.size() - 1);
  const size_t i = size_t(std::floor(pos));
  if (i + 1 >= sorted.size()) return sorted.back();
  return sorted[i] + (pos - double(i)) * (sorted[i + 1] - sorted[i]);
}

std::vector<CurvePoint> read_validation_curve(const std::string& metrics_csv) {
  const auto rows = read_csv(metrics_csv);
  if (rows.empty()) throw Error(metrics_csv + ": empty file, expected a header row");
  const char* names[] = {"global_updates", "env_steps", "wall_seconds", "val_ar_mean",
                         "val_el_mean"};
  size_t col[5];
  for (int c = 0; c < 5; ++c) {
    auto it = std::find(rows[0].begin(), rows[0].end(), names[c]);
    if (it == rows[0].end())
      throw Error(fmt::format("{}:1: no column '{}' (not a metrics.csv of advat train?)",
                              metrics_csv, names[c]));
    col[c] = size_t(it - rows[0].begin());
  }
  std::vector<CurvePoint> curve;
  for (size_t r = 1; r < rows.size(); ++r) {
    if (rows[r].size() != rows[0].size())
      throw Error(fmt::format("{}:{}: {} fields, the header has {}", metrics_csv, r + 1,
                              rows[r].size(), rows[0].size()));
    double v[5];
    for (int c = 0; c < 5; ++c)
      v[c] = parse_number(rows[r][col[c]], fmt::format("{}:{}: {}", metrics_csv, r + 1, names[c]));
    curve.push_back({v[0], v[1], v[2], v[3], v[4]});
  }
  return curve;
}

double normalised_area(const std::vector<CurvePoint>& c) {
  if (c.empty()) return kNaN;
  const double span = c.back().env_steps - c.front().env_steps;
  if (c.size() == 1 || span <= 0) return c.back().ar;
  double area = 0;
  for (size_t i = 1; i < c.size(); ++i)
    area += 0.5 * (c[i].ar + c[i - 1].ar) * (c[i].env_steps - c[i - 1].env_steps);
  return area / span;
}

CurveTrend end_trend(const std::vector<CurvePoint>& curve) {
  std::vector<const CurvePoint*> finite;
  for (const auto& p : curve)
    if (std::isfinite(p.ar) && std::isfinite(p.global_updates)) finite.push_back(&p);
  const size_t n = finite.size();
  CurveTrend t;
  if (n < 3) return t;
  const size_t k = std::max<size_t>(3, (n + 3) / 4);
  double mx = 0, my = 0;
  for (size_t i = n - k; i < n; ++i) mx += finite[i]->global_updates, my += finite[i]->ar;
  mx /= double(k), my /= double(k);
  double sxx = 0, sxy = 0;
  for (size_t i = n - k; i < n; ++i) {
    const double dx = finite[i]->global_updates - mx;
    sxx += dx * dx, sxy += dx * (finite[i]->ar - my);
  }
  if (!(sxx > 0)) return t;  // every validation at one update count: no slope
  const double b = sxy / sxx;
  double ssr = 0;
  for (size_t i = n - k; i < n; ++i) {
    const double r = finite[i]->ar - my - b * (finite[i]->global_updates - mx);
    ssr += r * r;
  }
  t.points = int(k);
  t.slope = b * kTrendUpdates;
  t.se = std::sqrt(ssr / double(k - 2) / sxx) * kTrendUpdates;
  return t;
}

CurveSummary summarize_curve(const std::vector<CurvePoint>& c,
                             const std::vector<double>& thresholds) {
  CurveSummary s;
  s.validations = int(c.size());
  for (double t : thresholds) s.reach.push_back({t, kNaN, kNaN});
  if (c.empty()) {
    s.global_updates = s.env_steps = s.wall_seconds = kNaN;
    s.best_ar = s.best_el = s.final_ar = s.final_el = s.auc_ar = kNaN;
    return s;
  }
  size_t best = 0;
  for (size_t i = 1; i < c.size(); ++i)
    if (c[i].ar > c[best].ar) best = i;
  s.global_updates = c.back().global_updates;
  s.env_steps = c.back().env_steps;
  s.wall_seconds = c.back().wall_seconds;
  s.best_ar = c[best].ar;
  s.best_el = c[best].el;
  s.final_ar = c.back().ar;
  s.final_el = c.back().el;
  s.auc_ar = normalised_area(c);
  for (auto& r : s.reach)
    for (const auto& p : c)
      if (p.ar >= r.ar) {
        r.env_steps = p.env_steps;
        r.wall_seconds = p.wall_seconds;
        break;
      }
  return s;
}

Interval bootstrap_mean(const std::vector<double>& values, const BootstrapOptions& o) {
  std::vector<double> x;
  for (double v : values)
    if (std::isfinite(v)) x.push_back(v);
  return bootstrap_finite(x, o);
}

Interval bootstrap_paired_difference(const std::vector<double>& a, const std::vector<double>& b,
                                     const BootstrapOptions& o) {
  if (a.size() != b.size())
    throw Error(fmt::format("paired difference of {} and {} values", a.size(), b.size()));
  std::vector<double> d;
  for (size_t i = 0; i < a.size(); ++i)
    if (std::isfinite(a[i]) && std::isfinite(b[i])) d.push_back(a[i] - b[i]);
  return bootstrap_finite(d, o);
}

}  // namespace advat::lab

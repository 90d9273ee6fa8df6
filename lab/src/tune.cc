#include "advat/lab/tune.h"

#include <fmt/format.h>

#include <cmath>
#include <nlopt.hpp>

namespace advat::lab {
namespace {

struct Algorithm {
  const char* name;
  nlopt::algorithm id;
};
constexpr Algorithm kAlgorithms[] = {
    {"LN_BOBYQA", nlopt::LN_BOBYQA},   {"LN_SBPLX", nlopt::LN_SBPLX},
    {"LN_COBYLA", nlopt::LN_COBYLA},   {"GN_DIRECT_L", nlopt::GN_DIRECT_L},
    {"GN_CRS2_LM", nlopt::GN_CRS2_LM}, {"GN_ISRES", nlopt::GN_ISRES},
};

nlopt::algorithm find_algorithm(const std::string& name) {
  for (const auto& a : kAlgorithms)
    if (name == a.name) return a.id;
  throw Error(fmt::format("unknown algorithm '{}'{}; known: {}", name,
                          did_you_mean(name, tune_algorithms()),
                          fmt::join(tune_algorithms(), ", ")));
}

// NLopt searches x in [lo, hi]; a log field's x is log10 of its value.
double to_x(const TuneField& f, double v) { return f.log ? std::log10(v) : v; }
double to_value(const TuneField& f, double x) {
  double v = x;
  // 12 significant digits: 10^log10(0.2) comes back as 0.2, not 0.20000000000000004.
  if (f.log) v = std::stod(fmt::format("{:.12g}", std::pow(10.0, x)));
  v = std::clamp(v, f.min, f.max);  // pow may step just outside
  return f.integer ? std::round(v) : v;
}

void check_fields(const std::vector<TuneField>& fields) {
  if (fields.empty()) throw Error("tune: no fields to search");
  for (const auto& f : fields) check_tune_field(f);
}

std::string status_name(nlopt::result r) {
  switch (r) {
    case nlopt::MAXEVAL_REACHED:
      return "max_points";
    case nlopt::MAXTIME_REACHED:
      return "max_time";
    case nlopt::XTOL_REACHED:
      return "xtol";
    case nlopt::FTOL_REACHED:
      return "ftol";
    case nlopt::STOPVAL_REACHED:
      return "stopval";
    default:
      return "success";
  }
}

}  // namespace

void check_tune_field(const TuneField& f) {
  if (!(f.min < f.max))
    throw Error(fmt::format("field {}: min {} must be below max {}", f.name, f.min, f.max));
  if (f.log && f.min <= 0)
    throw Error(fmt::format("field {}: a log-scale field needs min > 0, got {}", f.name, f.min));
  if (!(f.start >= f.min && f.start <= f.max))
    throw Error(
        fmt::format("field {}: start {} is outside [{}, {}]", f.name, f.start, f.min, f.max));
}

const std::vector<std::string>& tune_algorithms() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> v;
    for (const auto& a : kAlgorithms) v.push_back(a.name);
    return v;
  }();
  return names;
}

TuneResult tune(const std::vector<TuneField>& fields, const TuneOptions& o,
                const std::function<double(const TunePoint&)>& objective,
                const std::function<void(const TunePoint&)>& on_point) {
  check_fields(fields);
  if (o.max_points < 1) throw Error("tune: the point budget must be at least 1");
  nlopt::srand(static_cast<unsigned long>(o.seed));
  nlopt::opt opt(find_algorithm(o.algorithm), unsigned(fields.size()));
  std::vector<double> lo, hi, x;
  for (const auto& f : fields) {
    lo.push_back(to_x(f, f.min));
    hi.push_back(to_x(f, f.max));
    x.push_back(to_x(f, f.start));
  }
  opt.set_lower_bounds(lo);
  opt.set_upper_bounds(hi);
  opt.set_maxeval(o.max_points);
  if (o.max_seconds > 0) opt.set_maxtime(o.max_seconds);
  opt.set_xtol_rel(o.xtol_rel);

  TuneResult r;
  struct Context {
    const std::vector<TuneField>& fields;
    const std::function<double(const TunePoint&)>& objective;
    const std::function<void(const TunePoint&)>& on_point;
    TuneResult& r;
    std::string stop_message, failure;
  } ctx{fields, objective, on_point, r, "", ""};
  auto f = [](unsigned n, const double* xs, double*, void* data) -> double {
    auto& c = *static_cast<Context*>(data);
    TunePoint p;
    p.index = int(c.r.points.size());
    for (unsigned i = 0; i < n; ++i) p.values.push_back(to_value(c.fields[i], xs[i]));
    try {
      p.objective = c.objective(p);
    } catch (const TuneStop& e) {
      c.stop_message = e.what();
      throw nlopt::forced_stop();
    } catch (const std::exception& e) {
      c.failure = e.what();  // NLopt keeps only "failure"; the message is ours
      throw;
    }
    c.r.points.push_back(p);
    if (c.on_point) c.on_point(p);
    return p.objective;
  };
  if (o.maximize)
    opt.set_max_objective(f, &ctx);
  else
    opt.set_min_objective(f, &ctx);
  double value = 0;
  try {
    r.status = status_name(opt.optimize(x, value));
    r.usable = true;
  } catch (const nlopt::roundoff_limited&) {
    r.status = "roundoff_limited";  // converged as far as floating point allows
    r.usable = true;
  } catch (const nlopt::forced_stop&) {
    r.status = "forced_stop";
  } catch (const std::exception& e) {
    // An objective's own error (a failed training) ends NLopt as a failure with its message.
    r.status = fmt::format("failure: {}", ctx.failure.empty() ? e.what() : ctx.failure);
  }
  r.best.index = -1;
  for (const auto& p : r.points)
    if (r.best.index < 0 ||
        (o.maximize ? p.objective > r.best.objective : p.objective < r.best.objective))
      r.best = p;
  if (!ctx.stop_message.empty()) r.status = "forced_stop";
  return r;
}

}  // namespace advat::lab

// Hyper-parameter search with NLopt: named numeric fields with bounds, optional log scale and
// integer rounding, one of six derivative-free algorithms, budgets in points and wall time.
// The objective is any function of a point; `advat tune` evaluates points by training.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "advat/error.h"

namespace advat::lab {

struct TuneField {
  std::string name;
  double min = 0, max = 1;
  double start = 0;      // where local algorithms begin
  bool log = false;      // searched in log10 space (min > 0)
  bool integer = false;  // the objective sees round(value)
};

struct TuneOptions {
  // LN_BOBYQA, LN_SBPLX, LN_COBYLA (local), GN_DIRECT_L, GN_CRS2_LM, GN_ISRES (global).
  std::string algorithm = "LN_BOBYQA";
  int max_points = 20;     // objective evaluations
  double max_seconds = 0;  // > 0: NLopt's wall-time budget
  uint64_t seed = 1;       // nlopt::srand, for the algorithms that draw random points
  bool maximize = true;
  double xtol_rel = 1e-4;  // relative change of the point that counts as converged
};

struct TunePoint {
  int index = 0;               // 0-based, in evaluation order
  std::vector<double> values;  // one per field, rounded where integer
  double objective = 0;
};

struct TuneResult {
  // How NLopt ended: "max_points", "max_time", "xtol", "ftol", "stopval", "success",
  // "roundoff_limited" (usable: the best point so far stands), "forced_stop" (a clean stop:
  // TuneStop, Ctrl-C) or "failure: <message>".
  std::string status;
  bool usable = false;            // best is a result (every status but forced_stop and failure)
  std::vector<TunePoint> points;  // every finished evaluation
  TunePoint best;                 // the best of points (index -1 when there is none)
};

// Thrown by an objective to stop the search cleanly; the points finished so far stay.
class TuneStop : public Error {
 public:
  using Error::Error;
};

const std::vector<std::string>& tune_algorithms();
// Throws advat::Error "field NAME: ..." when min >= max, a log field's min <= 0 or start is
// outside [min, max].
void check_tune_field(const TuneField& f);

// Runs the search. `objective` gets each point (fields in order) and returns its value; it
// may throw TuneStop. `on_point` is called after every evaluation (to flush a CSV row).
// Throws advat::Error on bad fields or options.
TuneResult tune(const std::vector<TuneField>& fields, const TuneOptions& o,
                const std::function<double(const TunePoint&)>& objective,
                const std::function<void(const TunePoint&)>& on_point = {});

}  // namespace advat::lab

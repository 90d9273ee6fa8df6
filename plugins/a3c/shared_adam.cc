#include "a3c/shared_adam.h"

#include <algorithm>

#include <Eigen/Core>
#include <cmath>

namespace advat::a3c {

void SharedParams::adam_update(const float* g, const AdamConfig& c) {
  const int64_t t = step.fetch_add(1, std::memory_order_relaxed) + 1;
  const double bc1 = 1.0 - std::pow(c.beta1, double(t));
  const double bc2 = 1.0 - std::pow(c.beta2, double(t));
  const float step_size = float(c.lr * std::sqrt(bc2) / bc1);
  const float b1 = float(c.beta1), b2 = float(c.beta2), eps = float(c.eps);
  const float ob1 = 1.f - b1, ob2 = 1.f - b2;
  using Arr = Eigen::Map<Eigen::ArrayXf>;
  const Eigen::Index n = Eigen::Index(params.size());
  Arr p(params.data(), n), mm(m.data(), n), vv(v.data(), n), vx(vmax.data(), n);
  Eigen::Map<const Eigen::ArrayXf> gg(g, n);
  // One pass per moment, vectorised by Eigen; the reference's (PyTorch 0.4) Adam form:
  // denominator sqrt(v) + eps, bias corrections folded into the step size.
  mm = b1 * mm + ob1 * gg;
  vv = b2 * vv + ob2 * gg.square();
  if (c.amsgrad) {
    vx = vx.max(vv);
    p -= step_size * mm / (vx.sqrt() + eps);
  } else {
    p -= step_size * mm / (vv.sqrt() + eps);
  }
}

}  // namespace advat::a3c

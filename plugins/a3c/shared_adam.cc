#include "a3c/shared_adam.h"

#include <algorithm>
#include <cmath>

namespace advat::a3c {

void SharedParams::copy_params(float* dst) const {
  std::copy(params.begin(), params.end(), dst);
}

void SharedParams::copy_state(FloatVec& params_out, FloatVec& m_out, FloatVec& v_out,
                              FloatVec& vmax_out) const {
  params_out = params, m_out = m, v_out = v, vmax_out = vmax;
}

void SharedParams::adam_update(float* g, const AdamConfig& c, float scale) {
  const int64_t t = step.fetch_add(1, std::memory_order_relaxed) + 1;
  const double bc1 = 1.0 - std::pow(c.beta1, double(t));
  const double bc2 = 1.0 - std::pow(c.beta2, double(t));
  const float step_size = float(c.lr * std::sqrt(bc2) / bc1);
  const float b1 = float(c.beta1), b2 = float(c.beta2), eps = float(c.eps);
  const float ob1 = 1.f - b1, ob2 = 1.f - b2;
  // One fused pass (the update is memory-bound: each array is read and written once, and
  // the gradient's clipping and its zeroing for the next rollout ride along, so they cost
  // no passes of their own); -O3 with -fno-math-errno vectorises it. The reference's
  // (PyTorch 0.4) Adam form: denominator sqrt(v) + eps, bias corrections folded into the
  // step size. scale = 1 leaves g's bits as they are.
  float* __restrict gg = g;
  float* __restrict p = params.data();
  float* __restrict mm = m.data();
  float* __restrict vv = v.data();
  float* __restrict vx = vmax.data();
  const size_t n = params.size();
  if (c.amsgrad) {
    for (size_t i = 0; i < n; ++i) {
      const float gi = gg[i] * scale;
      gg[i] = 0.f;
      const float mi = b1 * mm[i] + ob1 * gi;
      const float vi = b2 * vv[i] + ob2 * gi * gi;
      const float xi = std::max(vx[i], vi);
      mm[i] = mi, vv[i] = vi, vx[i] = xi;
      p[i] -= step_size * mi / (std::sqrt(xi) + eps);
    }
  } else {
    for (size_t i = 0; i < n; ++i) {
      const float gi = gg[i] * scale;
      gg[i] = 0.f;
      const float mi = b1 * mm[i] + ob1 * gi;
      const float vi = b2 * vv[i] + ob2 * gi * gi;
      mm[i] = mi, vv[i] = vi;
      p[i] -= step_size * mi / (std::sqrt(vi) + eps);
    }
  }
}

}  // namespace advat::a3c

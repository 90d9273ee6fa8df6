// Adam over one flat parameter block shared by every A3C worker (the paper's "shared Adam").
// Workers apply their gradients without a global lock (Hogwild, as the PyTorch reference):
// concurrent updates of the same float may interleave, which A3C tolerates by design.
#pragma once

#include <Eigen/Core>
#include <atomic>
#include <cstdint>
#include <vector>

namespace advat::a3c {

// Weights, gradients and moments: aligned for Eigen (see nn::AlignedVec).
using FloatVec = std::vector<float, Eigen::aligned_allocator<float>>;

struct AdamConfig {
  double lr = 1e-3, beta1 = 0.9, beta2 = 0.999, eps = 1e-3;
  bool amsgrad = true;
};

// The shared state of one learning agent: weights and Adam moments, each one contiguous block.
class SharedParams {
 public:
  explicit SharedParams(size_t n) : params(n, 0.f), m(n, 0.f), v(n, 0.f), vmax(n, 0.f) {}
  FloatVec params, m, v, vmax;
  std::atomic<int64_t> step{0};  // Adam's t, shared like the reference's state['step']

  // One Adam step with gradient scale * g (g of size params.size()), in place on the shared
  // block; g is left zero, ready for the next rollout's gradient to accumulate into.
  void adam_update(float* g, const AdamConfig& c, float scale = 1.f);

  // Hogwild reads, which may overlap other workers' adam_update (a torn copy is part of the
  // algorithm): the weights into dst (params.size() floats), or weights and moments at once
  // (for a checkpoint). Every such read goes through these two, so that the TSan build's
  // suppressions (.ci/tsan.supp) can name the race's reading side as well as its writing one.
  void copy_params(float* dst) const;
  void copy_state(FloatVec& params_out, FloatVec& m_out, FloatVec& v_out,
                  FloatVec& vmax_out) const;
};

}  // namespace advat::a3c

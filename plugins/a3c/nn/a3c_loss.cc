#include "a3c/nn/a3c_loss.h"

#include <cmath>
#include <stdexcept>

#include "a3c/nn/layers.h"

namespace advat::a3c::nn {

template <typename S>
A3cLossTerms a3c_loss(const A3cLossConfig& cfg, int T, int num_actions, const S* logits,
                      const int* actions, const S* values, const S* rewards, S bootstrap,
                      const S* trp, const S* trp_target, S* d_logits, S* d_values, S* d_trp) {
  if (num_actions < 1 || num_actions > kMaxActions) {
    throw std::invalid_argument("a3c_loss: num_actions out of range");
  }
  A3cLossTerms out;
  const double ew = cfg.entropy_weight, vw = cfg.value_weight;
  double ret = bootstrap, gae = 0, next_value = bootstrap;
  S logp[kMaxActions], dent[kMaxActions];
  for (int t = T - 1; t >= 0; --t) {
    const S* z = logits + size_t(t) * num_actions;
    S* dz = d_logits + size_t(t) * num_actions;
    const int a = actions[t];
    if (a < 0 || a >= num_actions) throw std::invalid_argument("a3c_loss: action out of range");
    ret = cfg.gamma * ret + double(rewards[t]);
    const double adv = ret - double(values[t]);
    out.value_loss += 0.5 * adv * adv;
    d_values[t] = S(vw * -adv);
    const double delta = double(rewards[t]) + cfg.gamma * next_value - double(values[t]);
    next_value = values[t];
    gae = gae * cfg.gamma * cfg.tau + delta;
    log_softmax(z, num_actions, logp);
    const double h = softmax_entropy(z, num_actions, dent);
    out.entropy += h;
    out.policy_loss -= double(logp[a]) * gae + ew * h;
    // d(-log pi(a))/dz = p - onehot(a), scaled by gae; minus ew * dH/dz.
    for (int j = 0; j < num_actions; ++j) {
      const double p = std::exp(double(logp[j]));
      dz[j] = S(gae * (p - (j == a ? 1.0 : 0.0)) - ew * double(dent[j]));
    }
    if (trp != nullptr) {
      const double diff = double(trp[t]) - double(trp_target[t]);
      out.trp_loss += std::abs(diff);
      d_trp[t] = S(cfg.trp_weight * (diff > 0 ? 1.0 : diff < 0 ? -1.0 : 0.0));
    }
  }
  out.total = out.policy_loss + vw * out.value_loss + cfg.trp_weight * out.trp_loss;
  return out;
}

template A3cLossTerms a3c_loss<float>(const A3cLossConfig&, int, int, const float*, const int*,
                                      const float*, const float*, float, const float*, const float*,
                                      float*, float*, float*);
template A3cLossTerms a3c_loss<double>(const A3cLossConfig&, int, int, const double*, const int*,
                                       const double*, const double*, double, const double*,
                                       const double*, double*, double*, double*);

}  // namespace advat::a3c::nn

// The A3C loss of one rollout from the network's outputs only (paper 4.3 and its PyTorch
// reference): n-step returns for the critic, GAE for the actor, an entropy bonus, and the
// target's L1 tracker-reward-predictor loss. Gives the loss terms and dL/d(outputs) to feed
// Network::backward.
#pragma once

namespace advat::a3c::nn {

struct A3cLossConfig {
  double gamma = 0.9;
  double tau = 1.0;  // GAE lambda
  double entropy_weight = 0.01;
  double value_weight = 0.5;  // total = policy + value_weight * sum 0.5 * adv^2
  double trp_weight = 1.0;
};

struct A3cLossTerms {
  double policy_loss = 0;  // -sum_t (log pi(a_t) * gae_t + entropy_weight * H_t)
  double value_loss = 0;   // sum_t 0.5 * (R_t - V_t)^2
  double entropy = 0;      // sum_t H_t
  double trp_loss = 0;     // sum_t |trp_t - trp_target_t|
  double total = 0;        // policy + value_weight * value + trp_weight * trp
};

// One rollout of T steps: logits num_actions x T column-major, actions, values, rewards T;
// bootstrap = V(s_T) or 0 at a terminal state. trp and trp_target may be null (no TRP
// head). As in PyTorch, GAE uses the values as constants, so d_values is the critic loss
// gradient only. Writes d_logits (num_actions x T), d_values (T) and, if trp is given,
// d_trp (T); at trp == target the L1 subgradient is 0.
template <typename S>
A3cLossTerms a3c_loss(const A3cLossConfig& cfg, int T, int num_actions, const S* logits,
                      const int* actions, const S* values, const S* rewards, S bootstrap,
                      const S* trp, const S* trp_target, S* d_logits, S* d_values, S* d_trp);

}  // namespace advat::a3c::nn

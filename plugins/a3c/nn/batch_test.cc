// The batched path of the networks (Network::step_batch, backward over T x B): batch 1 gives
// the bits of the one-episode path A3C uses, B episodes side by side give what each alone
// gives (episode starts cut BPTT), and the gradients match finite differences.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "a3c/nn/layers.h"
#include "a3c/nn/network.h"
#include "a3c/nn/spec.h"

namespace advat::a3c::nn {
namespace {

NetSpec spec_file(const std::string& name) {
  return NetSpec::load_file("plugins/a3c/nn/specs/" + name);
}

const NetIo kIo2d{{1, 13, 13}, 4, 4};

double rel_err(double a, double b) {
  return std::abs(a - b) / std::max({std::abs(a), std::abs(b), 1e-3});
}

// T steps of B episodes with random inputs and a loss over every head: sum over columns of
// c * -log pi(a) - 0.01 H + beta V + gamma trp; episode `cut` restarts at step `cut_at`.
struct BatchCase {
  BatchCase(const Network<double>& net, int steps, int batch, uint64_t seed)
      : io(net.io()), T(steps), B(batch), aware(net.tracker_aware()) {
    Rng rng(seed);
    params.resize(net.num_params());
    net.init_params(params.data(), rng);
    for (const ParamBlock& b : net.layout().blocks()) {
      if (!b.is_bias()) continue;
      for (size_t i = 0; i < b.size; ++i) params[b.offset + i] = rng.uniform(-0.3, 0.3);
    }
    const size_t obs = io.observation.size(), cols = size_t(T) * B;
    for (size_t i = 0; i < obs * cols; ++i) own.push_back(rng.uniform(0, 4));
    if (aware)
      for (size_t i = 0; i < obs * cols; ++i) tracker.push_back(rng.uniform(0, 4));
    for (size_t i = 0; i < cols; ++i) {
      actions.push_back(int(rng.uniform_int(uint64_t(io.num_actions))));
      tracker_actions.push_back(aware ? int32_t(rng.uniform_int(uint64_t(io.tracker_num_actions)))
                                      : 0);
      c.push_back(rng.uniform(-1, 1));
      beta.push_back(rng.uniform(-1, 1));
      gamma.push_back(rng.uniform(-1, 1));
      starts.push_back(0);
    }
    if (B > 1 && T > 2) starts[size_t(T / 2) * B + 1] = 1;  // episode 1 restarts mid-rollout
  }

  // The loss of the batched rollout; with grads set, also backward into grads.
  template <typename S>
  S run(const Network<S>& net, const std::vector<S>& p, Rollout<S>& ro, S* grads) const {
    BatchState<S> st = net.make_batch_state(B);
    ro.clear();
    const size_t obs = io.observation.size();
    const int A = io.num_actions;
    std::vector<S> o(own.begin(), own.end()), tr(tracker.begin(), tracker.end());
    S loss = 0;
    for (int t = 0; t < T; ++t) {
      const size_t col = size_t(t) * B;
      BatchInput<S> in{o.data() + col * obs, aware ? tr.data() + col * obs : nullptr,
                       aware ? tracker_actions.data() + col : nullptr, starts.data() + col};
      const BatchOutput<S> out = net.step_batch(p.data(), in, st, ro);
      for (int j = 0; j < B; ++j)
        loss += column_loss(out.logits + size_t(j) * A, out.values[j], out.trp ? out.trp[j] : S(0),
                            col + j, ro);
    }
    if (grads != nullptr)
      net.backward(p.data(), ro, ro.d_logits(), ro.d_values(), ro.d_trp(), grads);
    return loss;
  }

  // Column k's loss term; writes its output gradients into ro's scratch.
  template <typename S>
  S column_loss(const S* logits, S value, S trp, size_t k, Rollout<S>& ro) const {
    const int A = io.num_actions;
    S lp[kMaxActions], dh[kMaxActions];
    log_softmax(logits, A, lp);
    const S h = softmax_entropy(logits, A, dh);
    for (int a = 0; a < A; ++a)
      ro.d_logits()[k * A + a] = S(c[k]) * (std::exp(lp[a]) - S(a == actions[k])) - S(0.01) * dh[a];
    ro.d_values()[k] = S(beta[k]);
    ro.d_trp()[k] = S(gamma[k]);
    return -S(c[k]) * lp[actions[k]] - S(0.01) * h + S(beta[k]) * value + S(gamma[k]) * trp;
  }

  NetIo io;
  int T, B;
  bool aware;
  std::vector<double> params, own, tracker, c, beta, gamma;
  std::vector<int> actions;
  std::vector<int32_t> tracker_actions;
  std::vector<uint8_t> starts;
};

TEST(NnBatch, BatchOneGivesTheBitsOfTheOneEpisodePath) {
  for (const char* name : {"tracker_2d.yaml", "target_2d.yaml"}) {
    Network<float> net(spec_file(name), kIo2d);
    BatchCase cs(Network<double>(spec_file(name), kIo2d), 8, 1, 3);
    const std::vector<float> p(cs.params.begin(), cs.params.end());
    const std::vector<float> own(cs.own.begin(), cs.own.end());
    const std::vector<float> trk(cs.tracker.begin(), cs.tracker.end());
    const int obs = kIo2d.observation.size(), A = kIo2d.num_actions;
    Rollout<float> one = net.make_rollout(8), batched = net.make_rollout(8, 1);
    LstmState<float> s1 = net.make_state();
    BatchState<float> s2 = net.make_batch_state(1);
    for (int t = 0; t < 8; ++t) {
      StepInput<float> in{own.data() + t * obs,
                          net.tracker_aware() ? trk.data() + t * obs : nullptr,
                          cs.tracker_actions[t]};
      BatchInput<float> bin{in.observation, in.tracker_observation,
                            net.tracker_aware() ? cs.tracker_actions.data() + t : nullptr};
      const StepOutput<float> a = net.step(p.data(), in, s1, one);
      const BatchOutput<float> b = net.step_batch(p.data(), bin, s2, batched);
      EXPECT_EQ(std::vector<float>(a.logits, a.logits + A),
                std::vector<float>(b.logits, b.logits + A));
      EXPECT_EQ(a.value, b.values[0]);
      if (net.has_trp()) EXPECT_EQ(a.trp, b.trp[0]);
    }
    EXPECT_TRUE(s1.h == s2.h.col(0) && s1.c == s2.c.col(0)) << name;
    for (Rollout<float>* ro : {&one, &batched}) {
      for (int k = 0; k < 8 * A; ++k)
        ro->d_logits()[k] = float(cs.c[k % 8]) * (k % A == 1 ? 1 : -0.5f);
      for (int t = 0; t < 8; ++t) ro->d_values()[t] = ro->d_trp()[t] = float(cs.beta[t]);
    }
    AlignedVec<float> g1(net.num_params(), 0.0f), g2(net.num_params(), 0.0f);
    net.backward(p.data(), one, one.d_logits(), one.d_values(), one.d_trp(), g1.data());
    net.backward(p.data(), batched, batched.d_logits(), batched.d_values(), batched.d_trp(),
                 g2.data());
    EXPECT_TRUE(g1 == g2) << name << ": batch 1 gradients differ in their bits";
  }
}

// Episode j of a batched rollout, run alone at batch 1 (split at its restart): the outputs
// and the summed gradients of all those pieces must be the batched ones (up to rounding:
// GEMMs sum in another order than GEMVs).
void check_batch_equals_episodes_alone(const char* name) {
  Network<double> net(spec_file(name), kIo2d);
  const int T = 6, B = 3, A = kIo2d.num_actions;
  const size_t obs = kIo2d.observation.size();
  BatchCase cs(net, T, B, 17);
  Rollout<double> ro = net.make_rollout(T, B);
  std::vector<double> batched(net.num_params(), 0.0);
  cs.run(net, cs.params, ro, batched.data());
  const std::vector<double> logits(ro.logits(), ro.logits() + size_t(A) * T * B);

  std::vector<double> alone(net.num_params(), 0.0);
  Rollout<double> one = net.make_rollout(T);
  for (int j = 0; j < B; ++j) {
    int t0 = 0;
    while (t0 < T) {
      int t1 = t0 + 1;
      while (t1 < T && !cs.starts[size_t(t1) * B + j]) ++t1;
      one.clear();
      LstmState<double> st = net.make_state();
      for (int t = t0; t < t1; ++t) {
        const size_t k = size_t(t) * B + j;
        StepInput<double> in{cs.own.data() + k * obs,
                             cs.aware ? cs.tracker.data() + k * obs : nullptr,
                             cs.tracker_actions[k]};
        const StepOutput<double> out = net.step(cs.params.data(), in, st, one);
        for (int a = 0; a < A; ++a) EXPECT_NEAR(out.logits[a], logits[k * A + a], 1e-12);
        // The same column loss, written at slot t - t0 of the lone rollout.
        const int s = t - t0;
        double lp[kMaxActions], dh[kMaxActions];
        log_softmax(out.logits, A, lp);
        softmax_entropy(out.logits, A, dh);
        for (int a = 0; a < A; ++a)
          one.d_logits()[s * A + a] =
              cs.c[k] * (std::exp(lp[a]) - (a == cs.actions[k])) - 0.01 * dh[a];
        one.d_values()[s] = cs.beta[k];
        one.d_trp()[s] = cs.gamma[k];
      }
      net.backward(cs.params.data(), one, one.d_logits(), one.d_values(), one.d_trp(),
                   alone.data());
      t0 = t1;
    }
  }
  double worst = 0;
  for (size_t i = 0; i < alone.size(); ++i) worst = std::max(worst, rel_err(batched[i], alone[i]));
  EXPECT_LT(worst, 1e-9) << name;
}

TEST(NnBatch, EpisodesSideBySideGiveWhatEachAloneGives) {
  check_batch_equals_episodes_alone("tracker_2d.yaml");
  check_batch_equals_episodes_alone("target_2d.yaml");
}

// Whole-network gradients at batch 3 against central differences, coordinates and one
// random direction per parameter block, one-sided stencils at a ReLU kink.
void check_batched_gradients(const char* name, int per_block) {
  constexpr double kStep = 1e-5, kTol = 1e-6;
  Network<double> net(spec_file(name), kIo2d);
  BatchCase cs(net, 5, 3, 29);
  Rollout<double> ro = net.make_rollout(5, 3);
  std::vector<double> grads(net.num_params(), 0.0);
  cs.run(net, cs.params, ro, grads.data());
  std::vector<double>& p = cs.params;
  auto loss = [&] { return cs.run(net, p, ro, static_cast<double*>(nullptr)); };
  auto check = [&](double analytic, const std::function<double(double)>& f) {
    const double fp = f(kStep), fm = f(-kStep);
    double e = rel_err(analytic, (fp - fm) / (2 * kStep));
    if (e < kTol) return e;
    const double f0 = f(0), fp2 = f(2 * kStep), fm2 = f(-2 * kStep);
    return std::min(rel_err(analytic, (-3 * f0 + 4 * fp - fp2) / (2 * kStep)),
                    rel_err(analytic, (3 * f0 - 4 * fm + fm2) / (2 * kStep)));
  };
  Rng rng(5);
  for (const ParamBlock& b : net.layout().blocks()) {
    for (int n = 0; n < per_block; ++n) {
      const size_t i = b.offset + rng.uniform_int(uint64_t(b.size));
      const double keep = p[i];
      const double e = check(grads[i], [&](double s) {
        p[i] = keep + s;
        const double l = loss();
        p[i] = keep;
        return l;
      });
      EXPECT_LT(e, kTol) << name << " " << b.name << " [" << i - b.offset << "]";
    }
    std::vector<double> dir(b.size);
    double norm = 0, analytic = 0;
    for (double& d : dir) norm += (d = rng.uniform(-1, 1)) * d;
    for (size_t k = 0; k < b.size; ++k)
      analytic += (dir[k] /= std::sqrt(norm)) * grads[b.offset + k];
    const std::vector<double> keep(p.begin() + b.offset, p.begin() + b.offset + b.size);
    const double e = check(analytic, [&](double s) {
      for (size_t k = 0; k < b.size; ++k) p[b.offset + k] = keep[k] + s * dir[k];
      const double l = loss();
      std::copy(keep.begin(), keep.end(), p.begin() + b.offset);
      return l;
    });
    EXPECT_LT(e, kTol) << name << " " << b.name << " along a random direction";
  }
}

TEST(NnBatch, TrackerGradientsAtBatch3) { check_batched_gradients("tracker_2d.yaml", 8); }

TEST(NnBatch, TrackerAwareTargetWithTrpGradientsAtBatch3) {
  check_batched_gradients("target_2d.yaml", 8);
}

TEST(NnBatch, LstmBpttStopsAtEpisodeStarts) {
  // The LSTM cell alone at n = 2: where episode 1 restarts at step 2, no gradient reaches
  // its steps 0-1 from the loss at steps 2-3; episode 0 is unaffected.
  const int I = 3, H = 4, T = 4, n = 2;
  LstmCell<double> lstm(I, H);
  ParamLayout layout;
  lstm.declare(layout, "lstm");
  Rng rng(8);
  std::vector<double> p(layout.size());
  layout.init(p.data(), rng);
  const size_t cols = size_t(T) * n;
  std::vector<double> xh((I + H) * cols), cs(H * (cols + n), 0.0), gates(4 * H * cols),
      tc(H * cols), h(H * cols), dh(H * cols, 0.0), dz(4 * H * cols + 2 * H * n), dx(I * cols);
  for (double& v : xh) v = rng.uniform(-1, 1);
  for (size_t t = 0; t < T; ++t)
    lstm.forward(p.data(), xh.data() + t * n * (I + H), cs.data() + t * n * H,
                 gates.data() + t * n * 4 * H, cs.data() + (t + 1) * n * H, tc.data() + t * n * H,
                 h.data() + t * n * H, n);
  for (size_t k = 2 * n; k < cols; ++k)
    for (int i = 0; i < H; ++i) dh[k * H + i] = 1.0;  // loss on steps 2 and 3 only
  std::vector<uint8_t> starts(cols, 0);
  starts[2 * n + 1] = 1;
  std::vector<double> grads(layout.size(), 0.0);
  lstm.backward(p.data(), T, xh.data(), cs.data(), gates.data(), tc.data(), dh.data(), dz.data(),
                dx.data(), grads.data(), n, starts.data());
  auto dx_norm = [&](int t, int j) {
    double s = 0;
    for (int i = 0; i < I; ++i) s += std::abs(dx[(size_t(t) * n + j) * I + i]);
    return s;
  };
  EXPECT_EQ(dx_norm(0, 1), 0.0);
  EXPECT_EQ(dx_norm(1, 1), 0.0);
  EXPECT_GT(dx_norm(1, 0), 0.0);  // episode 0 carries its gradient back
  EXPECT_GT(dx_norm(2, 1), 0.0);
}

TEST(NnBatch, InferBatchAgreesWithStepBatch) {
  Network<double> net(spec_file("target_2d.yaml"), kIo2d);
  BatchCase cs(net, 3, 4, 41);
  Rollout<double> ro = net.make_rollout(3, 4), scratch = net.make_rollout(1, 4);
  BatchState<double> a = net.make_batch_state(4), b = net.make_batch_state(4);
  const size_t obs = kIo2d.observation.size();
  for (int t = 0; t < 3; ++t) {
    const size_t col = size_t(t) * 4;
    BatchInput<double> in{cs.own.data() + col * obs, cs.tracker.data() + col * obs,
                          cs.tracker_actions.data() + col, nullptr};
    const BatchOutput<double> x = net.step_batch(cs.params.data(), in, a, ro);
    const BatchOutput<double> y = net.infer_batch(cs.params.data(), in, b, scratch);
    for (int k = 0; k < 4 * 4; ++k) EXPECT_EQ(x.logits[k], y.logits[k]);
    for (int j = 0; j < 4; ++j) EXPECT_EQ(x.trp[j], y.trp[j]);
  }
  EXPECT_EQ(a.h, b.h);
  ro.clear();
  BatchState<double> wrong = net.make_batch_state(2);
  BatchInput<double> in{cs.own.data(), cs.tracker.data(), cs.tracker_actions.data(), nullptr};
  EXPECT_THROW(net.step_batch(cs.params.data(), in, wrong, ro), std::invalid_argument);
}

// A sub-batch of 3 episodes through a scratch made for 5 gives the bits of infer_batch at
// batch 3, with the state kept by the caller; then the same scratch at 1 and at its full 5.
TEST(NnBatch, InferSubBatchGivesInferBatchOfThatSize) {
  Network<double> net(spec_file("target_2d.yaml"), kIo2d);
  BatchCase cs(net, 3, 5, 43);
  Rollout<double> wide = net.make_rollout(1, 5);
  const size_t obs = kIo2d.observation.size();
  for (int k : {3, 1, 5}) {
    Rollout<double> exact = net.make_rollout(1, k);
    BatchState<double> a = net.make_batch_state(k), b = net.make_batch_state(k);
    for (int t = 0; t < 3; ++t) {
      const size_t col = size_t(t) * 5;
      BatchInput<double> in{cs.own.data() + col * obs, cs.tracker.data() + col * obs,
                            cs.tracker_actions.data() + col, nullptr};
      const BatchOutput<double> x = net.infer_batch(cs.params.data(), in, a, exact);
      const BatchOutput<double> y =
          net.infer_sub_batch(cs.params.data(), in, k, b.h.data(), b.c.data(), wide);
      for (int i = 0; i < 4 * k; ++i) EXPECT_EQ(x.logits[i], y.logits[i]) << k << " " << t;
      for (int j = 0; j < k; ++j) EXPECT_EQ(x.values[j], y.values[j]) << k << " " << t;
      for (int j = 0; j < k; ++j) EXPECT_EQ(x.trp[j], y.trp[j]) << k << " " << t;
    }
    EXPECT_EQ(a.h, b.h) << k;
    EXPECT_EQ(a.c, b.c) << k;
    EXPECT_GT(a.h.norm(), 0.0) << k;
  }
  EXPECT_EQ(wide.batch(), 5) << "the scratch keeps its batch";
  BatchState<double> six = net.make_batch_state(6);
  BatchInput<double> in{cs.own.data(), cs.tracker.data(), cs.tracker_actions.data(), nullptr};
  EXPECT_THROW(net.infer_sub_batch(cs.params.data(), in, 6, six.h.data(), six.c.data(), wide),
               std::invalid_argument);
}

}  // namespace
}  // namespace advat::a3c::nn

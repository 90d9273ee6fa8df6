// Cost of the A3C networks at batch 1, float32: acting (one forward) and learning
// (a 20-step rollout forward + A3C loss + BPTT backward, reported per env step).
// Run from the source root: build-dir/bench/nn_bench
#include <benchmark/benchmark.h>

#include <algorithm>
#include <string>
#include <vector>

#include "a3c/nn/a3c_loss.h"
#include "a3c/nn/network.h"

namespace advat::a3c::nn {
namespace {

constexpr int kRollout = 20;

struct Setup {
  Setup(const std::string& spec, NetIo io) : net(NetSpec::load_file(spec), io) {
    Rng rng(1);
    params.resize(net.num_params());
    grads.assign(net.num_params(), 0.0f);
    net.init_params(params.data(), rng);
    const int obs = io.observation.size();
    const bool grid = io.observation.h == 13;
    for (int i = 0; i < obs * kRollout * 2; ++i) {
      // Grid cells hold the codes 0, 1, 2, 4; the 3D image is grey in [-1, 1].
      observations.push_back(grid ? float(int(rng.uniform_int(uint64_t(5))) & 6)
                                  : float(rng.uniform(-1, 1)));
    }
    for (int t = 0; t < kRollout; ++t) {
      actions.push_back(int(rng.uniform_int(uint64_t(io.num_actions))));
      rewards.push_back(float(rng.uniform(-1, 1)));
    }
  }
  StepInput<float> input(int t) const {
    const int obs = net.io().observation.size();
    StepInput<float> in{observations.data() + 2 * t * obs, nullptr, -1};
    if (net.tracker_aware()) {
      in.tracker_observation = observations.data() + (2 * t + 1) * obs;
      in.tracker_action = t % net.io().tracker_num_actions;
    }
    return in;
  }
  Network<float> net;
  std::vector<float> params, grads, observations, rewards;
  std::vector<int> actions;
};

Setup make(int which) {
  switch (which) {
    case 0:
      return Setup("plugins/a3c/nn/specs/tracker_2d.yaml", {{1, 13, 13}, 4});
    case 1:
      return Setup("plugins/a3c/nn/specs/target_2d.yaml", {{1, 13, 13}, 4, 4});
    case 2:
      return Setup("plugins/a3c/nn/specs/tracker_2d_nofc.yaml", {{1, 13, 13}, 4});
    default:
      return Setup("plugins/a3c/nn/specs/tracker_3d.yaml", {{1, 80, 80}, 7});
  }
}

const char* kNames[] = {"tracker_2d", "target_2d", "tracker_2d_nofc", "tracker_3d"};

void BM_Act(benchmark::State& state) {
  Setup s = make(int(state.range(0)));
  state.SetLabel(kNames[state.range(0)]);
  Rollout<float> scratch = s.net.make_rollout(1);
  LstmState<float> st = s.net.make_state();
  int t = 0;
  for (auto _ : state) {
    StepOutput<float> out = s.net.infer(s.params.data(), s.input(t), st, scratch);
    benchmark::DoNotOptimize(out.value);
    t = (t + 1) % kRollout;
  }
}

void BM_Learn(benchmark::State& state) {
  Setup s = make(int(state.range(0)));
  state.SetLabel(kNames[state.range(0)]);
  Rollout<float> ro = s.net.make_rollout(kRollout);
  LstmState<float> st = s.net.make_state();
  A3cLossConfig cfg;
  std::vector<float> trp_target(kRollout, 0.5f);
  for (auto _ : state) {
    ro.clear();
    for (int t = 0; t < kRollout; ++t) s.net.step(s.params.data(), s.input(t), st, ro);
    const A3cLossTerms terms =
        a3c_loss<float>(cfg, kRollout, s.net.num_actions(), ro.logits(), s.actions.data(),
                        ro.values(), s.rewards.data(), 0.0f, s.net.has_trp() ? ro.trp() : nullptr,
                        trp_target.data(), ro.d_logits(), ro.d_values(), ro.d_trp());
    std::fill(s.grads.begin(), s.grads.end(), 0.0f);
    s.net.backward(s.params.data(), ro, ro.d_logits(), ro.d_values(), ro.d_trp(), s.grads.data());
    benchmark::DoNotOptimize(terms.total);
    benchmark::DoNotOptimize(s.grads.data());
  }
  // Time per env step: each iteration is one rollout of kRollout steps.
  state.counters["per_step"] = benchmark::Counter(
      kRollout, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

BENCHMARK(BM_Act)->DenseRange(0, 3)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Learn)->DenseRange(0, 3)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace advat::a3c::nn

BENCHMARK_MAIN();

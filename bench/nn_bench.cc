// Cost of the actor-critic networks, float32. Run from the source root:
//   build-dir/bench/nn_bench              Google Benchmark: acting (one forward) and learning
//                                         (a 20-step rollout forward + A3C loss + BPTT
//                                         backward, also reported per env step), every net
//   build-dir/bench/nn_bench --layers [NET...] [--rounds=N] [--min_time=SECONDS]
//                                         per layer, forward (one acting step) and backward
//                                         (over the rollout): FLOPs, CPU time, GFLOPS, and a
//                                         plain Eigen GEMM of the same shapes timed in the
//                                         same run; medians over N rounds (default 3)
//   build-dir/bench/nn_bench --layers --batch=B [NET...]
//                                         the same for B episodes per step (step_batch and
//                                         backward over 20 x B columns, as a batched learner
//                                         runs them; output gradients fixed, no loss)
// Times are thread CPU time, so that other processes on a shared machine slow both sides
// of a comparison alike instead of inflating one of them.
#include <benchmark/benchmark.h>
#include <fmt/format.h>
#include <time.h>

#include <algorithm>
#include <cstring>
#include <map>
#include <string>
#include <tuple>
#include <vector>

#include "a3c/nn/a3c_loss.h"
#include "a3c/nn/network.h"

namespace advat::a3c::nn {
namespace {

constexpr int kRollout = 20;

struct NetCase {
  const char* name;
  const char* spec;
  NetIo io;
};
const NetCase kNets[] = {
    {"tracker_2d", "plugins/a3c/nn/specs/tracker_2d.yaml", {{1, 13, 13}, 4}},
    {"target_2d", "plugins/a3c/nn/specs/target_2d.yaml", {{1, 13, 13}, 4, 4}},
    {"tracker_2d_nofc", "plugins/a3c/nn/specs/tracker_2d_nofc.yaml", {{1, 13, 13}, 4}},
    {"tracker_3d", "plugins/a3c/nn/specs/tracker_3d.yaml", {{1, 80, 80}, 7}},
    {"target_3d", "plugins/a3c/nn/specs/target_3d.yaml", {{1, 80, 80}, 7, 7}},
};
constexpr int kNumNets = int(std::size(kNets));

struct Setup {
  explicit Setup(const NetCase& c, int episodes = 1)
      : net(NetSpec::load_file(c.spec), c.io), batch(episodes) {
    Rng rng(1);
    params.resize(net.num_params());
    grads.assign(net.num_params(), 0.0f);
    net.init_params(params.data(), rng);
    const int obs = c.io.observation.size();
    const bool grid = c.io.observation.h == 13;
    for (int i = 0; i < obs * kRollout * 2 * batch; ++i) {
      // Grid cells hold the codes 0, 1, 2, 4; the 3D image is grey in [-1, 1].
      observations.push_back(grid ? float(int(rng.uniform_int(uint64_t(5))) & 6)
                                  : float(rng.uniform(-1, 1)));
    }
    for (int t = 0; t < kRollout; ++t) {
      actions.push_back(int(rng.uniform_int(uint64_t(c.io.num_actions))));
      rewards.push_back(float(rng.uniform(-1, 1)));
    }
    for (int k = 0; k < kRollout * batch; ++k)
      tracker_actions.push_back(int32_t(k % std::max(1, c.io.tracker_num_actions)));
  }
  // Step t of the batch: B own observations, then B tracker observations.
  BatchInput<float> batch_input(int t) const {
    const size_t obs = net.io().observation.size(), base = size_t(2) * t * batch * obs;
    BatchInput<float> in{observations.data() + base, nullptr, nullptr, nullptr};
    if (net.tracker_aware()) {
      in.tracker_observation = observations.data() + base + batch * obs;
      in.tracker_action = tracker_actions.data() + size_t(t) * batch;
    }
    return in;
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
  // One learning step as the A3C worker runs it: the rollout's forward steps, the loss,
  // backward into zeroed gradients.
  float learn(Rollout<float>& ro, LstmState<float>& st) {
    if (batch > 1) return learn_batch(ro);
    ro.clear();
    for (int t = 0; t < kRollout; ++t) net.step(params.data(), input(t), st, ro);
    const A3cLossTerms terms =
        a3c_loss<float>(cfg, kRollout, net.num_actions(), ro.logits(), actions.data(), ro.values(),
                        rewards.data(), 0.0f, net.has_trp() ? ro.trp() : nullptr, trp_target.data(),
                        ro.d_logits(), ro.d_values(), ro.d_trp());
    std::fill(grads.begin(), grads.end(), 0.0f);
    net.backward(params.data(), ro, ro.d_logits(), ro.d_values(), ro.d_trp(), grads.data());
    return terms.total;
  }
  // B episodes: the forward steps and backward over T x B columns into zeroed gradients.
  float learn_batch(Rollout<float>& ro) {
    ro.clear();
    BatchState<float> st = net.make_batch_state(batch);
    for (int t = 0; t < kRollout; ++t) net.step_batch(params.data(), batch_input(t), st, ro);
    const int cols = kRollout * batch, A = net.num_actions();
    for (int k = 0; k < cols * A; ++k) ro.d_logits()[k] = k % A == 0 ? 0.75f : -0.25f;
    std::fill(ro.d_values(), ro.d_values() + cols, 0.5f);
    std::fill(ro.d_trp(), ro.d_trp() + cols, 0.25f);
    std::fill(grads.begin(), grads.end(), 0.0f);
    net.backward(params.data(), ro, ro.d_logits(), ro.d_values(), ro.d_trp(), grads.data());
    return ro.values()[0];
  }
  Network<float> net;
  int batch = 1;
  std::vector<int32_t> tracker_actions;
  // Aligned as the learner's (FloatVec): the gradient's summation order, and so its hash,
  // depends on the buffer's alignment, not only on the network.
  AlignedVec<float> params, grads;
  std::vector<float> observations, rewards;
  std::vector<float> trp_target = std::vector<float>(kRollout, 0.5f);
  std::vector<int> actions;
  A3cLossConfig cfg;
};

void BM_Act(benchmark::State& state) {
  Setup s(kNets[state.range(0)]);
  state.SetLabel(kNets[state.range(0)].name);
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
  Setup s(kNets[state.range(0)]);
  state.SetLabel(kNets[state.range(0)].name);
  Rollout<float> ro = s.net.make_rollout(kRollout);
  LstmState<float> st = s.net.make_state();
  for (auto _ : state) {
    benchmark::DoNotOptimize(s.learn(ro, st));
    benchmark::DoNotOptimize(s.grads.data());
  }
  // Time per env step: each iteration is one rollout of kRollout steps.
  state.counters["per_step"] = benchmark::Counter(
      kRollout, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

BENCHMARK(BM_Act)->DenseRange(0, kNumNets - 1)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Learn)->DenseRange(0, kNumNets - 1)->Unit(benchmark::kMicrosecond);

// ---------------------------------------------------------------------------------------
// --layers: the per-layer table

double cpu_seconds() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

double flops(const std::vector<GemmShape>& g) {
  double f = 0;
  for (const GemmShape& s : g) f += 2.0 * double(s.m) * double(s.n) * double(s.k);
  return f;
}

// "32x800x28880 + 800x28880x32" (m x n x k); a run of equal shapes as "19*(256x1x1024)".
std::string shapes_text(const std::vector<GemmShape>& g) {
  std::string s;
  for (size_t i = 0; i < g.size();) {
    size_t j = i;
    while (j < g.size() && std::tie(g[j].m, g[j].n, g[j].k) == std::tie(g[i].m, g[i].n, g[i].k))
      ++j;
    const std::string one = fmt::format("{}x{}x{}", g[i].m, g[i].n, g[i].k);
    s += (s.empty() ? "" : " + ") + (j - i > 1 ? fmt::format("{}*({})", j - i, one) : one);
    i = j;
  }
  return s.empty() ? "-" : s;
}

// Plain Eigen products C = A B on random contiguous operands, one set per distinct shape.
class GemmTimer {
 public:
  // CPU seconds for one pass over the shapes, averaged over at least min_time.
  double seconds(const std::vector<GemmShape>& g, double min_time) {
    if (g.empty()) return 0;
    std::vector<Operands*> ops;
    for (const GemmShape& s : g) ops.push_back(&operands(s));
    for (Operands* o : ops) o->c.noalias() = o->a * o->b;  // warm caches
    int reps = 0;
    const double t0 = cpu_seconds();
    double t = t0;
    do {
      for (Operands* o : ops) o->c.noalias() = o->a * o->b;
      ++reps;
      t = cpu_seconds();
    } while (t - t0 < min_time);
    benchmark::DoNotOptimize(ops.front()->c.data());
    return (t - t0) / reps;
  }

 private:
  struct Operands {
    Mat<float> a, b, c;
  };
  Operands& operands(const GemmShape& s) {
    auto [it, fresh] = cache_.try_emplace(std::make_tuple(s.m, s.n, s.k));
    if (fresh) {
      // The values do not matter to the speed (none is denormal).
      it->second.a = Mat<float>::Constant(s.m, s.k, 0.5f);
      it->second.b = Mat<float>::Constant(s.k, s.n, 0.25f);
      it->second.c = Mat<float>::Zero(s.m, s.n);
    }
    return it->second;
  }
  std::map<std::tuple<long, long, long>, Operands> cache_;
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::string us(double seconds) { return fmt::format("{:.1f}", seconds * 1e6); }
std::string rate(double f, double seconds) {
  return f > 0 && seconds > 0 ? fmt::format("{:.1f}", f / seconds * 1e-9) : "-";
}

// Rounds of: learning steps with every layer timed, the same learning steps untimed, and
// the GEMMs of every layer; medians of each over the rounds.
void layer_table(const NetCase& c, int rounds, double min_time, int batch) {
  Setup s(c, batch);
  Rollout<float> ro = s.net.make_rollout(kRollout, batch);
  LstmState<float> st = s.net.make_state();
  const std::vector<LayerCost> costs = s.net.layer_costs(kRollout, batch);
  const size_t L = costs.size();
  GemmTimer gemm;
  std::vector<std::vector<double>> fwd(L), bwd(L), gfwd(L), gbwd(L);
  std::vector<double> learn_times;
  s.learn(ro, st);                         // warm up; its gradients identify the build's arithmetic
  uint64_t hash = 1469598103934665603ull;  // FNV-1a over the gradients' bits
  for (float g : s.grads) {
    uint32_t bits;
    std::memcpy(&bits, &g, sizeof bits);
    hash = (hash ^ bits) * 1099511628211ull;
  }
  for (int r = 0; r < rounds; ++r) {
    LayerTimes times;
    ro.set_profile(&times);
    int iters = 0;
    for (const double t0 = cpu_seconds(); cpu_seconds() - t0 < min_time; ++iters) s.learn(ro, st);
    ro.set_profile(nullptr);
    double t0 = cpu_seconds();
    for (int i = 0; i < iters; ++i) s.learn(ro, st);
    learn_times.push_back((cpu_seconds() - t0) / iters);
    const double per = min_time / double(L);
    for (size_t i = 0; i < L; ++i) {
      fwd[i].push_back(times.forward[i] / (double(iters) * kRollout));
      bwd[i].push_back(times.backward[i] / iters);
      gfwd[i].push_back(gemm.seconds(costs[i].forward, per / 4));
      gbwd[i].push_back(gemm.seconds(costs[i].backward, per / 4));
    }
  }
  fmt::print(
      "\n{}: {} steps per rollout of {} episode(s); forward = one acting step, backward = "
      "the rollout; medians of {} rounds, CPU time; gradient bits hash {:016x}\n",
      c.name, kRollout, batch, rounds, hash);
  fmt::print("{:<18} {:<4} {:>8} {:>9} {:>7} {:>9} {:>7} {:>6}  {}\n", "layer", "pass", "MFLOP",
             "us", "GFLOPS", "GEMM us", "GFLOPS", "ratio", "GEMMs m x n x k");
  double sum = 0, gsum = 0;
  for (size_t i = 0; i < L; ++i) {
    for (int b = 0; b < 2; ++b) {
      const std::vector<GemmShape>& g = b ? costs[i].backward : costs[i].forward;
      const double t = median(b ? bwd[i] : fwd[i]), gt = median(b ? gbwd[i] : gfwd[i]);
      const double f = flops(g);
      const double weight = b ? 1.0 : kRollout;  // forward runs once per step
      sum += weight * t;
      gsum += weight * gt;
      fmt::print("{:<18} {:<4} {:>8} {:>9} {:>7} {:>9} {:>7} {:>6}  {}\n", costs[i].name,
                 b ? "bwd" : "fwd", f > 0 ? fmt::format("{:.2f}", f * 1e-6) : "-", us(t),
                 rate(f, t), g.empty() ? "-" : us(gt), rate(f, gt),
                 g.empty() ? "-" : fmt::format("{:.2f}", t / gt), shapes_text(g));
    }
  }
  double total_flops = 0;
  for (const LayerCost& lc : costs)
    total_flops += kRollout * flops(lc.forward) + flops(lc.backward);
  const double learn = median(learn_times);
  fmt::print(
      "learn per rollout: {} us untimed ({} GFLOPS), layers sum {} us, "
      "GEMMs of the same shapes {} us ({} GFLOPS); ratio {:.2f}\n",
      us(learn), rate(total_flops, learn), us(sum), us(gsum), rate(total_flops, gsum),
      learn / gsum);
}

// Returns true if argv asked for the layer table (and prints it).
bool run_layer_tables(int argc, char** argv) {
  std::vector<std::string> names;
  bool layers = false;
  int rounds = 3, batch = 1;
  double min_time = 1.0;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--layers") {
      layers = true;
    } else if (a.rfind("--rounds=", 0) == 0) {
      rounds = std::max(1, std::stoi(a.substr(9)));
    } else if (a.rfind("--batch=", 0) == 0) {
      batch = std::max(1, std::stoi(a.substr(8)));
    } else if (a.rfind("--min_time=", 0) == 0) {
      min_time = std::stod(a.substr(11));
    } else if (layers && a.rfind("--", 0) != 0) {
      names.push_back(a);
    }
  }
  if (!layers) return false;
  for (const NetCase& c : kNets) {
    if (names.empty() || std::find(names.begin(), names.end(), c.name) != names.end())
      layer_table(c, rounds, min_time, batch);
  }
  return true;
}

}  // namespace
}  // namespace advat::a3c::nn

int main(int argc, char** argv) {
  if (advat::a3c::nn::run_layer_tables(argc, argv)) return 0;
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

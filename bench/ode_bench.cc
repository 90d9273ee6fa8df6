// Throughput of the 3D world: ODE physics steps/s (also with held actions, counting ODE's LCP
// messages), 80x80 OSMesa frames/s, env steps/s with both agents' views, per scene; and env
// steps/s of one process versus two at once (Mesa serialises rendering inside a process, so
// 3D workers scale by processes).
//
//   build/bench/ode_bench                      # everything
//   build/bench/ode_bench --benchmark_filter=EnvStep
#include <benchmark/benchmark.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <vector>

#include "odeworld/odeworld.h"

namespace advat::odeworld {
namespace {

OdeWorldConfig config(int scene) {
  OdeWorldConfig c;
  c.scene.kind = static_cast<SceneKind>(scene);
  c.randomize = c.scene.kind == SceneKind::kDrRoom;
  return c;
}

JointAction actions(int t) { return {t % kNumActions, (t / 3 + 2) % kNumActions}; }

void BM_Physics(benchmark::State& state) {
  OdeWorld w(config(int(state.range(0))));
  Rng rng(1);
  w.reset(rng);
  int t = 0;
  for (auto _ : state) {
    w.step(actions(t++));
    benchmark::DoNotOptimize(w.relation());
  }
  state.SetLabel(scene_kind_name(w.config().scene.kind));
  state.SetItemsProcessed(state.iterations());  // physics env steps
}

// Physics with actions held for many steps, as learned policies hold them: agents end up
// resting in corners and against each other, where ODE's LCP solver used to fail
// ("LCP internal error, s <= 0"); the counter shows how often it still does.
void BM_PhysicsHeldActions(benchmark::State& state) {
  OdeWorld w(config(int(state.range(0))));
  Rng rng(7), pick(3);
  w.reset(rng);
  JointAction a{kNoop, kNoop};
  int64_t t = 0;
  for (auto _ : state) {
    if (t % 500 == 0) w.reset(rng);
    if (t % 23 == 0) a.tracker = int(pick.uniform_int(kNumActions));
    if (t % 37 == 0) a.target = int(pick.uniform_int(kNumActions));
    w.step(a);
    ++t;
    benchmark::DoNotOptimize(w.relation());
  }
  state.SetLabel(scene_kind_name(w.config().scene.kind));
  state.SetItemsProcessed(state.iterations());  // physics env steps
  state.counters["lcp_messages_per_1M_steps"] = 1e6 * double(w.lcp_messages()) / double(t);
}

void BM_RenderFrame(benchmark::State& state) {
  OdeWorld w(config(int(state.range(0))));
  Rng rng(1);
  w.reset(rng);
  std::vector<float> obs(size_t(w.spec().observation.tracker.size()));
  w.observe(Role::kTracker, obs.data());
  int t = 0;
  for (auto _ : state) {
    if (++t % 2 == 0) w.step(actions(t));  // keep the view changing a little
    w.observe(Role::kTracker, obs.data());
    benchmark::DoNotOptimize(obs.data());
  }
  state.SetLabel(scene_kind_name(w.config().scene.kind));
  state.SetItemsProcessed(state.iterations());  // frames
}

// One env step as training sees it: physics plus both agents' first-person views.
void BM_EnvStep(benchmark::State& state) {
  OdeWorld w(config(int(state.range(0))));
  Rng rng(1);
  w.reset(rng);
  std::vector<float> a(size_t(w.spec().observation.tracker.size())), b(a.size());
  int t = 0;
  for (auto _ : state) {
    w.step(actions(t++));
    w.observe(Role::kTracker, a.data());
    w.observe(Role::kTarget, b.data());
    if (t % 500 == 0) w.reset(rng);  // include the per-episode randomisation
    benchmark::DoNotOptimize(a.data());
  }
  state.SetLabel(scene_kind_name(w.config().scene.kind));
  state.SetItemsProcessed(state.iterations());  // env steps
}

// Runs env steps for `seconds` in a forked child (which creates its own GL context) and
// reports its env steps/s through a pipe.
pid_t spawn_worker(double seconds, int* read_fd) {
  int fds[2];
  if (pipe(fds) != 0) return -1;
  const pid_t pid = fork();
  if (pid != 0) {
    close(fds[1]);
    *read_fd = fds[0];
    return pid;
  }
  close(fds[0]);
  OdeWorld w(config(0));
  Rng rng(getpid());
  w.reset(rng);
  std::vector<float> a(size_t(w.spec().observation.tracker.size())), b(a.size());
  w.observe(Role::kTracker, a.data());  // context and shader warm-up outside the clock
  const auto start = std::chrono::steady_clock::now();
  double elapsed = 0;
  long steps = 0;
  while (elapsed < seconds) {
    w.step(actions(int(steps)));
    w.observe(Role::kTracker, a.data());
    w.observe(Role::kTarget, b.data());
    if (++steps % 500 == 0) w.reset(rng);
    elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  const double rate = steps / elapsed;
  _exit(write(fds[1], &rate, sizeof rate) == sizeof rate ? 0 : 1);
}

double run_workers(int n, double seconds) {
  std::vector<pid_t> pids(n);
  std::vector<int> fds(n);
  for (int i = 0; i < n; ++i) pids[i] = spawn_worker(seconds, &fds[i]);
  double total = 0;
  for (int i = 0; i < n; ++i) {
    double rate = 0;
    if (pids[i] > 0 && read(fds[i], &rate, sizeof rate) == sizeof rate) total += rate;
    close(fds[i]);
    waitpid(pids[i], nullptr, 0);
  }
  return total;
}

// Registered first so that the children fork from a parent with no GL context yet.
void BM_TwoProcesses(benchmark::State& state) {
  double one = 0, two = 0;
  for (auto _ : state) {
    one = run_workers(1, 2.0);
    two = run_workers(2, 2.0);
  }
  state.counters["one_process_env_steps_per_s"] = one;
  state.counters["two_processes_env_steps_per_s"] = two;
  state.counters["ratio"] = one > 0 ? two / one : 0;
}

BENCHMARK(BM_TwoProcesses)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();
BENCHMARK(BM_Physics)->DenseRange(0, 3);
BENCHMARK(BM_PhysicsHeldActions)->DenseRange(0, 3);
BENCHMARK(BM_RenderFrame)->DenseRange(0, 3)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_EnvStep)->DenseRange(0, 3)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace advat::odeworld

BENCHMARK_MAIN();

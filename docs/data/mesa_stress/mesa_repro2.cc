// Stress 2: each thread keeps K worlds and renders them in turn (a context switch per frame);
// every `replace` steps one of its worlds is freed and a new one built.
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <thread>
#include <vector>
#include "advat/rng.h"
#include "odeworld/odeworld.h"
using namespace advat;
using namespace advat::odeworld;
int main(int argc, char** argv) {
  const int threads = argc > 1 ? atoi(argv[1]) : 2;
  const int seconds = argc > 2 ? atoi(argv[2]) : 60;
  const int K = argc > 3 ? atoi(argv[3]) : 2;
  const int replace = argc > 4 ? atoi(argv[4]) : 200;
  std::atomic<long> built{0}, frames{0};
  std::atomic<bool> stop{false};
  std::vector<std::thread> ts;
  const SceneKind kinds[] = {SceneKind::kDrRoom, SceneKind::kUrbanStreet, SceneKind::kSnowVillage,
                             SceneKind::kParkingLot};
  for (int i = 0; i < threads; ++i)
    ts.emplace_back([&, i] {
      Rng r(100 + i), a(200 + i);
      std::vector<float> obs(80 * 80 * 3);
      auto make = [&](long k) {
        OdeWorldConfig c;
        c.scene.kind = kinds[(k + i) % 4];
        c.randomize = c.scene.kind == SceneKind::kDrRoom;
        auto w = std::make_unique<OdeWorld>(c);
        w->reset(r);
        built++;
        return w;
      };
      std::vector<std::unique_ptr<OdeWorld>> ws;
      long k = 0;
      for (int j = 0; j < K; ++j) ws.push_back(make(k++));
      for (long t = 0; !stop; ++t) {
        OdeWorld& w = *ws[t % K];
        if (t % 100 == 0) w.reset(r);
        w.step({int(a.uniform_int(uint64_t(kNumActions))), int(a.uniform_int(uint64_t(kNumActions)))});
        for (Role role : kRoles) w.observe(role, obs.data());
        frames += 2;
        if (t % replace == replace - 1) ws[(t / replace) % K] = make(k++);
      }
    });
  for (int s = 0; s < seconds; ++s) {
    std::this_thread::sleep_for(std::chrono::seconds(1));
    if (s % 30 == 29) fprintf(stderr, "%ds: %ld worlds %ld frames\n", s + 1, built.load(), frames.load());
  }
  stop = true;
  for (auto& t : ts) t.join();
  printf("ok: %ld worlds %ld frames\n", built.load(), frames.load());
}

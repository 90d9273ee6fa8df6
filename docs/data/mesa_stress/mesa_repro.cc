// Stress: N threads each build an OdeWorld, play it a while (observing both roles), free it, repeat.
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <thread>
#include <vector>
#include "advat/rng.h"
#include "odeworld/odeworld.h"
using namespace advat;
using namespace advat::odeworld;
int main(int argc, char** argv) {
  const int threads = argc > 1 ? atoi(argv[1]) : 2;
  const int seconds = argc > 2 ? atoi(argv[2]) : 60;
  const int steps = argc > 3 ? atoi(argv[3]) : 50;
  std::atomic<long> built{0};
  std::atomic<bool> stop{false};
  std::vector<std::thread> ts;
  for (int i = 0; i < threads; ++i)
    ts.emplace_back([&, i] {
      Rng r(100 + i), a(200 + i);
      std::vector<float> obs(80 * 80 * 3);
      const SceneKind kinds[] = {SceneKind::kDrRoom, SceneKind::kUrbanStreet, SceneKind::kSnowVillage,
                                 SceneKind::kParkingLot};
      for (long k = 0; !stop; ++k) {
        OdeWorldConfig c;
        c.scene.kind = kinds[(k + i) % 4];
        c.randomize = c.scene.kind == SceneKind::kDrRoom;
        OdeWorld w(c);
        w.reset(r);
        for (int t = 0; t < steps; ++t) {
          w.step({int(a.uniform_int(uint64_t(kNumActions))), int(a.uniform_int(uint64_t(kNumActions)))});
          for (Role role : kRoles) w.observe(role, obs.data());
        }
        built++;
      }
    });
  for (int s = 0; s < seconds; ++s) {
    std::this_thread::sleep_for(std::chrono::seconds(1));
    if (s % 10 == 9) fprintf(stderr, "%ds: %ld worlds\n", s + 1, built.load());
  }
  stop = true;
  for (auto& t : ts) t.join();
  printf("ok: %ld worlds\n", built.load());
}

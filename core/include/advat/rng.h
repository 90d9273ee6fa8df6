// Seeded random numbers that are bit-identical on every platform and standard library:
// xoshiro256** seeded through splitmix64, with our own distributions (the std:: ones are
// implementation-defined, which would break "same seed, same episodes").
#pragma once

#include <cstdint>

namespace advat {

// Mixes a seed with stream indices into an independent 64-bit seed (splitmix64 finaliser).
uint64_t derive_seed(uint64_t seed, uint64_t a, uint64_t b = 0, uint64_t c = 0);

class Rng {
 public:
  explicit Rng(uint64_t seed = 0) { reseed(seed); }
  void reseed(uint64_t seed);

  uint64_t next_u64();
  // Uniform integer in [0, n); n > 0. Unbiased (Lemire's multiply with rejection).
  uint64_t uniform_int(uint64_t n);
  // Uniform integer in [lo, hi] inclusive.
  int64_t uniform_int(int64_t lo, int64_t hi);
  // Uniform double in [0, 1) with 53 random bits.
  double uniform01();
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform01(); }
  bool bernoulli(double p) { return uniform01() < p; }
  // Standard normal (Box-Muller, no cached second value so the stream position is simple).
  double normal();

 private:
  uint64_t s_[4];
};

}  // namespace advat

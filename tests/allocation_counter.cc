#include "allocation_counter.h"

#include <atomic>
#include <cstdlib>
#include <new>

// This file is linked into a test binary whenever the test calls allocations(), and then
// its operator new replaces the global one for the whole process.
static std::atomic<long> g_allocations{0};

void* operator new(std::size_t n) {
  ++g_allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
// GCC cannot tell that these pair with the operator new above.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
#pragma GCC diagnostic pop

long advat::testing::allocations() { return g_allocations.load(); }

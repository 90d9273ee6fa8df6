// The allocation counter (tests/allocation_counter.h) sees every form of operator new, and each
// is freed by the matching delete: a form it did not replace came from another allocator
// (ASan's, in the sanitizer build), and a library freeing it with plain delete crashed the
// ODE world's tests under ASan (OSMesa's LLVM allocates with new (std::nothrow)).
#include "allocation_counter.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <new>

namespace {

struct alignas(64) Wide {
  float v[16];
};

// Lets the pointer escape, so that -O3 may not elide the new/delete pair under test.
template <class T>
T* escape(T* p) {
  asm volatile("" : : "r"(p) : "memory");
  return p;
}

TEST(AllocationCounter, CountsEveryFormOfNew) {
  using advat::testing::allocations;
  long before = allocations();
  int* plain = escape(new int(1));
  EXPECT_EQ(allocations() - before, 1);
  before = allocations();
  int* array = escape(new int[3]);
  EXPECT_EQ(allocations() - before, 1);
  before = allocations();
  int* nothrow = escape(new (std::nothrow) int(2));
  ASSERT_NE(nothrow, nullptr);
  EXPECT_EQ(allocations() - before, 1) << "new (std::nothrow) bypasses the counter";
  before = allocations();
  Wide* wide = escape(new Wide);
  EXPECT_EQ(reinterpret_cast<uintptr_t>(wide) % 64, 0u);
  EXPECT_EQ(allocations() - before, 1) << "aligned new bypasses the counter";
  before = allocations();
  Wide* wides = escape(new (std::nothrow) Wide[2]);
  ASSERT_NE(wides, nullptr);
  EXPECT_EQ(allocations() - before, 1);
  // Freed with the plain forms, as a library that took the nothrow form does.
  delete plain;
  delete[] array;
  delete nothrow;
  delete wide;
  delete[] wides;
}

}  // namespace

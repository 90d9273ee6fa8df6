// Counts heap allocations of the whole test process (global operator new is replaced), so
// tests can assert that a hot path (World::step, observe, a policy's act) never allocates.
#pragma once

namespace advat::testing {
// Allocations so far; compare before and after the code under test.
long allocations();
}  // namespace advat::testing

// Counts heap allocations in the test binary that links alloc_counter.cpp: every malloc-family call (which
// covers operator new and Eigen's aligned allocations) in normal builds; under AddressSanitizer or
// ThreadSanitizer, whose runtimes own malloc, only operator new. Use it to prove that real-time code
// allocates nothing.
#pragma once

#include <cstdint>

namespace ildvs::testing {

// Allocations counted since the program started (all threads).
std::uint64_t allocation_count();
// True when malloc itself is counted (not a sanitizer build).
bool counts_malloc();

}  // namespace ildvs::testing

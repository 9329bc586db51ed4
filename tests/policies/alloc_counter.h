// Counts heap allocations in this test binary (operator new, and malloc/calloc/realloc when not
// built with AddressSanitizer, which owns malloc itself).
#pragma once

#include <cstdint>

namespace sa::testing {

/// Allocations made by the calling thread so far.
uint64_t AllocationCount();

}  // namespace sa::testing

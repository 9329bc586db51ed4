// Counts calls of the global operator new (replaced in alloc_counter.cc) so that tests can check
// that a hot path allocates nothing.
#pragma once

namespace sa::testing {

/// Number of global operator new calls so far in this process.
long AllocationCount();

}  // namespace sa::testing

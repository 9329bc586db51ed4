// Counts every heap allocation of the process: malloc, calloc, realloc, reallocarray,
// posix_memalign, aligned_alloc, memalign, valloc, pvalloc, and through them every operator new
// (libstdc++'s operators call malloc / aligned_alloc). Test and benchmark code only: linked into
// test binaries (the static library sa_alloc_counter) or preloaded into a process
// (LD_PRELOAD=.../libsa_alloc_counter_preload.so, how `skillagent bench policy` measures), never
// part of the shipped `skillagent`.
//
// Without a sanitizer the C allocation functions are interposed and forward to glibc's
// __libc_* entry points; under AddressSanitizer (which owns malloc) the count comes from ASan's
// allocator hook, called for every allocation it makes.
#pragma once

#include <cstdint>

/// Allocations so far in this process (all threads). Looked up by name with dlsym by the
/// benchmark, hence C linkage.
extern "C" uint64_t sa_allocation_count();

namespace sa::testing {

/// Allocations so far in this process (all threads).
inline uint64_t AllocationCount() { return sa_allocation_count(); }

}  // namespace sa::testing

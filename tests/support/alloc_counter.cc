// The one allocation counter of the tests and benchmarks (alloc_counter.h).
#include "tests/support/alloc_counter.h"

#include <atomic>
#include <cerrno>
#include <cstddef>

namespace {

// A plain global (no thread_local): a TLS access may itself allocate in a preloaded library.
std::atomic<uint64_t> g_allocations{0};

inline void CountOne() { g_allocations.fetch_add(1, std::memory_order_relaxed); }

}  // namespace

extern "C" uint64_t sa_allocation_count() { return g_allocations.load(std::memory_order_relaxed); }

#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define SA_COUNTER_UNDER_ASAN 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__)
#define SA_COUNTER_UNDER_ASAN 1
#endif

#if defined(SA_COUNTER_UNDER_ASAN)

// AddressSanitizer's allocator serves malloc, calloc, realloc, the aligned functions and
// operator new; it calls the installed hook once per allocation.
extern "C" int __sanitizer_install_malloc_and_free_hooks(
    void (*malloc_hook)(const volatile void*, size_t), void (*free_hook)(const volatile void*));

namespace {
void OnAllocation(const volatile void*, size_t) { CountOne(); }
void OnFree(const volatile void*) {}
[[maybe_unused]] const int g_hooks_installed =
    __sanitizer_install_malloc_and_free_hooks(OnAllocation, OnFree);
}  // namespace

#elif defined(__GLIBC__)

// glibc supports replacing its allocator by defining these functions (its own internal calls go
// through them too); each counts and forwards to glibc's allocator, so free() stays glibc's.
extern "C" {
void* __libc_malloc(size_t);
void* __libc_calloc(size_t, size_t);
void* __libc_realloc(void*, size_t);
void* __libc_memalign(size_t, size_t);
void* __libc_valloc(size_t);
void* __libc_pvalloc(size_t);

void* malloc(size_t n) {
  CountOne();
  return __libc_malloc(n);
}
void* calloc(size_t n, size_t size) {
  CountOne();
  return __libc_calloc(n, size);
}
void* realloc(void* p, size_t n) {
  CountOne();
  return __libc_realloc(p, n);
}
void* reallocarray(void* p, size_t n, size_t size) {
  CountOne();
  size_t bytes = 0;
  if (__builtin_mul_overflow(n, size, &bytes)) {
    errno = ENOMEM;
    return nullptr;
  }
  return __libc_realloc(p, bytes);
}
void* memalign(size_t alignment, size_t n) {
  CountOne();
  return __libc_memalign(alignment, n);
}
void* aligned_alloc(size_t alignment, size_t n) {
  CountOne();
  return __libc_memalign(alignment, n);
}
int posix_memalign(void** out, size_t alignment, size_t n) {
  CountOne();
  if (alignment % sizeof(void*) != 0 || (alignment & (alignment - 1)) != 0) return EINVAL;
  void* p = __libc_memalign(alignment, n);
  if (p == nullptr) return ENOMEM;
  *out = p;
  return 0;
}
void* valloc(size_t n) {
  CountOne();
  return __libc_valloc(n);
}
void* pvalloc(size_t n) {
  CountOne();
  return __libc_pvalloc(n);
}
}  // extern "C"

#else
#error "alloc_counter: needs glibc or AddressSanitizer"
#endif

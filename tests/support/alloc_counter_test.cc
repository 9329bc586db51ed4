// The allocation counter sees every way of allocating: the C functions and operator new in its
// plain, array, aligned and nothrow forms. A counter that missed one would let an allocation
// through the tests' "== 0 per call" checks.
#include "tests/support/alloc_counter.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <new>
#include <string>
#include <vector>

namespace {

// Keeps the compiler from eliding an allocation whose result is unused.
template <typename T>
void Escape(T* p) {
  asm volatile("" : : "g"(p) : "memory");
}

template <typename F>
uint64_t CountOf(F allocate) {
  const uint64_t before = sa::testing::AllocationCount();
  allocate();
  return sa::testing::AllocationCount() - before;
}

struct alignas(64) Aligned {
  double v[8];
};

TEST(AllocCounter, CountsTheCAllocationFunctions) {
  EXPECT_EQ(CountOf([] { void* p = std::malloc(24); Escape(p); std::free(p); }), 1u);
  EXPECT_EQ(CountOf([] { void* p = std::calloc(3, 8); Escape(p); std::free(p); }), 1u);
  void* r = std::malloc(8);
  EXPECT_EQ(CountOf([&] { r = std::realloc(r, 4096); Escape(r); }), 1u);
  std::free(r);
  EXPECT_EQ(CountOf([] {
              void* p = nullptr;
              ASSERT_EQ(posix_memalign(&p, 64, 100), 0);
              Escape(p);
              std::free(p);
            }),
            1u);
  EXPECT_EQ(CountOf([] { void* p = std::aligned_alloc(64, 128); Escape(p); std::free(p); }), 1u);
}

TEST(AllocCounter, CountsEveryFormOfOperatorNew) {
  EXPECT_EQ(CountOf([] { auto* p = new double(1); Escape(p); delete p; }), 1u);
  EXPECT_EQ(CountOf([] { auto* p = new double[16]; Escape(p); delete[] p; }), 1u);
  EXPECT_EQ(CountOf([] { auto* p = new (std::nothrow) int(3); Escape(p); delete p; }), 1u);
  EXPECT_EQ(CountOf([] { auto* p = new Aligned(); Escape(p); delete p; }), 1u);  // align_val_t
  EXPECT_EQ(CountOf([] { std::vector<double> v(100); Escape(v.data()); }), 1u);
  EXPECT_EQ(CountOf([] { std::string s(100, 'x'); Escape(s.data()); }), 1u);
}

TEST(AllocCounter, FreeingAndStackWorkAreNotCounted) {
  double* p = new double[4];
  Escape(p);
  EXPECT_EQ(CountOf([&] { delete[] p; }), 0u);
  EXPECT_EQ(CountOf([] { double a[64] = {}; Escape(a); }), 0u);
}

}  // namespace

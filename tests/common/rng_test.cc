// common/rng: the project's one generator. Known answers pin it bit for bit: SplitMix64's
// reference output, and the draws of the trainer's former ppo/rng.h generator (computed with that
// header at commit 23ac69e), so checkpoints written before the move resume identically.
#include "common/rng.h"

#include <gtest/gtest.h>

#include <cmath>

namespace sa {
namespace {

TEST(Rng, SplitMix64MatchesTheReference) {
  // splitmix64.c (Vigna) from state 0: first output 0xe220a8397b1dcdaf, second 0x6e789e6aa1b965f4.
  EXPECT_EQ(SplitMix64(0), 0xe220a8397b1dcdafULL);
  EXPECT_EQ(SplitMix64(0x9e3779b97f4a7c15ULL), 0x6e789e6aa1b965f4ULL);
  EXPECT_EQ(Rng(0).state()[0], 0xe220a8397b1dcdafULL);
  EXPECT_EQ(StreamSeed(7, 3), SplitMix64(SplitMix64(7) ^ 3));
  EXPECT_NE(StreamSeed(7, 3), StreamSeed(7, 4));
}

TEST(Rng, DrawsAsTheTrainersFormerGenerator) {
  Rng r(12345);
  EXPECT_EQ(r.Next(), 0xbe6a36374160d49bULL);
  EXPECT_EQ(r.Next(), 0x214aaa0637a688c6ULL);
  EXPECT_EQ(r.Next(), 0xf69d16de9954d388ULL);
  EXPECT_EQ(r.Uniform(), 0.048340114836345816);
  EXPECT_EQ(r.Normal(), 1.2700007394112018);
  EXPECT_EQ(r.Below(1000), 159u);
  const uint64_t expected[4] = {0x7d754314b0f5c0beULL, 0xec1a1f03e6ebc598ULL,
                                0x0d521bd475b8fc84ULL, 0xed8bc58a7a4e339dULL};
  for (int i = 0; i < 4; ++i) EXPECT_EQ(r.state()[i], expected[i]) << i;
  // The state is the whole generator: restored, it continues the same sequence.
  Rng copy(1);
  copy.set_state(r.state());
  for (int i = 0; i < 100; ++i) ASSERT_EQ(copy.Next(), r.Next()) << i;
}

TEST(Rng, UniformAndNormalHaveTheirMoments) {
  Rng r(99);
  const int n = 200000;
  double sum_u = 0, sum_n = 0, sum_n2 = 0, lo = 1, hi = 0;
  for (int i = 0; i < n; ++i) {
    const double u = r.Uniform(-2.0, 3.0);
    ASSERT_GE(u, -2.0);
    ASSERT_LT(u, 3.0);
    sum_u += u;
    lo = std::fmin(lo, u);
    hi = std::fmax(hi, u);
    const double z = r.Normal();
    ASSERT_TRUE(std::isfinite(z));
    sum_n += z;
    sum_n2 += z * z;
  }
  // Standard errors: uniform on [-2, 3) has sd 5/sqrt(12) = 1.44 -> mean's se 0.0032; the
  // normal's mean se 0.0022 and its variance's se sqrt(2/n) = 0.0032. Bounds at 5 se.
  EXPECT_NEAR(sum_u / n, 0.5, 0.016);
  EXPECT_LT(lo, -1.99);
  EXPECT_GT(hi, 2.99);
  EXPECT_NEAR(sum_n / n, 0.0, 0.011);
  EXPECT_NEAR(sum_n2 / n, 1.0, 0.016);
  int counts[10] = {0};
  for (int i = 0; i < n; ++i) {
    const uint64_t k = r.Below(10);
    ASSERT_LT(k, 10u);
    ++counts[k];
  }
  for (int c : counts) EXPECT_NEAR(c, n / 10, 5 * std::sqrt(n * 0.1 * 0.9));
}

}  // namespace
}  // namespace sa

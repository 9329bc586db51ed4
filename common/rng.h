// The project's one random generator (docs/architecture.md habit 5: no global RNG; every draw
// comes from a generator seeded from the run's seed). Portable bit for bit: xoshiro256** seeded by
// SplitMix64, uniforms from 53 random bits and normals by Box-Muller written here, because the
// std:: distributions (uniform_real_distribution, normal_distribution) are implemented differently
// by each standard library, so the same seed would draw different episodes on another platform.
// The whole state is four 64-bit words (serialised in trainer checkpoints: ppo/checkpoint.h).
#pragma once

#include <cmath>
#include <cstdint>

namespace sa {

/// SplitMix64 (Steele, Lea, Flood 2014; Vigna's reference splitmix64.c): the output for the state
/// `x`, after advancing it by the golden gamma. A stateless 64-bit mix, used to derive
/// independent seeds, e.g. SplitMix64(SplitMix64(seed) ^ k) for stream k of a run.
constexpr uint64_t SplitMix64(uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

/// The next output of a SplitMix64 generator whose whole state is `s` (advanced by the gamma):
/// the stream SplitMix64(s0), SplitMix64(s0 + gamma), ...
inline uint64_t SplitMixNext(uint64_t& s) {
  const uint64_t r = SplitMix64(s);
  s += 0x9e3779b97f4a7c15ULL;
  return r;
}

/// Seed of stream `k` (a trial, an environment, ...) of a run seeded with `seed`: independent of
/// the order and the thread the streams are drawn in.
constexpr uint64_t StreamSeed(uint64_t seed, uint64_t k) { return SplitMix64(SplitMix64(seed) ^ k); }

/// xoshiro256** (Blackman and Vigna 2018), its four words seeded from SplitMix64(seed + i * gamma).
class Rng {
 public:
  Rng() { Seed(0); }
  explicit Rng(uint64_t seed) { Seed(seed); }

  void Seed(uint64_t seed) {
    for (int i = 0; i < 4; ++i) s_[i] = SplitMix64(seed + static_cast<uint64_t>(i) * kGamma);
  }
  uint64_t Next() {
    const uint64_t result = Rotl(s_[1] * 5, 7) * 9;
    const uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = Rotl(s_[3], 45);
    return result;
  }
  /// Uniform in [0, 1) with 53 random bits.
  double Uniform() { return static_cast<double>(Next() >> 11) * 0x1.0p-53; }
  /// Uniform in [lo, hi).
  double Uniform(double lo, double hi) { return lo + (hi - lo) * Uniform(); }
  /// Uniform integer in [0, n).
  uint64_t Below(uint64_t n) { return static_cast<uint64_t>(Uniform() * static_cast<double>(n)); }
  /// Standard normal (Box-Muller, one sample per two uniforms, no cached spare so the state stays
  /// four words).
  double Normal() {
    const double u1 = 1.0 - Uniform();  // (0, 1]: log(u1) is finite
    const double u2 = Uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
  }

  const uint64_t* state() const { return s_; }
  void set_state(const uint64_t* s) {
    for (int i = 0; i < 4; ++i) s_[i] = s[i];
  }

 private:
  static constexpr uint64_t kGamma = 0x9e3779b97f4a7c15ULL;
  static uint64_t Rotl(uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  uint64_t s_[4];
};

}  // namespace sa

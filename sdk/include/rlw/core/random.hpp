// rlw/core/random.hpp — the SDK's seeded random number generator.
//
// Determinism (docs/conventions.md, "Time"): every simulated error source — sensor noise, robot model errors,
// timing jitter — draws from a Random constructed with an explicit seed, so a run with a given
// seed gives the same numbers every time, on every platform. The standard library's
// distributions are implementation-defined, so the distributions are written here: xoshiro256**
// (Blackman and Vigna) seeded through splitmix64, uniform doubles from the top 53 bits, and
// normal deviates by the Box–Muller transform.
#pragma once

#include <array>
#include <cstdint>

namespace rlw {

class Random {
 public:
  explicit Random(std::uint64_t seed) noexcept;

  /// 64 uniformly distributed random bits.
  std::uint64_t nextU64() noexcept;
  /// Uniform in [0, 1).
  double uniform01() noexcept;
  /// Uniform in [lo, hi).
  double uniform(double lo, double hi) noexcept { return lo + (hi - lo) * uniform01(); }
  /// Uniform in [-m, m) — the rand(m) of the thesis, eq. 3.27.
  double symmetric(double m) noexcept { return uniform(-m, m); }
  /// Normally distributed with the given mean and standard deviation.
  double normal(double mean, double stddev) noexcept;
  /// Uniform integer in [0, n); n must be positive.
  std::uint64_t below(std::uint64_t n) noexcept;
  /// True with probability p.
  bool bernoulli(double p) noexcept { return uniform01() < p; }

 private:
  std::array<std::uint64_t, 4> s_{};
  double spare_normal_ = 0.0;
  bool has_spare_ = false;
};

}  // namespace rlw

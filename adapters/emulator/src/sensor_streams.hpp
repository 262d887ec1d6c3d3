// sensor_streams.hpp — the emulated sensor's random streams, each derived from the cell's seed, so
// that switching noise, faults or profiles on or off leaves the others' numbers (and the timing) as
// they were (docs/emulator.md, "The sensor"); shared by the sensor's trigger and result network
// (emulated_sensor.cpp) and its image processing (emulated_inspector_port.cpp).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "rlw/core/units.hpp"

namespace rlw::emulator_detail {

inline constexpr std::uint64_t kTimingStream = 1;
inline constexpr std::uint64_t kNoiseStream = 2;
inline constexpr std::uint64_t kFaultStream = 3;
inline constexpr std::uint64_t kProfileStream = 4;
inline constexpr std::uint64_t kOutageStream = 5;

// splitmix64 of the seed and a stream tag: seeds far apart from each other and from the seed itself
// (which the encoders use).
inline std::uint64_t streamSeed(std::uint64_t seed, std::uint64_t stream) noexcept {
  std::uint64_t z = seed ^ (0x9E3779B97F4A7C15ULL * (stream + 0x5EB50AULL));
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

inline Nanoseconds msToNs(double ms) noexcept { return std::llround(ms * 1e6); }

// Room for `rate_hz` events over `window_ms`, with a margin; capped (beyond, a queue may grow).
inline std::size_t roomFor(double rate_hz, double window_ms) noexcept {
  return static_cast<std::size_t>(std::min(std::ceil(rate_hz * window_ms * 1e-3) + 16.0, 100000.0));
}

}  // namespace rlw::emulator_detail

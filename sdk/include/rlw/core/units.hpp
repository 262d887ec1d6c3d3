// rlw/core/units.hpp — unit conventions and conversions.
//
// Inside the SDK lengths are millimetres and angles radians; degrees appear only at the edges
// (command line, files, logs), with the unit in the name (docs/conventions.md). Time is an
// integer count of nanoseconds on the robot controller's monotonic clock (docs/conventions.md, "Time").
#pragma once

#include <cstdint>
#include <numbers>

namespace rlw {

inline constexpr double kPi = std::numbers::pi;

/// wrapAngle for any magnitude (one std::remainder).
double wrapAngleSlow(double rad) noexcept;

constexpr double degToRad(double deg) noexcept { return deg * (kPi / 180.0); }
constexpr double radToDeg(double rad) noexcept { return rad * (180.0 / kPi); }

/// Nanoseconds on the controller's monotonic clock, the one time base of the cell.
using Nanoseconds = std::int64_t;

constexpr Nanoseconds millisecondsToNs(double ms) noexcept {
  return static_cast<Nanoseconds>(ms * 1e6 + (ms >= 0 ? 0.5 : -0.5));
}
constexpr double nsToSeconds(Nanoseconds ns) noexcept { return static_cast<double>(ns) * 1e-9; }
constexpr double nsToMilliseconds(Nanoseconds ns) noexcept { return static_cast<double>(ns) * 1e-6; }

/// Wraps an angle into (-pi, pi]. Inline and division-free for |rad| <= 3π (the hot paths).
inline double wrapAngle(double rad) noexcept {
  if (rad > -kPi && rad <= kPi) return rad;
  if (rad > kPi && rad <= 3.0 * kPi) return rad - 2.0 * kPi;
  if (rad <= -kPi && rad > -3.0 * kPi) return rad + 2.0 * kPi;
  return wrapAngleSlow(rad);
}

}  // namespace rlw

// rlw/emulator/wall_clock.hpp — WallClock: the host's clock that a simulated clock with a positive
// time_scale follows (docs/conventions.md, "Time"). The emulated cell uses the steady clock; a test passes a clock
// of its own, so that runs at time_scale > 0 are as deterministic as those at 0.
#pragma once

#include "rlw/core/units.hpp"

namespace rlw {

class WallClock {
 public:
  virtual ~WallClock() = default;
  /// Wall time now, ns from an arbitrary fixed origin (monotonic).
  virtual Nanoseconds now() noexcept = 0;
  /// Blocks the calling thread until now() >= t_ns (returns at once if it is).
  virtual void sleepUntil(Nanoseconds t_ns) noexcept = 0;
};

/// std::chrono::steady_clock as a WallClock; one instance for the process.
WallClock& steadyWallClock() noexcept;

}  // namespace rlw

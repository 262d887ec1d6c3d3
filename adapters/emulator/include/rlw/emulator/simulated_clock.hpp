// rlw/emulator/simulated_clock.hpp — SimulatedClock: the emulated controller's monotonic clock
// (docs/conventions.md, "Time"), counted in whole controller cycles.
//
// Deterministic and thread-free: simulated time only moves when the emulated cell steps it, one
// whole cycle at a time, inside a call. The time_scale says how the steps relate to the wall clock:
//   0      as fast as possible, in lockstep: only IClock::sleepUntil advances the simulation;
//   s > 0  the simulation follows the wall clock scaled by s: every call into the cell first catches
//          up to (wall time since the clock was made)·s, rounded down to whole cycles
//          (cyclesBehind), and sleepUntil paces every cycle against the wall clock
//          (paceNextCycle).
// So the same calls at the same simulated times give the same numbers at every time_scale.
#pragma once

#include <cstdint>

#include "rlw/core/result.hpp"
#include "rlw/core/units.hpp"
#include "rlw/emulator/wall_clock.hpp"

namespace rlw {

class SimulatedClock {
 public:
  /// A clock at time 0. kInvalidArgument for a cycle that is not positive or a time_scale that is
  /// negative or not finite.
  static Result<SimulatedClock> create(Nanoseconds cycle_ns, double time_scale, WallClock& wall) noexcept;

  /// Simulated time now: cycle() · cycleNs().
  Nanoseconds now() const noexcept { return static_cast<Nanoseconds>(cycle_) * cycle_ns_; }
  /// Whole cycles since time 0.
  std::uint64_t cycle() const noexcept { return cycle_; }
  Nanoseconds cycleNs() const noexcept { return cycle_ns_; }
  double timeScale() const noexcept { return time_scale_; }

  /// Whole cycles the simulation is behind the scaled wall clock: floor(elapsed·s / cycle) − cycle(),
  /// never negative; always 0 at time_scale 0.
  std::uint64_t cyclesBehind() noexcept;
  /// Blocks until the scaled wall clock has reached the end of the next cycle, now() + cycleNs();
  /// returns at once at time_scale 0 or when it has already.
  void paceNextCycle() noexcept;
  /// The scaled wall clock now: (wall time since the clock was made)·s, ns, not rounded to
  /// cycles; now() at time_scale 0.
  Nanoseconds scaledWallNs() noexcept;
  /// One whole cycle on.
  void advance() noexcept { ++cycle_; }
  /// The wall clock's time when the clock was made (its controller time 0), ns.
  Nanoseconds wallStartNs() const noexcept { return wall_start_ns_; }
  /// The wall clock now, ns.
  Nanoseconds wallNowNs() noexcept { return wall_->now(); }

 private:
  SimulatedClock(Nanoseconds cycle_ns, double time_scale, WallClock& wall) noexcept;

  Nanoseconds cycle_ns_;
  double time_scale_;
  WallClock* wall_;
  Nanoseconds wall_start_ns_;
  std::uint64_t cycle_ = 0;
};

}  // namespace rlw

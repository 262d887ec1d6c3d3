// rlw/interfaces/i_clock.hpp — IClock: the cell's time, the robot controller's monotonic clock
// (docs/conventions.md, "Time"). For an emulated cell, sleeping advances the simulation: with time_scale 0 as
// fast as possible in lockstep, with 1 in step with the wall clock.
#pragma once

#include "rlw/core/result.hpp"
#include "rlw/core/units.hpp"

namespace rlw {

class IClock {
 public:
  virtual ~IClock() = default;
  /// The controller time now, ns.
  virtual Nanoseconds now() = 0;
  /// Returns when the controller time has reached `t_ns` (at once if it has). kInvalidArgument
  /// for a time more than an hour ahead (a likely unit mistake).
  virtual Status sleepUntil(Nanoseconds t_ns) = 0;
  Status sleepFor(Nanoseconds duration_ns) { return sleepUntil(now() + duration_ns); }
};

}  // namespace rlw

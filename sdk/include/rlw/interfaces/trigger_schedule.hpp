// rlw/interfaces/trigger_schedule.hpp — TriggerSchedule: when the robot controller sends sensor
// triggers (thesis 6.5.1: "the trigger packets can be sent completely independently of the robot
// sample time").
#pragma once

#include "rlw/core/result.hpp"
#include "rlw/core/units.hpp"

namespace rlw {

/// The rates a schedule may have: from one trigger in 100 s to 10 kHz (the Falldorf takes 200 Hz,
/// a 4 ms controller cycle is 250 Hz). Outside them a period in ns no longer fits the controller's
/// arithmetic (a rate of 1e-114 Hz hung the emulated controller: found by the protocol's fuzzer).
inline constexpr double kMinTriggerRateHz = 0.01;
inline constexpr double kMaxTriggerRateHz = 10000.0;
/// The first trigger at most an hour after the schedule is set.
inline constexpr Nanoseconds kMaxTriggerPhaseNs = 3'600'000'000'000;

struct TriggerSchedule {
  bool enabled = false;
  /// Triggers per second; the Falldorf sensor takes at most 200.
  double rate_hz = 200.0;
  /// Offset of the first trigger from the controller time at which the schedule is set, ns.
  Nanoseconds phase_ns = 0;

  /// kInvalidArgument unless the rate is within [kMinTriggerRateHz, kMaxTriggerRateHz] and the
  /// phase within [0, kMaxTriggerPhaseNs].
  Status validate() const noexcept;
};

}  // namespace rlw

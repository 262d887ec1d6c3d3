// rlw/emulator/trigger_route_counters.hpp — TriggerRouteCounters: what the emulated cell's triggers
// met on a real link, when they are routed through one (EmulatedCell::routeTriggers; thesis 6.5.1:
// the controller's UDP trigger datagram to the sensor PC).
#pragma once

#include <cstdint>

#include "rlw/core/units.hpp"

namespace rlw {

struct TriggerRouteCounters {
  /// A duration over the triggers received, ns. All 0 at time_scale 0 (and before the first).
  struct Spread {
    Nanoseconds min_ns = 0;
    Nanoseconds max_ns = 0;
    double mean_ns = 0.0;
    double sd_ns = 0.0;
  };

  std::uint64_t sent = 0;      ///< triggers the controller runtime sent through the route's output
  std::uint64_t received = 0;  ///< triggers read from its input
  /// Triggers not read within EmulatedCell::kRouteWaitNs of real time after the cycle that sent
  /// them, or known lost because a later cycle's came first (lost on the link; one that arrives
  /// later is still taken, and counted in `received`).
  std::uint64_t missing = 0;
  /// Datagrams read that no cycle sent (the sensor PC's half of a split cell: a trigger time
  /// before 0 or after the world step it follows): dropped.
  std::uint64_t foreign = 0;
  /// At a positive time_scale, on the cell's scaled wall clock: from t_T (the trigger's controller
  /// time) to its reading by the sensor PC — the sum of the two below. At time_scale 0 the cell's
  /// model of the datagram's way stands instead, and these are 0.
  Spread latency;
  /// From t_T to the start of the cycle that sent it: a cycle sends the triggers that fell due in
  /// it, and the cell computes a cycle once the wall clock has reached its end.
  Spread cycle_lateness;
  /// From the start of that cycle to the reading: the link itself (the send, the socket, the
  /// read), plus the cycle's computation before the send.
  Spread link;
};

}  // namespace rlw

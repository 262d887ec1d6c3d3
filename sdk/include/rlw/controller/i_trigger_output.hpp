// rlw/controller/i_trigger_output.hpp — ITriggerOutput: where the controller runtime sends the
// sensor's triggers, at the cycle in which each falls due (thesis 6.5.1: the CS8 sends a UDP
// trigger to the sensor PC; the trigger carries its index and its exact controller time).
//
// Called from the runtime's cycle: send must not block or allocate. Implementations: the emulated
// cell's in-process line to its emulated sensor; on a controller, one UDP datagram per trigger to
// the sensor PC (rlw/remote/udp_trigger_output.hpp).
#pragma once

#include "rlw/interfaces/trigger_event.hpp"

namespace rlw {

class ITriggerOutput {
 public:
  virtual ~ITriggerOutput() = default;
  /// One trigger: its index and controller time. A trigger that cannot be sent is lost (the
  /// synchroniser counts what never comes back); send never fails the cycle.
  virtual void send(const TriggerEvent& trigger) noexcept = 0;
};

}  // namespace rlw

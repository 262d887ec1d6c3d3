// rlw/controller/i_trigger_input.hpp — ITriggerInput: the sensor PC's end of the trigger link whose
// controller end is ITriggerOutput (thesis 6.5.1: the CS8 sends one UDP datagram per trigger, the
// sensor PC's Communicator polls its socket for them and starts an acquisition per trigger).
//
// receive() is called from the sensor PC's poll: it must not block or allocate. Implementations: on
// a sensor PC, the UDP socket the triggers arrive on (rlw/remote/udp_trigger_input.hpp); the
// emulated cell reads its triggers through one when they are routed through a real socket
// (EmulatedCell::routeTriggers).
#pragma once

#include <optional>

#include "rlw/core/units.hpp"

#include "rlw/interfaces/trigger_event.hpp"

namespace rlw {

class ITriggerInput {
 public:
  virtual ~ITriggerInput() = default;
  /// The oldest trigger that has arrived and not been read: its index and the controller time t_T
  /// it carries. nullopt when none is waiting (the link's errors and malformed datagrams are the
  /// implementation's to count: a trigger that never arrives is accounted for by its index).
  virtual std::optional<TriggerEvent> receive() noexcept = 0;
  /// When the trigger receive() last returned arrived, on the steady clock (ns since its epoch),
  /// where the input knows it (a UDP socket: the kernel's receive time of the datagram); nullopt
  /// otherwise, and then the time of the reading stands for it.
  virtual std::optional<Nanoseconds> arrivalSteadyNs() const noexcept { return std::nullopt; }
};

}  // namespace rlw

// rlw/controller/process_outputs.hpp — ProcessOutputs: the outputs with which the controller runtime
// switches the process equipment with the path points, every cycle (thesis 2.3: laser on/off
// synchronous with the motion; 2.4.6 the equipment of the path points).
#pragma once

#include "rlw/motion/equipment.hpp"

namespace rlw {

struct ProcessOutputs {
  /// The equipment in effect at this cycle's setpoint: the laser's request and power, process gas,
  /// crossjet.
  Equipment equipment;
  /// The arm moves on a setpoint (the "motion active" signal a laser controller gates its light
  /// with: a path that asks for light at rest gets none).
  bool arm_moving = false;

  friend bool operator==(const ProcessOutputs&, const ProcessOutputs&) = default;
};

}  // namespace rlw

// rlw/interfaces/robot_info.hpp — RobotInfo: what a robot adapter is and what it drives: the arm's
// geometry and limits (RobotSpec) and the controller's cycle time.
#pragma once

#include <string>

#include "rlw/core/units.hpp"
#include "rlw/kinematics/robot_spec.hpp"

namespace rlw {

/// The coarsest encoder step a RobotInfo may report (1e-4 rad, 0.0057°): six such steps at 900 mm
/// are 0.54 mm, ten times the accuracy the thesis' welding needs — no arm coarser than that welds.
inline constexpr double kMaxEncoderResolutionRad = 1e-4;

struct RobotInfo {
  std::string adapter_name;     ///< e.g. "emulator", "staubli_cs8"
  std::string adapter_version;
  RobotSpec spec;               ///< the nominal model the controller uses
  Nanoseconds cycle_time_ns = 4'000'000;  ///< the setpoint cycle (4 ms on the CS8)
  std::size_t trajectory_capacity = 0;    ///< locations the Tool Trajectory Buffer holds
  /// The step of the joint encoders, rad (the measured joints are quantised to it); 0 when the
  /// adapter does not say. The conformance suite's thresholds on measured joints scale with it.
  double encoder_resolution_rad = 0.0;
};

}  // namespace rlw

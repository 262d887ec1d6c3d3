// rlw/emulator/weld_sample.hpp — WeldSample: one 4 ms entry of the emulated laser's weld record:
// where the laser's focal point really was while the laser fired (docs/emulator.md;
// thesis 3.5.4: the actual location from the measured joints through the actual robot model).
#pragma once

#include <Eigen/Core>

#include "rlw/core/units.hpp"

namespace rlw {

struct WeldSample {
  Nanoseconds t_ns = 0;  ///< controller time of the cycle
  /// The actual focal point in the robot base frame B: the origin of T_B_N^a · T_N_L.
  Eigen::Vector3d focal_point_mm = Eigen::Vector3d::Zero();
  /// The direction the beam travels in B: −z of the actual laser tool frame L (docs/conventions.md).
  Eigen::Vector3d beam_direction = -Eigen::Vector3d::UnitZ();
  double power_w = 0.0;  ///< emitted power
  int station = 0;       ///< the work station the beam went to
};

}  // namespace rlw

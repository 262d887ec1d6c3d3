// rlw/calibration/laser_tool_output.hpp — LaserToolOutput: what the laser tool calibration (thesis
// 4.2) gives the combined one (4.4.1, conditions 2–4): the laser tool T_N_L, the camera model
// (c_x, c_y, φ and the optical axis in the image) and the pilot-to-YAG focal offset d.
#pragma once

#include "rlw/calibration/calibration_result.hpp"
#include "rlw/calibration/coaxial_camera_model.hpp"
#include "rlw/core/result.hpp"
#include "rlw/geometry/pose.hpp"

namespace rlw {

struct LaserToolOutput {
  Pose T_N_L;
  CoaxialCameraModel camera;
  double focal_offset_mm = 0.0;  ///< d: T_P_L = Trans(0, 0, d)

  /// The pilot frame T_N_P = T_N_L · Trans(0, 0, −d).
  Pose T_N_P() const noexcept;
};

/// From a converged laser tool calibration; kInvalidArgument for another procedure, one that did
/// not converge, or one without a camera model.
Result<LaserToolOutput> laserToolOutput(const CalibrationResult& laser_tool_result);

}  // namespace rlw

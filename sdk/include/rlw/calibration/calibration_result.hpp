// rlw/calibration/calibration_result.hpp — CalibrationResult: what a tool calibration found, as plain
// values (thesis ch. 4): the transform (T_N_L, T_N_S or T_L_S) and the nominal it started from,
// every iteration's correction, the residuals, whether it converged and, if not, the typed error
// naming the step that failed. The laser tool calibration adds the camera model and the
// pilot-to-YAG focal offset; the sensor tool calibration the poses it used. Saved and loaded by
// rlw/calibration/calibration_file.hpp.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "rlw/calibration/calibration_error.hpp"
#include "rlw/calibration/calibration_iteration.hpp"
#include "rlw/calibration/calibration_procedure.hpp"
#include "rlw/calibration/calibration_residual.hpp"
#include "rlw/calibration/coaxial_camera_model.hpp"
#include "rlw/geometry/pose.hpp"

namespace rlw {

/// One pose of the sensor tool calibration: the flange as the controller's nominal model gives it
/// from the measured joints, and the object as the sensor measured it (eq. 4.62, inverted).
struct CalibrationPoseRecord {
  Pose T_B_N;
  Pose T_S_E;
};

struct CalibrationResult {
  CalibrationProcedure procedure = CalibrationProcedure::kLaserTool;
  std::string implementation;  ///< which implementation ran: "thesis" for the reference procedures
  Pose nominal;   ///< the transform the procedure started from
  Pose estimate;  ///< T_N_L, T_N_S or T_L_S (transformName(procedure))
  std::vector<CalibrationIteration> iterations;
  std::vector<CalibrationResidual> residuals;
  bool converged = false;
  std::optional<CalibrationError> error;  ///< set when not converged

  /// Laser tool: the camera as found (c_x, c_y, φ, the optical axis in the image; 4.2.3).
  std::optional<CoaxialCameraModel> camera;
  /// Laser tool: d of eq. 4.9, T_P_L = Trans(0, 0, d), mm.
  std::optional<double> focal_offset_mm;
  /// Sensor tool: every pose of the last iteration.
  std::vector<CalibrationPoseRecord> poses;

  /// The residual of that name, or nullptr.
  const CalibrationResidual* residual(const std::string& name) const noexcept;
};

}  // namespace rlw

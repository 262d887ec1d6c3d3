// calibration_types.cpp — the names of the calibration's procedures, steps, failures and solvers,
// the camera model's pixel conversions, the shared settings' validation and the laser tool output
// (rlw/calibration/calibration_procedure.hpp, calibration_step.hpp, calibration_error.hpp,
// calibration_result.hpp, coaxial_camera_model.hpp, calibration_motion.hpp, focus_normal_scan.hpp,
// laser_tool_output.hpp, hand_eye.hpp).
#include <cmath>
#include <string>

#include <fmt/format.h>

#include "rlw/calibration/calibration_error.hpp"
#include "rlw/calibration/calibration_motion.hpp"
#include "rlw/calibration/calibration_procedure.hpp"
#include "rlw/calibration/calibration_result.hpp"
#include "rlw/calibration/calibration_step.hpp"
#include "rlw/calibration/coaxial_camera_model.hpp"
#include "rlw/calibration/focus_normal_scan.hpp"
#include "rlw/calibration/hand_eye.hpp"
#include "rlw/calibration/laser_tool_output.hpp"

namespace rlw {

std::string_view toString(CalibrationProcedure procedure) noexcept {
  switch (procedure) {
    case CalibrationProcedure::kLaserTool: return "laser-tool";
    case CalibrationProcedure::kSensorTool: return "sensor-tool";
    case CalibrationProcedure::kCombined: return "combined";
  }
  return "laser-tool";
}

Result<CalibrationProcedure> calibrationProcedureFromName(std::string_view name) {
  for (const CalibrationProcedure p :
       {CalibrationProcedure::kLaserTool, CalibrationProcedure::kSensorTool, CalibrationProcedure::kCombined}) {
    if (name == toString(p)) return p;
  }
  return Error::format(ErrorKind::kInvalidArgument,
                       "unknown calibration procedure '{}'; procedures are laser-tool, sensor-tool, combined", name);
}

std::string_view transformName(CalibrationProcedure procedure) noexcept {
  switch (procedure) {
    case CalibrationProcedure::kLaserTool: return "T_N_L";
    case CalibrationProcedure::kSensorTool: return "T_N_S";
    case CalibrationProcedure::kCombined: return "T_L_S";
  }
  return "T_N_L";
}

std::string_view toString(CalibrationStep step) noexcept {
  switch (step) {
    case CalibrationStep::kSetup: return "setup";
    case CalibrationStep::kOrientation: return "orientation";
    case CalibrationStep::kFocusNormal: return "focus-normal";
    case CalibrationStep::kPosition: return "position";
    case CalibrationStep::kFocalOffset: return "focal-offset";
    case CalibrationStep::kSensorPoses: return "sensor-poses";
    case CalibrationStep::kHandEye: return "hand-eye";
    case CalibrationStep::kCombinedMeasure: return "combined-measure";
  }
  return "setup";
}

std::string_view toString(CalibrationFailure failure) noexcept {
  switch (failure) {
    case CalibrationFailure::kInvalidConfig: return "invalid-config";
    case CalibrationFailure::kCancelled: return "cancelled";
    case CalibrationFailure::kDevice: return "device";
    case CalibrationFailure::kObjectNotInView: return "object-not-in-view";
    case CalibrationFailure::kSpotNotFound: return "spot-not-found";
    case CalibrationFailure::kLineNotFound: return "line-not-found";
    case CalibrationFailure::kDegenerate: return "degenerate";
    case CalibrationFailure::kNoConvergence: return "no-convergence";
  }
  return "device";
}

std::string CalibrationError::describe() const {
  return fmt::format("{}: {}: {}", toString(step), toString(failure), detail.message());
}

const CalibrationResidual* CalibrationResult::residual(const std::string& name) const noexcept {
  for (const CalibrationResidual& r : residuals) {
    if (r.name == name) return &r;
  }
  return nullptr;
}

std::string_view toString(HandEyeSolver solver) noexcept {
  return solver == HandEyeSolver::kFull ? "full" : "translation";
}

Result<HandEyeSolver> handEyeSolverFromName(std::string_view name) {
  if (name == "translation") return HandEyeSolver::kTranslation;
  if (name == "full") return HandEyeSolver::kFull;
  return Error::format(ErrorKind::kInvalidArgument,
                       "unknown hand-eye solver '{}'; solvers are translation (the thesis: the nominal "
                       "rotation kept) and full",
                       name);
}

Eigen::Vector2d CoaxialCameraModel::displacementInPilot(const Eigen::Vector2d& d_px) const noexcept {
  const Eigen::Vector2d c(d_px.x() / c_x_px_per_mm, v_sign * d_px.y() / c_y_px_per_mm);
  const double s = std::sin(phi_rad);
  const double co = std::cos(phi_rad);
  return {co * c.x() - s * c.y(), s * c.x() + co * c.y()};
}

Eigen::Vector2d CoaxialCameraModel::pointInPilot(const Eigen::Vector2d& px) const noexcept {
  return displacementInPilot(px - Eigen::Vector2d(axis_u_px, axis_v_px));
}

Eigen::Vector2d CoaxialCameraModel::pixelOf(const Eigen::Vector2d& p_pilot_mm) const noexcept {
  const double s = std::sin(phi_rad);
  const double co = std::cos(phi_rad);
  const Eigen::Vector2d c(co * p_pilot_mm.x() + s * p_pilot_mm.y(), -s * p_pilot_mm.x() + co * p_pilot_mm.y());
  return {axis_u_px + c_x_px_per_mm * c.x(), axis_v_px + v_sign * c_y_px_per_mm * c.y()};
}

double CoaxialCameraModel::angleInPilot(const Eigen::Vector2d& d_px) const noexcept {
  const Eigen::Vector2d d = displacementInPilot(d_px);
  return std::atan2(d.y(), d.x());
}

Status CalibrationMotion::validate() const noexcept {
  if (Status s = approach.validate(); !s) return s;
  if (Status s = between.validate(); !s) return s;
  if (!(settle_s >= 0.0 && settle_s <= 10.0)) {
    return Error::format(ErrorKind::kInvalidArgument, "motion.settle_s {} is out of range; allowed [0, 10] s",
                         settle_s);
  }
  if (!(move_timeout_s > 0.0 && move_timeout_s <= 600.0)) {
    return Error::format(ErrorKind::kInvalidArgument,
                         "motion.move_timeout_s {} is out of range; allowed (0, 600] s", move_timeout_s);
  }
  return {};
}

Status FocusNormalScan::validate() const noexcept {
  const auto range = [](const char* name, double value, double lo, double hi) -> Status {
    if (value > lo && value <= hi) return {};
    return Error::format(ErrorKind::kInvalidArgument, "focus.{} {} is out of range; allowed ({}, {}]", name,
                         value, lo, hi);
  };
  if (Status s = range("coarse_half_range_mm", coarse_half_range_mm, 0.0, 50.0); !s) return s;
  if (Status s = range("coarse_step_mm", coarse_step_mm, 0.0, coarse_half_range_mm); !s) return s;
  if (Status s = range("fine_half_range_mm", fine_half_range_mm, 0.0, coarse_half_range_mm); !s) return s;
  if (Status s = range("fine_step_mm", fine_step_mm, 0.0, 0.5 * fine_half_range_mm); !s) return s;
  if (max_iterations < 1 || max_iterations > 50) {
    return Error::format(ErrorKind::kInvalidArgument, "focus.max_iterations {} is out of range; allowed 1 to 50",
                         max_iterations);
  }
  if (Status s = range("focus_threshold_mm", focus_threshold_mm, 0.0, 1.0); !s) return s;
  if (Status s = range("normal_threshold_rad", normal_threshold_rad, 0.0, 0.1); !s) return s;
  if (!(std::abs(drift_per_tilt) >= 0.1 && std::abs(drift_per_tilt) <= 10.0)) {
    return Error::format(ErrorKind::kInvalidArgument,
                         "focus.drift_per_tilt {} is out of range; allowed 0.1 to 10 in size (−2: a "
                         "telecentric camera)",
                         drift_per_tilt);
  }
  if (spot_threshold < 1 || spot_threshold > 255) {
    return Error::format(ErrorKind::kInvalidArgument, "focus.spot_threshold {} is out of range; allowed 1 to 255",
                         spot_threshold);
  }
  return {};
}

Pose LaserToolOutput::T_N_P() const noexcept { return T_N_L * Pose::translation(0.0, 0.0, -focal_offset_mm); }

Result<LaserToolOutput> laserToolOutput(const CalibrationResult& laser_tool_result) {
  if (laser_tool_result.procedure != CalibrationProcedure::kLaserTool) {
    return Error::format(ErrorKind::kInvalidArgument, "a {} calibration is not a laser tool calibration",
                         toString(laser_tool_result.procedure));
  }
  if (!laser_tool_result.converged) {
    return Error(ErrorKind::kInvalidArgument, "the laser tool calibration did not converge");
  }
  if (!laser_tool_result.camera) {
    return Error(ErrorKind::kInvalidArgument, "the laser tool calibration has no camera model");
  }
  LaserToolOutput out;
  out.T_N_L = laser_tool_result.estimate;
  out.camera = *laser_tool_result.camera;
  out.focal_offset_mm = laser_tool_result.focal_offset_mm.value_or(0.0);
  return out;
}

}  // namespace rlw

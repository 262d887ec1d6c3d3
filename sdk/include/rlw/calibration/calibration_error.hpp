// rlw/calibration/calibration_error.hpp — CalibrationError: why a tool calibration did not finish,
// as a value: the step that failed, what went wrong there, and the underlying error (thesis ch. 4;
// docs/calibration.md).
#pragma once

#include <string>
#include <string_view>

#include "rlw/calibration/calibration_step.hpp"
#include "rlw/core/error.hpp"

namespace rlw {

enum class CalibrationFailure {
  kInvalidConfig,     ///< a configuration value out of range (nothing was moved)
  kCancelled,         ///< cancelled between two robot moves; the robot is at rest
  kDevice,            ///< the robot, sensor, camera or laser refused or failed a call
  kObjectNotInView,   ///< the sensor's profile does not show the calibration object
  kSpotNotFound,      ///< the camera image shows no spot (pinhole, pilot reflection, weld spot)
  kLineNotFound,      ///< the camera image shows no line source (combined procedure)
  kDegenerate,        ///< the measurements do not determine the unknowns (too few, collinear)
  kNoConvergence,     ///< the step's correction did not fall below its threshold within its iterations
};

/// "invalid-config", "cancelled", "device", "object-not-in-view", "spot-not-found",
/// "line-not-found", "degenerate", "no-convergence".
std::string_view toString(CalibrationFailure failure) noexcept;

struct CalibrationError {
  CalibrationStep step = CalibrationStep::kSetup;
  CalibrationFailure failure = CalibrationFailure::kDevice;
  /// What happened, with the device's own error kind where one failed.
  Error detail{ErrorKind::kInternal, ""};

  /// "position: spot-not-found: no spot brighter than 60 in the image at rotation 3 of 8".
  std::string describe() const;
};

}  // namespace rlw

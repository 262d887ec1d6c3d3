// rlw/calibration/calibration_iteration.hpp — CalibrationIteration: one iteration of one step of a
// tool calibration: the correction it applied and the residual of its fit. It is both what the
// progress callback receives while a procedure runs and what the result keeps (thesis 4.2.4:
// "the orientation correction", "the focus correction after each iteration", "the position
// corrections"; figures 4.8, 4.11, 4.13, 4.14).
#pragma once

#include <string>

#include "rlw/calibration/calibration_step.hpp"

namespace rlw {

struct CalibrationIteration {
  CalibrationStep step = CalibrationStep::kSetup;
  int iteration = 0;  ///< 1, 2, ... within the step
  /// The size of the translation the iteration changed (the tool's position, the focus height), mm.
  double correction_mm = 0.0;
  /// The size of the rotation the iteration changed (the tool's axis, the surface normal), rad.
  double correction_rad = 0.0;
  /// The root mean square residual of the iteration's fit, in residual_unit.
  double residual = 0.0;
  std::string residual_unit;  ///< "px", "mm"
};

}  // namespace rlw

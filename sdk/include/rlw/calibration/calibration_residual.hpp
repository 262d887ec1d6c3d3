// rlw/calibration/calibration_residual.hpp — CalibrationResidual: one figure of how well a tool
// calibration's measurements fit its result, with the threshold the procedure holds it to.
#pragma once

#include <string>

namespace rlw {

struct CalibrationResidual {
  std::string name;  ///< with its unit: "position_fit_rms_mm"
  double value = 0.0;
  double threshold = 0.0;  ///< the procedure's own bound: value <= threshold is expected

  bool withinThreshold() const noexcept { return value <= threshold; }
};

}  // namespace rlw

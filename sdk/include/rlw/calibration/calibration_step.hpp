// rlw/calibration/calibration_step.hpp — CalibrationStep: the steps of the three procedures of thesis
// chapter 4, as progress reports, iteration records and errors name them.
//
//   laser tool (4.2.3): 1 orientation, 2 focus and surface normal, 3 position, 4 pilot-to-YAG offset
//   sensor tool (4.3.3): the poses around the two-edge object, then the hand-eye solution
//   combined (4.4.1): the alignment over the mirror, then the spot, line and profile measurement
#pragma once

#include <string_view>

namespace rlw {

enum class CalibrationStep {
  kSetup,            ///< reading the devices, checking the configuration
  kOrientation,      ///< laser 1: pure translations, eq. 4.15–4.32
  kFocusNormal,      ///< laser 2 (and the combined alignment): spot size and drift over the mirror, 4.33–4.38
  kPosition,         ///< laser 3: pure rotations, eq. 4.39–4.46
  kFocalOffset,      ///< laser 4: spot welds at several heights
  kSensorPoses,      ///< sensor: the object measured from about 13 poses, eq. 4.50–4.62
  kHandEye,          ///< sensor: AX = XB, eq. 4.63–4.69 (Park and Martin)
  kCombinedMeasure,  ///< combined: spot, line and object measured at several head positions, 4.70–4.73
};

/// "setup", "orientation", "focus-normal", "position", "focal-offset", "sensor-poses", "hand-eye",
/// "combined-measure".
std::string_view toString(CalibrationStep step) noexcept;

}  // namespace rlw

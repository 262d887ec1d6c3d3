// rlw/calibration/calibration_setup.hpp — CalibrationSetup: what a cell's owner knows before
// calibrating — the nominal tools from the head's dimensions and where the three calibration
// objects stand — and the reference procedures configured from it (thesis ch. 4). The conformance
// profile Cell.Calibration hands a setup to the implementation under test; `rlw sim calibrate`
// makes the emulated cell's.
#pragma once

#include <memory>
#include <optional>

#include "rlw/calibration/combined_calibration.hpp"
#include "rlw/calibration/combined_object.hpp"
#include "rlw/calibration/hand_eye.hpp"
#include "rlw/calibration/i_calibration.hpp"
#include "rlw/calibration/laser_tool_calibration.hpp"
#include "rlw/calibration/laser_tool_object.hpp"
#include "rlw/calibration/laser_tool_output.hpp"
#include "rlw/calibration/sensor_tool_calibration.hpp"
#include "rlw/calibration/two_edge_object.hpp"
#include "rlw/geometry/pose.hpp"
#include "rlw/job/reference_tools.hpp"

namespace rlw {

struct CalibrationSetup {
  Pose T_N_L_nominal = referenceLaserTool();
  double focal_offset_nominal_mm = 0.0;
  Pose T_N_S_nominal = referenceSensorTool();
  /// The laser tool object (4.2.2), its frame R in B.
  Pose T_B_R_laser;
  LaserToolObject laser_object = LaserToolObject::laserTool();
  /// The two-edge object (4.3.2), its frame E in B.
  Pose T_B_E_sensor;
  TwoEdgeObject sensor_object;
  /// The combined object (4.4.1), its frame R in B.
  Pose T_B_R_combined;
  CombinedObject combined_object;
};

LaserToolCalibrationConfig laserToolConfig(const CalibrationSetup& setup);
SensorToolCalibrationConfig sensorToolConfig(const CalibrationSetup& setup, HandEyeSolver solver);
CombinedCalibrationConfig combinedConfig(const CalibrationSetup& setup, const LaserToolOutput& laser);

/// The thesis' procedure for `procedure`, configured from the setup with its defaults. The
/// combined procedure needs the laser tool calibration's output (kInvalidArgument without it).
Result<std::unique_ptr<ICalibration>> makeReferenceCalibration(CalibrationProcedure procedure,
                                                               const CalibrationSetup& setup,
                                                               HandEyeSolver solver = HandEyeSolver::kTranslation,
                                                               const std::optional<LaserToolOutput>& laser = {});

}  // namespace rlw

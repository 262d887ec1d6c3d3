// rlw/emulator/calibration_experiment.hpp — the tool calibrations of thesis ch. 4 run on a fresh
// emulated calibration cell, and the thesis' experiments with them: the repeatability of 4.2.5
// (ten laser tool calibrations) and the simulations of 4.3.5 (tables 4.4, 4.5: the sensor tool
// calibrated with the object at three places, with each geometric error model of the robot;
// docs/calibration.md).
#pragma once

#include <optional>
#include <vector>

#include "rlw/calibration/calibration_result.hpp"
#include "rlw/calibration/hand_eye.hpp"
#include "rlw/calibration/i_calibration.hpp"
#include "rlw/core/result.hpp"
#include "rlw/emulator/emulated_calibration_cell.hpp"

namespace rlw {

struct CalibrationRun {
  CalibrationResult result;
  /// The truth of the transform the procedure found (T_N_L, T_N_S or T_L_S).
  Pose truth;
  /// For the combined procedure: the laser tool calibration it started from.
  std::optional<CalibrationResult> laser_tool;
  /// Simulated time the calibration took, s; camera images taken.
  double simulated_s = 0.0;
  std::uint64_t images = 0;
};

/// Makes a cell from `config` and runs the reference procedure on it; the combined procedure runs
/// the laser tool calibration first on the same cell (its result: CalibrationRun::laser_tool).
/// kInvalidArgument for a config that does not validate; a procedure that fails is in the result.
Result<CalibrationRun> runReferenceCalibration(CalibrationProcedure procedure,
                                               const EmulatedCalibrationCellConfig& config,
                                               HandEyeSolver solver = HandEyeSolver::kTranslation,
                                               const CalibrationControl& control = {});

/// The three places of the two-edge object in tables 4.4 and 4.5: the default, then turned by −45°
/// and +45° about the vertical at other points of the table ("the calibration object is rotated
/// about 45 degrees on the work table in every experiment").
std::vector<Pose> sensorObjectPlaces();

}  // namespace rlw

// rlw/conformance/cell_calibration_checks.hpp — the checks of the profile Cell.Calibration (thesis
// ch. 4: tool calibration), as plain functions of the parameter (the cell and the implementation
// under test) and the procedure: each asks for the calibrations it needs, which are made on fresh
// cells from the factory and kept for the other checks of the same run (a calibration takes
// simulated minutes), and returns its figures with any problem. The googletest suite
// CellCalibration (cell_calibration_suite.hpp) runs one per test; docs/conformance.md defines
// every figure and threshold.
//
// A figure that needs the truth of a cell that has none, or conditions the cell cannot make (a
// robot without geometric errors), leaves the check not verified (skipped with the reason), never
// passed.
#pragma once

#include "rlw/calibration/calibration_procedure.hpp"
#include "rlw/calibration/calibration_step.hpp"
#include "rlw/conformance/calibration_cell_under_test.hpp"
#include "rlw/conformance/check_outcome.hpp"

namespace rlw::conformance {

/// The seeds of the repeatability check: ten runs.
inline constexpr int kCalibrationRepeats = 10;

/// The profile's convergence thresholds of a step: the last correction must be below them.
struct StepThreshold {
  double correction_mm;
  double correction_deg;
};
StepThreshold convergenceThreshold(CalibrationStep step) noexcept;

/// The profile's thresholds of the ten-run spread and of the error against the truth.
struct ProcedureThresholds {
  double spread_mm;
  double spread_deg;
  double error_mm;
  double error_deg;  ///< negative: the rotation error is reported, not checked
};
ProcedureThresholds procedureThresholds(CalibrationProcedure procedure) noexcept;
/// The combined transform's rotation error in the sensor-ward laser frame (°): there the sensor's
/// place about the beam is the turn of its frame, so a sensor found 5 mm aside at 100 mm from the
/// beam shows as 2.9°. The combined procedure's own repeatability threshold.
inline constexpr double kCombinedRotationErrorDeg = 0.2;

/// Seed 1, the cell's own robot: converged, each iterating step's last correction below the
/// profile's threshold, and the corrections shrinking while above it.
CheckOutcome checkCalibrationConverges(const NamedCalibrationCell& cell, CalibrationProcedure procedure);
/// Seed 1: every residual the calibration reports within the threshold it reports with it.
CheckOutcome checkCalibrationResiduals(const NamedCalibrationCell& cell, CalibrationProcedure procedure);
/// Seeds 1 … 10: all converged, their results within the profile's spread of their mean.
CheckOutcome checkCalibrationRepeats(const NamedCalibrationCell& cell, CalibrationProcedure procedure);
/// Against the truth: the laser and sensor tools without robot errors, the combined transform with
/// and without them.
CheckOutcome checkCalibrationAccuracy(const NamedCalibrationCell& cell, CalibrationProcedure procedure);

}  // namespace rlw::conformance

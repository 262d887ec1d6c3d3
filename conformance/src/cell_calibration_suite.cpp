// cell_calibration_suite.cpp — the tests of the abstract suite CellCalibration, profile
// Cell.Calibration (rlw/conformance/cell_calibration_suite.hpp): four checks for each of the three
// procedures, and the reference implementation.
#include "rlw/conformance/cell_calibration_suite.hpp"

#include <fmt/format.h>

#include "rlw/conformance/cell_calibration_checks.hpp"
#include "rlw/conformance/robot_motion_suite.hpp"

namespace rlw::conformance {

CalibrationImplementation referenceImplementation() {
  return [](CalibrationProcedure procedure, const CalibrationSetup& setup, const std::optional<LaserToolOutput>& laser) {
    return makeReferenceCalibration(procedure, setup, HandEyeSolver::kTranslation, laser);
  };
}

std::string calibrationCellName(const testing::TestParamInfo<NamedCalibrationCell>& info) {
  return fmt::format("{}_{}{}{}", info.param.robot, info.param.implementation, kCellNameSeparator, info.param.sensor);
}

#define RLW_CALIBRATION_CHECKS(Name, procedure)                                                         \
  TEST_P(CellCalibration, Name##Converges) { reportOutcome(checkCalibrationConverges(GetParam(), procedure)); } \
  TEST_P(CellCalibration, Name##Residuals) { reportOutcome(checkCalibrationResiduals(GetParam(), procedure)); } \
  TEST_P(CellCalibration, Name##Repeats) { reportOutcome(checkCalibrationRepeats(GetParam(), procedure)); }     \
  TEST_P(CellCalibration, Name##Accuracy) { reportOutcome(checkCalibrationAccuracy(GetParam(), procedure)); }

RLW_CALIBRATION_CHECKS(LaserTool, CalibrationProcedure::kLaserTool)
RLW_CALIBRATION_CHECKS(SensorTool, CalibrationProcedure::kSensorTool)
RLW_CALIBRATION_CHECKS(Combined, CalibrationProcedure::kCombined)

#undef RLW_CALIBRATION_CHECKS

}  // namespace rlw::conformance

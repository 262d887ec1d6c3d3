// registered_adapters.cpp — the adapters this build certifies: the one file of conformance/ that
// names concrete adapters (docs/architecture.md: conformance depends on sdk and interfaces only, except
// in the registration file). Each instantiates the abstract suites under the adapter's name, which
// `rlw conformance --robot NAME [--sensor NAME]` selects (docs/conformance.md, "Certifying an
// adapter").
#include <memory>

#include "rlw/conformance/cell_calibration_suite.hpp"
#include "rlw/conformance/cell_sync_suite.hpp"
#include "rlw/conformance/cell_tracking_suite.hpp"
#include "rlw/conformance/emulated_cell_under_test.hpp"
#include "rlw/conformance/robot_motion_suite.hpp"
#include "rlw/emulator/emulated_cell.hpp"
#include "rlw/emulator/emulated_test_cell.hpp"

namespace rlw::conformance {
namespace {

// An emulated cell with its defaults — the nominal model, time_scale 0, seed 1 — for an arm.
Result<RobotUnderTest> makeEmulatedCell(const RobotSpec& arm) {
  EmulatedCellConfig config = EmulatedCellConfig::defaults();
  config.robot = arm;
  Result<std::unique_ptr<EmulatedCell>> made = EmulatedCell::create(config);
  if (!made.ok()) return made.error();
  const std::shared_ptr<EmulatedCell> cell(std::move(*made));
  RobotUnderTest robot;
  robot.robot = &cell->robot();
  robot.clock = cell.get();
  robot.press_emergency_stop = [c = cell.get()] {
    c->pressEmergencyStop();
    return Status{};
  };
  robot.owner = cell;
  return robot;
}

// The emulated cell with its emulated sensor over the middle of the first seam of the scene (the
// standard line seam), under the conditions: the mean delay set through the sensor's fixed
// latency, the loss through its faults (rlw/emulator/emulated_test_cell.hpp).
Result<CellUnderTest> makeEmulatedSyncCell(const RobotSpec& arm, const CellConditions& conditions) {
  EmulatedCellConfig config = EmulatedCellConfig::defaults();
  config.robot = arm;
  const Result<EmulatedTestCell> cell = EmulatedTestCell::create(config, {conditions.delay_ms, conditions.loss_fraction});
  if (!cell.ok()) return cell.error();
  return emulatedCellUnderTest(*cell);
}

// The emulated cell of the tracking experiments (EmulatedTestCell::createTracking): the test seam a
// few millimetres off its nominal place, the robot errors and the correction as asked, faults on
// the sensor's results; the truth is the seam of the scene and the weld record.
Result<TrackingCellUnderTest> makeEmulatedTrackingCell(const RobotSpec& arm, const TrackingCellConditions& conditions) {
  const Result<EmulatedTestCell> cell = EmulatedTestCell::createTracking(arm, conditions);
  if (!cell.ok()) return cell.error();
  TrackingCellUnderTest out;
  out.robot = &cell->cell().robot();
  out.sensor = &cell->cell().sensor();
  out.laser = &cell->cell().laser();
  out.clock = &cell->cell();
  out.job = cell->tracking()->job;
  out.reference_config = cell->tracking()->reference_config;
  out.truth.true_seam = cell->tracking()->true_seam;
  out.truth.focal_points = [c = *cell] { return c.focalPoints(); };
  out.owner = cell->shared();
  return out;
}

// The emulated cell set up for calibration (EmulatedTestCell::createCalibration; docs/emulator.md,
// "Calibration"): its own robot is the nominal one; with robot errors, the encoder offsets of
// thesis 4.3.5 (the error model that also turns the tool).
Result<CalibrationCellUnderTest> makeEmulatedCalibrationCell(const RobotSpec& arm,
                                                             const CalibrationConditions& conditions) {
  const Result<EmulatedTestCell> cell = EmulatedTestCell::createCalibration(arm, conditions);
  if (!cell.ok()) return cell.error();
  EmulatedCalibrationCell& calibration = *cell->calibration();
  CalibrationCellUnderTest out;
  out.devices = calibration.devices();
  out.setup = calibration.setup();
  out.truth.T_N_L = calibration.truth().tools.T_N_L;
  out.truth.T_N_S = calibration.truth().tools.T_N_S;
  out.truth.T_L_S = calibration.truth().T_L_S;
  out.key = cell->calibrationKey();
  out.owner = cell->shared();
  return out;
}

}  // namespace

Result<CellUnderTest> emulatedCellUnderTest(const EmulatedTestCell& cell) {
  const Result<Pose> start = cell.sensorStart();
  if (!start.ok()) return Error(ErrorKind::kInternal, start.error().message());
  CellUnderTest out;
  out.robot = &cell.cell().robot();
  out.sensor = &cell.cell().sensor();
  out.clock = &cell.cell();
  out.sensor_tool = cell.sensorTool();
  out.T_B_S_start = *start;
  out.truth.delay_ns = cell.trueDelayNs();
  out.truth.acquisition = [cell](std::uint64_t index) -> std::optional<KnownAcquisition> {
    const std::optional<AcquisitionTruth> a = cell.trueAcquisition(index);
    if (!a) return std::nullopt;
    return KnownAcquisition{a->t_acquisition_ns, a->ideal_features};
  };
  out.truth.results_lost = [cell] { return static_cast<std::size_t>(cell.trueResultsLost()); };
  out.owner = cell.shared();
  return out;
}

INSTANTIATE_TEST_SUITE_P(emulator, CellCalibration,
                         testing::Values(NamedCalibrationCell{"rx90", "thesis", "emulator",
                                                              [](const CalibrationConditions& conditions) {
                                                                return makeEmulatedCalibrationCell(RobotSpec::rx90(),
                                                                                                   conditions);
                                                              },
                                                              referenceImplementation()}),
                         calibrationCellName);

INSTANTIATE_TEST_SUITE_P(
    emulator, RobotMotion,
    testing::Values(NamedRobotFactory{"rx90", [] { return makeEmulatedCell(RobotSpec::rx90()); }},
                    NamedRobotFactory{"rx130", [] { return makeEmulatedCell(RobotSpec::rx130()); }}),
    robotFactoryName);

INSTANTIATE_TEST_SUITE_P(emulator, CellSync,
                         testing::Values(NamedCellFactory{"rx90", "emulator",
                                                          [](const CellConditions& conditions) {
                                                            return makeEmulatedSyncCell(RobotSpec::rx90(),
                                                                                        conditions);
                                                          }}),
                         cellFactoryName);

INSTANTIATE_TEST_SUITE_P(emulator, CellTracking,
                         testing::Values(NamedTrackingCellFactory{"rx90", "emulator", "thesis",
                                                                  [](const TrackingCellConditions& conditions) {
                                                                    return makeEmulatedTrackingCell(RobotSpec::rx90(),
                                                                                                    conditions);
                                                                  },
                                                                  referenceTracker()}),
                         trackingFactoryName);

}  // namespace rlw::conformance

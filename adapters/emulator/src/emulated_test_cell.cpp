// emulated_test_cell.cpp — the emulated cell as a test cell (rlw/emulator/emulated_test_cell.hpp).
#include "rlw/emulator/emulated_test_cell.hpp"

#include "rlw/emulator/tracking_experiment.hpp"

namespace rlw {

Result<EmulatedTestCell> EmulatedTestCell::create(const EmulatedCellConfig& config,
                                                  const TestCellConditions& conditions) {
  EmulatedCellConfig made_config = config;
  if (conditions.delay_ms) {
    if (const Status set = made_config.sensor.timing.setMeanDelayMs(*conditions.delay_ms); !set) {
      return Error(ErrorKind::kUnsupported, set.error().message());
    }
  }
  made_config.sensor.faults.loss_fraction = conditions.loss_fraction;
  Result<std::unique_ptr<EmulatedCell>> made = EmulatedCell::create(made_config);
  if (!made.ok()) return made.error();
  return EmulatedTestCell(std::shared_ptr<EmulatedCell>(std::move(*made)));
}

Result<EmulatedTestCell> EmulatedTestCell::createCalibration(const RobotSpec& arm,
                                                             const CalibrationCellConditions& conditions,
                                                             double time_scale) {
  EmulatedCalibrationCellConfig config;
  config.robot = arm;
  config.seed = conditions.seed;
  config.time_scale = time_scale;
  config.actual_model =
      conditions.robot_errors == RobotErrors::kPresent ? ActualModelKind::kEncoderOffsets : ActualModelKind::kNominal;
  Result<std::unique_ptr<EmulatedCalibrationCell>> made = EmulatedCalibrationCell::create(config);
  if (!made.ok()) return made.error();
  const std::shared_ptr<EmulatedCalibrationCell> calibration(std::move(*made));
  EmulatedTestCell out(std::shared_ptr<EmulatedCell>(calibration, &calibration->cell()));
  out.calibration_ = calibration;
  out.calibration_key_ = std::string(arm.name) + " " + std::string(toString(config.actual_model)) + " seed " +
                         std::to_string(conditions.seed);
  return out;
}

Result<EmulatedTestCell> EmulatedTestCell::createTracking(const RobotSpec& arm,
                                                          const TrackingCellConditions& conditions,
                                                          double time_scale) {
  if (conditions.seam != StandardSeam::kLine && conditions.seam != StandardSeam::kCurvedSine) {
    return Error(ErrorKind::kUnsupported, "the emulated tracking cell offers the line and the curved sine");
  }
  TrackingExperiment experiment = TrackingExperiment::make(conditions.seam, TrackingMode::kRealTimeTrack);
  experiment.robot_errors = conditions.robot_errors;
  experiment.compensate = conditions.compensate;
  EmulatedCellConfig config = experiment.cellConfig();
  config.robot = arm;
  config.time_scale = time_scale;
  config.sensor.faults.reorder_fraction = conditions.reorder_fraction;
  config.sensor.faults.loss_fraction = conditions.loss_fraction;
  Result<std::unique_ptr<EmulatedCell>> made = EmulatedCell::create(config);
  if (!made.ok()) return made.error();
  EmulatedTestCell out{std::shared_ptr<EmulatedCell>(std::move(*made))};
  out.tracking_ = std::make_shared<const TrackingTestCellKnowledge>(
      TrackingTestCellKnowledge{experiment.job(), experiment.tracker, out.cell_->config().seams.front()});
  return out;
}

std::vector<FocalSample> EmulatedTestCell::focalPoints() const {
  std::vector<FocalSample> focal;
  for (const WeldSample& w : cell_->weldRecord()) focal.push_back({w.t_ns, w.focal_point_mm});
  return focal;
}

Tool EmulatedTestCell::sensorTool() const { return Tool{"sensor", cell_->config().T_N_S}; }

Result<Pose> EmulatedTestCell::sensorStart() const { return cell_->firstSeamMidpoint(); }

Nanoseconds EmulatedTestCell::trueDelayNs() const noexcept { return cell_->config().sensor.timing.meanDelayNs(); }

std::optional<AcquisitionTruth> EmulatedTestCell::trueAcquisition(std::uint64_t index) const {
  return cell_->latestAcquisition(index);
}

std::uint64_t EmulatedTestCell::trueResultsLost() const {
  return static_cast<std::uint64_t>(cell_->sensor().counters().lost);
}

}  // namespace rlw

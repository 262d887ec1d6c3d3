// emulated_served_cell.cpp — the emulated cell served with its test-cell controls
// (emulated_served_cell.hpp).
#include "emulated_served_cell.hpp"

namespace rlw::cli {

Result<std::unique_ptr<EmulatedServedCell>> EmulatedServedCell::create(const EmulatedCellConfig& config) {
  Result<EmulatedTestCell> cell = EmulatedTestCell::create(config, {std::nullopt, config.sensor.faults.loss_fraction});
  if (!cell.ok()) return cell.error();
  return std::unique_ptr<EmulatedServedCell>(new EmulatedServedCell(config, std::move(*cell)));
}

Status EmulatedServedCell::reset(const remote::CellSetup& setup) {
  Result<EmulatedTestCell> fresh = EmulatedTestCell::create(config_, {setup.delay_ms, setup.loss_fraction});
  if (!fresh.ok()) return Error(ErrorKind::kUnsupported, fresh.error().message());
  cell_ = std::move(*fresh);
  return {};
}

Status EmulatedServedCell::pressEmergencyStop() {
  cell_.cell().pressEmergencyStop();
  return {};
}

Result<std::optional<Nanoseconds>> EmulatedServedCell::trueDelayNs() {
  return std::optional<Nanoseconds>(cell_.trueDelayNs());
}

Result<std::optional<remote::TrueAcquisition>> EmulatedServedCell::trueAcquisition(std::uint64_t index) {
  const std::optional<AcquisitionTruth> a = cell_.trueAcquisition(index);
  if (!a) return std::optional<remote::TrueAcquisition>();
  return std::optional<remote::TrueAcquisition>(remote::TrueAcquisition{a->t_acquisition_ns, a->ideal_features});
}

Result<std::uint64_t> EmulatedServedCell::trueResultsLost() { return cell_.trueResultsLost(); }

Result<remote::SeamStart> EmulatedServedCell::seamStart() {
  const Result<Pose> start = cell_.sensorStart();
  if (!start.ok()) return Error(ErrorKind::kUnsupported, start.error().message());
  return remote::SeamStart{cell_.sensorTool(), *start};
}

ICamera* EmulatedServedCell::camera() {
  return cell_.calibration() != nullptr ? &cell_.calibration()->camera() : nullptr;
}

Status EmulatedServedCell::resetForCalibration(const CalibrationCellConditions& conditions) {
  Result<EmulatedTestCell> fresh = EmulatedTestCell::createCalibration(config_.robot, conditions, config_.time_scale);
  if (!fresh.ok()) return fresh.error();
  cell_ = std::move(*fresh);
  return {};
}

Result<remote::CalibrationCellKnowledge> EmulatedServedCell::calibrationCell() {
  const EmulatedCalibrationCell* calibration = cell_.calibration();
  if (calibration == nullptr) {
    return Error(ErrorKind::kUnsupported, "the cell is not a calibration cell: reset it for calibration first");
  }
  const CalibrationTruth& truth = calibration->truth();
  return remote::CalibrationCellKnowledge{calibration->setup(), truth.tools.T_N_L, truth.tools.T_N_S, truth.T_L_S,
                                          cell_.calibrationKey()};
}

Status EmulatedServedCell::resetForTracking(const TrackingCellConditions& conditions) {
  Result<EmulatedTestCell> fresh = EmulatedTestCell::createTracking(config_.robot, conditions, config_.time_scale);
  if (!fresh.ok()) return fresh.error();
  cell_ = std::move(*fresh);
  return {};
}

Result<remote::TrackingCellKnowledge> EmulatedServedCell::trackingCell() {
  const TrackingTestCellKnowledge* tracking = cell_.tracking();
  if (tracking == nullptr) {
    return Error(ErrorKind::kUnsupported, "the cell is not a tracking cell: reset it for tracking first");
  }
  return remote::TrackingCellKnowledge{tracking->job, tracking->reference_config, tracking->true_seam};
}

Result<std::vector<FocalSample>> EmulatedServedCell::trueFocalPoints() { return cell_.focalPoints(); }

}  // namespace rlw::cli

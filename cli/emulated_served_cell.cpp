// emulated_served_cell.cpp — the emulated cell served with its test-cell controls, whole or one
// half of a cell split over two processes (emulated_served_cell.hpp).
#include "emulated_served_cell.hpp"

namespace rlw::cli {
namespace {

TestCellConditions initialConditions(const EmulatedCellConfig& config) {
  return {std::nullopt, config.sensor.faults.loss_fraction};
}

}  // namespace

Status EmulatedServedCell::WorldLink::follow(const remote::WorldStep& step) {
  const Result<Nanoseconds> now = sensor_pc_->followWorld(step);
  if (now.ok() == failing_ && log_) {
    log_(now.ok() ? std::string("the sensor PC's half follows the world again")
                  : "the sensor PC's half does not follow the world (" + now.error().describe() +
                        "): its images miss the cycles from " +
                        std::to_string(step.cycles.empty() ? 0 : step.cycles.front().t0_ns) + " ns on");
  }
  failing_ = !now.ok();
  if (!now.ok()) {
    ++failed_;
    last_error_ = now.error().describe();
  }
  return now.ok() ? Status{} : Status(now.error());
}

Result<std::unique_ptr<EmulatedServedCell>> EmulatedServedCell::create(const EmulatedCellConfig& config, Half half,
                                                                       const Links& links) {
  if (half == Half::kRobot && (links.trigger_output == nullptr || links.sensor_pc == nullptr)) {
    return Error(ErrorKind::kInvalidArgument,
                 "the robot's half of a split cell needs the trigger output and the sensor PC's half");
  }
  if (half == Half::kSensorPc && links.trigger_input == nullptr) {
    return Error(ErrorKind::kInvalidArgument, "the sensor PC's half of a split cell needs the trigger input");
  }
  Result<EmulatedTestCell> cell = EmulatedTestCell::create(config, initialConditions(config));
  if (!cell.ok()) return cell.error();
  if (half == Half::kRobot) {
    // The sensor PC's half may hold another session's cell: a fresh one, then the same cell?
    const TestCellConditions initial = initialConditions(config);
    if (const Status s = links.sensor_pc->reset({initial.delay_ms, initial.loss_fraction}); !s.ok()) return s.error();
    remote::WorldStep hello;
    hello.cell_key = cell->cell().worldKey();
    if (const Result<Nanoseconds> t = links.sensor_pc->followWorld(hello); !t.ok()) return t.error();
  }
  std::unique_ptr<EmulatedServedCell> served(new EmulatedServedCell(config, half, links, std::move(*cell)));
  if (const Status s = served->split(served->cell_); !s.ok()) return s.error();
  return served;
}

Status EmulatedServedCell::split(EmulatedTestCell& fresh) {
  switch (half_) {
    case Half::kWhole:
      return {};
    case Half::kRobot:
      fresh.cell().sendWorldThrough(*links_.trigger_output, world_);
      return {};
    case Half::kSensorPc:
      return fresh.cell().followWorldFrom(*links_.trigger_input);
  }
  return {};
}

template <typename Forward>
Status EmulatedServedCell::adopt(Result<EmulatedTestCell> fresh, Forward forward) {
  if (!fresh.ok()) return fresh.error();
  // The sensor PC's half first: the robot's half's cycles go to it from time 0 on (in real time
  // the fresh cell's clock is already running).
  if (half_ == Half::kRobot) {
    if (const Status s = forward(*links_.sensor_pc); !s.ok()) return s;
  }
  if (const Status s = split(*fresh); !s.ok()) return s;
  if (half_ == Half::kSensorPc) {
    const TriggerRouteCounters c = cell_.cell().triggerRouteCounters();
    earlier_route_.sent += c.sent;
    earlier_route_.received += c.received;
    earlier_route_.missing += c.missing;
    earlier_route_.foreign += c.foreign;
  }
  cell_ = std::move(*fresh);
  return {};
}

TriggerRouteCounters EmulatedServedCell::triggerRoute() {
  TriggerRouteCounters c = cell_.cell().triggerRouteCounters();  // the spreads: this cell's
  c.sent += earlier_route_.sent;
  c.received += earlier_route_.received;
  c.missing += earlier_route_.missing;
  c.foreign += earlier_route_.foreign;
  return c;
}

Status EmulatedServedCell::reset(const remote::CellSetup& setup) {
  Result<EmulatedTestCell> fresh = EmulatedTestCell::create(config_, {setup.delay_ms, setup.loss_fraction});
  if (!fresh.ok()) return Error(ErrorKind::kUnsupported, fresh.error().message());
  return adopt(std::move(fresh), [&](remote::RemoteCellControl& other) { return other.reset(setup); });
}

Status EmulatedServedCell::pressEmergencyStop() {
  cell_.cell().pressEmergencyStop();
  return {};
}

Result<std::optional<Nanoseconds>> EmulatedServedCell::trueDelayNs() {
  return std::optional<Nanoseconds>(cell_.trueDelayNs());
}

Result<std::optional<remote::TrueAcquisition>> EmulatedServedCell::trueAcquisition(std::uint64_t index) {
  // The images are the sensor PC's.
  if (half_ == Half::kRobot) return links_.sensor_pc->trueAcquisition(index);
  const std::optional<AcquisitionTruth> a = cell_.trueAcquisition(index);
  if (!a) return std::optional<remote::TrueAcquisition>();
  return std::optional<remote::TrueAcquisition>(remote::TrueAcquisition{a->t_acquisition_ns, a->ideal_features});
}

Result<std::uint64_t> EmulatedServedCell::trueResultsLost() {
  if (half_ == Half::kRobot) return links_.sensor_pc->trueResultsLost();
  return cell_.trueResultsLost();
}

Result<remote::SeamStart> EmulatedServedCell::seamStart() {
  const Result<Pose> start = cell_.sensorStart();
  if (!start.ok()) return Error(ErrorKind::kUnsupported, start.error().message());
  return remote::SeamStart{cell_.sensorTool(), *start};
}

ICamera* EmulatedServedCell::camera() {
  if (half_ == Half::kSensorPc) return nullptr;
  return cell_.calibration() != nullptr ? &cell_.calibration()->camera() : nullptr;
}

Status EmulatedServedCell::resetForCalibration(const CalibrationCellConditions& conditions) {
  return adopt(EmulatedTestCell::createCalibration(config_.robot, conditions, config_.time_scale),
               [&](remote::RemoteCellControl& other) { return other.resetForCalibration(conditions); });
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
  return adopt(EmulatedTestCell::createTracking(config_.robot, conditions, config_.time_scale),
               [&](remote::RemoteCellControl& other) { return other.resetForTracking(conditions); });
}

Result<remote::TrackingCellKnowledge> EmulatedServedCell::trackingCell() {
  const TrackingTestCellKnowledge* tracking = cell_.tracking();
  if (tracking == nullptr) {
    return Error(ErrorKind::kUnsupported, "the cell is not a tracking cell: reset it for tracking first");
  }
  return remote::TrackingCellKnowledge{tracking->job, tracking->reference_config, tracking->true_seam};
}

Result<std::vector<FocalSample>> EmulatedServedCell::trueFocalPoints() { return cell_.focalPoints(); }

Result<Nanoseconds> EmulatedServedCell::followWorld(const remote::WorldStep& step) {
  if (half_ != Half::kSensorPc) return ServedCell::followWorld(step);
  return cell_.cell().followWorld(step);
}

}  // namespace rlw::cli

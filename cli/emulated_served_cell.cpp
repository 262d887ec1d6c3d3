// emulated_served_cell.cpp — the emulated cell served with its test-cell controls
// (emulated_served_cell.hpp).
#include "emulated_served_cell.hpp"

namespace rlw::cli {

Result<std::unique_ptr<EmulatedServedCell>> EmulatedServedCell::create(const EmulatedCellConfig& config) {
  Result<std::unique_ptr<EmulatedCell>> cell = EmulatedCell::create(config);
  if (!cell.ok()) return cell.error();
  return std::unique_ptr<EmulatedServedCell>(new EmulatedServedCell(config, std::move(*cell)));
}

Status EmulatedServedCell::reset(const remote::CellSetup& setup) {
  EmulatedCellConfig config = config_;
  if (setup.delay_ms) {
    if (const Status set = config.sensor.timing.setMeanDelayMs(*setup.delay_ms); !set) {
      return Error(ErrorKind::kUnsupported, set.error().message());
    }
  }
  config.sensor.faults.loss_fraction = setup.loss_fraction;
  Result<std::unique_ptr<EmulatedCell>> fresh = EmulatedCell::create(config);
  if (!fresh.ok()) return Error(ErrorKind::kUnsupported, fresh.error().message());
  cell_ = std::move(*fresh);
  return {};
}

Status EmulatedServedCell::pressEmergencyStop() {
  cell_->pressEmergencyStop();
  return {};
}

Result<std::optional<Nanoseconds>> EmulatedServedCell::trueDelayNs() {
  return std::optional<Nanoseconds>(cell_->config().sensor.timing.meanDelayNs());
}

Result<std::optional<remote::TrueAcquisition>> EmulatedServedCell::trueAcquisition(std::uint64_t index) {
  const std::optional<AcquisitionTruth> a = cell_->latestAcquisition(index);
  if (!a) return std::optional<remote::TrueAcquisition>();
  return std::optional<remote::TrueAcquisition>(remote::TrueAcquisition{a->t_acquisition_ns, a->ideal_features});
}

Result<std::uint64_t> EmulatedServedCell::trueResultsLost() {
  return static_cast<std::uint64_t>(cell_->sensor().counters().lost);
}

Result<remote::SeamStart> EmulatedServedCell::seamStart() {
  const Result<Pose> start = cell_->firstSeamMidpoint();
  if (!start.ok()) return Error(ErrorKind::kUnsupported, start.error().message());
  return remote::SeamStart{Tool{"sensor", cell_->config().T_N_S}, *start};
}

}  // namespace rlw::cli

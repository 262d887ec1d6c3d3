// emulated_test_cell.cpp — the emulated cell as a test cell (rlw/emulator/emulated_test_cell.hpp).
#include "rlw/emulator/emulated_test_cell.hpp"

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

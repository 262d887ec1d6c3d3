// emulated_served_cell.hpp — the emulated cell as `rlw serve` serves it (docs/protocol.md): a
// remote::ServedCell over the emulator's test cell (rlw/emulator/emulated_test_cell.hpp, the one
// factory of the cells the conformance adapter "emulator" certifies in process), with its controls
// — a fresh cell under the conditions a conformance check asks for (a sync cell with the sensor's
// delay and loss, a calibration cell, a tracking cell), the emergency-stop button, the truth, the
// seam to start the sine experiment on, what the host of a calibration or tracking cell knows.
#pragma once

#include <memory>

#include "rlw/emulator/emulated_cell.hpp"
#include "rlw/emulator/emulated_test_cell.hpp"
#include "rlw/remote/served_cell.hpp"

namespace rlw::cli {

class EmulatedServedCell final : public remote::ServedCell {
 public:
  /// Cells made from `config` (its time_scale: 0 for lockstep, 1 for realtime; its robot is the arm
  /// of the calibration and tracking cells too). The config's errors.
  static Result<std::unique_ptr<EmulatedServedCell>> create(const EmulatedCellConfig& config);

  std::string name() const override { return "emulator"; }
  IRobot* robot() override { return &cell_.cell().robot(); }
  ILaser* laser() override { return &cell_.cell().laser(); }
  IClock* clock() override { return &cell_.cell(); }
  /// The coaxial camera of a calibration cell; none otherwise.
  ICamera* camera() override;
  ISensor* sensor() override { return &cell_.cell().sensor(); }

  bool offersCellControl() const override { return true; }
  /// A fresh cell from the config with the setup's delay (through the sensor's fixed latency) and
  /// loss; kUnsupported for a delay the emulated sensor cannot have (nothing changes then).
  Status reset(const remote::CellSetup& setup) override;
  Status pressEmergencyStop() override;
  Result<std::optional<Nanoseconds>> trueDelayNs() override;
  Result<std::optional<remote::TrueAcquisition>> trueAcquisition(std::uint64_t index) override;
  Result<std::uint64_t> trueResultsLost() override;
  Result<remote::SeamStart> seamStart() override;
  /// EmulatedTestCell::createCalibration of the config's arm; kCellsOwn is the nominal robot.
  Status resetForCalibration(const CalibrationCellConditions& conditions) override;
  Result<remote::CalibrationCellKnowledge> calibrationCell() override;
  /// EmulatedTestCell::createTracking of the config's arm (the line and the curved sine).
  Status resetForTracking(const TrackingCellConditions& conditions) override;
  Result<remote::TrackingCellKnowledge> trackingCell() override;
  Result<std::vector<FocalSample>> trueFocalPoints() override;

  EmulatedCell& cell() noexcept { return cell_.cell(); }

 private:
  EmulatedServedCell(const EmulatedCellConfig& config, EmulatedTestCell cell)
      : config_(config), cell_(std::move(cell)) {}

  EmulatedCellConfig config_;
  EmulatedTestCell cell_;
};

}  // namespace rlw::cli

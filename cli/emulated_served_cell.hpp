// emulated_served_cell.hpp — the emulated cell as `rlw serve` serves it (docs/protocol.md): a
// remote::ServedCell over the emulator's test cell (rlw/emulator/emulated_test_cell.hpp, the one
// factory of the cells the conformance adapter "emulator" certifies in process), with its controls
// — a fresh cell under the conditions a conformance check asks for (a sync cell with the sensor's
// delay and loss, a calibration cell, a tracking cell), the emergency-stop button, the truth, the
// seam to start the sine experiment on, what the host of a calibration or tracking cell knows.
//
// Whole, or one half of a cell split over two processes (docs/emulator.md, "A cell in two
// processes"): the robot's half (`--robot-only`: the controller runtime, the laser, the camera, the
// clock) sends its triggers as datagrams and its world to the sensor PC's half and forwards to it
// every fresh cell and the sensor's truth; the sensor PC's half (`--sensor-only`: the sensor PC's
// runtime) follows that world. Both halves make every cell from the same factories, so a split cell
// gives the figures of the whole one.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <string_view>

#include "rlw/controller/i_trigger_input.hpp"
#include "rlw/controller/i_trigger_output.hpp"
#include "rlw/emulator/emulated_cell.hpp"
#include "rlw/emulator/emulated_test_cell.hpp"
#include "rlw/emulator/i_world_link.hpp"
#include "rlw/remote/remote_cell_control.hpp"
#include "rlw/remote/served_cell.hpp"

namespace rlw::cli {

class EmulatedServedCell final : public remote::ServedCell {
 public:
  /// What this process serves of the cell.
  enum class Half { kWhole, kRobot, kSensorPc };
  /// A half's links to the other half; they must outlive the served cell.
  struct Links {
    ITriggerOutput* trigger_output = nullptr;        ///< kRobot: the trigger datagrams to the sensor PC
    remote::RemoteCellControl* sensor_pc = nullptr;  ///< kRobot: the sensor PC's half's world port
    ITriggerInput* trigger_input = nullptr;          ///< kSensorPc: the socket the triggers arrive on
    /// kRobot: told when the world steps start failing and when they work again (a log line).
    std::function<void(std::string_view)> log;
  };

  /// Cells made from `config` (its time_scale: 0 for lockstep, 1 for realtime — 0 for the sensor
  /// PC's half, which keeps the robot's time; its robot is the arm of the calibration and tracking
  /// cells too). The config's errors; kInvalidArgument for a half without its links. The robot's
  /// half first makes the sensor PC's half a fresh cell and checks that it is the same cell (the
  /// other half's errors, kInvalidArgument naming both cells when they differ).
  static Result<std::unique_ptr<EmulatedServedCell>> create(const EmulatedCellConfig& config, Half half,
                                                            const Links& links);
  /// The whole cell.
  static Result<std::unique_ptr<EmulatedServedCell>> create(const EmulatedCellConfig& config) {
    return create(config, Half::kWhole, Links());
  }

  std::string name() const override { return "emulator"; }
  IRobot* robot() override { return half_ == Half::kSensorPc ? nullptr : &cell_.cell().robot(); }
  ILaser* laser() override { return half_ == Half::kSensorPc ? nullptr : &cell_.cell().laser(); }
  IClock* clock() override { return half_ == Half::kSensorPc ? nullptr : &cell_.cell(); }
  /// The coaxial camera of a calibration cell; none otherwise.
  ICamera* camera() override;
  ISensor* sensor() override { return half_ == Half::kRobot ? nullptr : &cell_.cell().sensor(); }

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
  /// The sensor PC's half: EmulatedCell::followWorld.
  Result<Nanoseconds> followWorld(const remote::WorldStep& step) override;

  EmulatedCell& cell() noexcept { return cell_.cell(); }
  /// The robot's half: the world steps that failed since it was made, over every cell, and the
  /// last one's error.
  std::uint64_t worldStepsFailed() const noexcept { return world_.failed(); }
  const std::string& lastWorldError() const noexcept { return world_.lastError(); }
  /// The sensor PC's half: the route's counters summed over every cell it has made.
  TriggerRouteCounters triggerRoute();

 private:
  /// The robot's half's world link: the sensor PC's half's world port.
  class WorldLink final : public IWorldLink {
   public:
    WorldLink(remote::RemoteCellControl* sensor_pc, std::function<void(std::string_view)> log)
        : sensor_pc_(sensor_pc), log_(std::move(log)) {}
    Status follow(const remote::WorldStep& step) override;
    std::uint64_t failed() const noexcept { return failed_; }
    const std::string& lastError() const noexcept { return last_error_; }

   private:
    remote::RemoteCellControl* sensor_pc_;
    std::function<void(std::string_view)> log_;
    bool failing_ = false;
    std::uint64_t failed_ = 0;
    std::string last_error_;
  };

  EmulatedServedCell(const EmulatedCellConfig& config, Half half, const Links& links, EmulatedTestCell cell)
      : config_(config), half_(half), links_(links), world_(links.sensor_pc, links.log), cell_(std::move(cell)) {}
  /// Links a fresh cell to the other half (a no-op for the whole cell); the sensor PC's half's errors.
  Status split(EmulatedTestCell& fresh);
  /// Makes `fresh` the cell: the robot's half after the sensor PC's half has made the same one by
  /// `forward` (nothing changes when it cannot).
  template <typename Forward>
  Status adopt(Result<EmulatedTestCell> fresh, Forward forward);

  EmulatedCellConfig config_;
  Half half_;
  Links links_;
  WorldLink world_;
  EmulatedTestCell cell_;
  TriggerRouteCounters earlier_route_;  ///< the sensor PC's half: the counts of the cells before
};

}  // namespace rlw::cli

// rlw/emulator/emulated_robot.hpp — EmulatedRobot: the emulated cell's robot arm and controller, an
// IRobot (thesis 2.4.1 the CS8 joint control structure, 3.5.4 the robot controller model, 6.3
// trajectory-based control, 6.5.1 the joint buffer and the triggers).
//
// It is the controller runtime a real controller runs (rlw/controller/controller_runtime.hpp: the
// setpoint generator, the joint and trigger streams, power and emergency stop, the IGM correction
// of EmulatedCellConfig::identified_model) over the emulated joint level (EmulatedJointPort: joint
// controller, elastic links, encoders, brakes), its triggers on the cell's in-process line to the
// emulated sensor. Every call first catches the cell's simulation up to the wall clock
// (SimulatedClock), then is the runtime's. A call that fails changes nothing. Not thread-safe: one
// host thread drives a cell.
#pragma once

#include <cstddef>
#include <memory>
#include <span>

#include "rlw/controller/controller_runtime.hpp"
#include "rlw/emulator/emulated_cell_config.hpp"
#include "rlw/emulator/emulated_joint_port.hpp"
#include "rlw/interfaces/i_robot.hpp"

namespace rlw {

class EmulatedCell;
namespace emulator_detail {
class InProcessTriggerLine;
}  // namespace emulator_detail

/// The controller runtime's configuration for a cell's config: the adapter "emulator", the arm,
/// the generator, the IGM correction, the encoder step and the stream sizes.
ControllerConfig emulatedControllerConfig(const EmulatedCellConfig& config);

class EmulatedRobot final : public IRobot {
 public:
  static constexpr double kMaxTriggerRateHz = ::rlw::kMaxTriggerRateHz;  // the SDK's bound (trigger_schedule.hpp)

  ~EmulatedRobot() override;
  EmulatedRobot(const EmulatedRobot&) = delete;
  EmulatedRobot& operator=(const EmulatedRobot&) = delete;

  Result<RobotInfo> info() override;
  Result<RobotStatus> status() override;
  Result<JointVector> here() override;
  Result<Pose> here(const Tool& tool, const Frame& frame) override;
  Status enablePower() override;
  Status disablePower() override;
  Status moveJ(const JointVector& target_rad, const JointMotion& motion) override;
  Status moveJ(const Pose& T_F_T, const Tool& tool, const Frame& frame, const JointMotion& motion) override;
  Status moveL(const Pose& T_F_T, const Tool& tool, const Frame& frame,
               const MotionDescriptor& motion) override;
  Status startTrajectory(const Tool& tool, const Frame& frame, std::span<const PathPoint> points) override;
  Status appendTrajectory(std::span<const PathPoint> points) override;
  /// The sine motion of thesis 6.5.2 (MotionController::oscillate), refused like every motion
  /// without power or with the emergency stop engaged.
  Status oscillate(const Tool& tool, const Frame& frame, const OscillationMove& move) override;
  Status stop() override;
  Result<std::size_t> drainJointSamples(std::span<JointSample> out) override;
  Status setTriggerSchedule(const TriggerSchedule& schedule) override;
  Result<std::size_t> drainTriggerEvents(std::span<TriggerEvent> out) override;

 private:
  friend class EmulatedCell;
  /// The errors of ControllerRuntime::create.
  static Result<std::unique_ptr<EmulatedRobot>> create(EmulatedCell& cell, const EmulatedCellConfig& config);
  EmulatedRobot(EmulatedCell& cell, const EmulatedCellConfig& config);

  // The cell's side.
  /// One controller cycle ending at controller time `t_end_ns`; returns its setpoint.
  Setpoint step(Nanoseconds t_end_ns) noexcept;
  void setEmergencyStop(bool engaged) noexcept;
  const EmulatedJointPort& jointPort() const noexcept { return port_; }
  /// The triggers sent in the last cycle, in order.
  std::span<const TriggerEvent> cycleTriggers() const noexcept;

  EmulatedCell* cell_;
  EmulatedJointPort port_;
  std::unique_ptr<emulator_detail::InProcessTriggerLine> trigger_line_;
  std::unique_ptr<ControllerRuntime> runtime_;
};

}  // namespace rlw

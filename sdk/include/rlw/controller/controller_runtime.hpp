// rlw/controller/controller_runtime.hpp — ControllerRuntime: the program a robot controller runs
// for RLW, an IRobot over the controller's joint level (thesis 2.4.3 RobotSocket, 6.3
// trajectory-based control, 6.5.1 the joint buffer and the triggers).
//
// Not tied to a make of controller: it runs on any controller with joint-level access at a fixed
// cycle (IJointPort), the Stäubli CS8 (adapters/staubli_cs8) and the emulated cell
// (adapters/emulator) among them. Each cycle (cycle(t), called by the binding at the controller's
// period):
//   1. the setpoint generator (MotionController::cycle) gives the joint setpoint q_d, q̇_d for the
//      end of the cycle and the equipment in effect; with an identified model, corrected to first
//      order (thesis 7.2);
//   2. the setpoint goes to the drives (IJointPort::writeSetpoint), which follow it with power and
//      hold the brakes without;
//   3. the encoders are read (readEncoders) and a JointSample (t, cycle, q_d, q̇_d, q_m, q̇_m)
//      enters the joint stream, a fixed-capacity ring that drops (and counts) its oldest sample
//      when full: every cycle, moving or not;
//   4. the equipment goes to the process outputs (writeProcessOutputs);
//   5. the triggers due in the cycle go to the trigger output (ITriggerOutput) and enter the
//      trigger stream, stamped with their exact controller times: phase and rate of the
//      TriggerSchedule, independent of the cycle;
//   6. a power-down under way ends once the generator rests and the drives report the power off.
// Power: motion (oscillate included) is refused without it (kRefused). disablePower while moving
// stops on the emergency ramp (StopReason kPowerLost); the emergency stop (the port's input, read at
// every cycle and every call) stops on the emergency ramp too (kEmergencyStop). In both cases the
// power is switched off once the generator is at rest (IJointPort::switchPowerOff); enablePower is
// refused while the emergency stop is engaged.
// The cycle allocates nothing and its work is bounded (at most kMaxTriggerRateHz triggers a
// cycle). A call that fails changes nothing. Not thread-safe: the binding serialises the cycle and
// the IRobot calls (one lock, held briefly by the calls).
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>

#include "rlw/controller/controller_config.hpp"
#include "rlw/controller/i_joint_port.hpp"
#include "rlw/controller/i_trigger_output.hpp"
#include "rlw/core/fixed_ring.hpp"
#include "rlw/interfaces/i_robot.hpp"
#include "rlw/kinematics/first_order_igm_correction.hpp"
#include "rlw/motion/motion_controller.hpp"
#include "rlw/motion/setpoint.hpp"

namespace rlw {

class ControllerRuntime final : public IRobot {
 public:
  /// A runtime at controller time 0, the generator at rest where the drives hold the arm
  /// (IJointPort::heldPosition), power off. kInvalidArgument when the config does not validate;
  /// the errors of the IGM correction (an identified model that cannot correct the held position).
  /// `port` and `triggers` must outlive the runtime.
  static Result<std::unique_ptr<ControllerRuntime>> create(const ControllerConfig& config, IJointPort& port,
                                                           ITriggerOutput& triggers);
  ~ControllerRuntime() override;
  ControllerRuntime(const ControllerRuntime&) = delete;
  ControllerRuntime& operator=(const ControllerRuntime&) = delete;

  // The binding's side.
  /// One controller cycle ending at controller time `t_end_ns` (the previous end plus the cycle);
  /// returns its setpoint. Real-time: no allocation, bounded work.
  Setpoint cycle(Nanoseconds t_end_ns) noexcept;
  /// Reads the port's inputs now (the emergency stop), as every cycle and every call does first.
  void pollInputs() noexcept;
  /// The controller time of the last cycle's end (0 before the first).
  Nanoseconds now() const noexcept { return now_ns_; }
  const ControllerConfig& config() const noexcept { return config_; }

  // IRobot.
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
  /// The sine motion of thesis 6.5.2 (MotionController::oscillate).
  Status oscillate(const Tool& tool, const Frame& frame, const OscillationMove& move) override;
  Status stop() override;
  Result<std::size_t> drainJointSamples(std::span<JointSample> out) override;
  Status setTriggerSchedule(const TriggerSchedule& schedule) override;
  Result<std::size_t> drainTriggerEvents(std::span<TriggerEvent> out) override;

 private:
  ControllerRuntime(const ControllerConfig& config, IJointPort& port, ITriggerOutput& triggers,
                    std::unique_ptr<MotionController> motion, std::optional<FirstOrderIgmCorrection> correction,
                    const JointVector& q_held_rad);

  /// kRefused unless a motion may start: power on, no emergency stop, no power-down under way.
  Status readyToMove() const noexcept;
  /// Power off once the generator rests and the drives have switched it off.
  void finishPowerDown() noexcept;
  /// The triggers due before `t_end_ns`.
  void emitTriggers(Nanoseconds t_end_ns) noexcept;
  /// With the IGM correction: the setpoint's joints corrected (thesis 7.2), its velocity by the
  /// correction's change over the cycle. Where the correction cannot be computed, the last one is
  /// kept.
  void correct(Setpoint& setpoint) noexcept;

  ControllerConfig config_;
  IJointPort* port_;
  ITriggerOutput* trigger_output_;
  std::unique_ptr<MotionController> motion_;
  std::optional<FirstOrderIgmCorrection> correction_;
  JointVector correction_delta_ = JointVector::Zero();  ///< q_c − q_n of the last setpoint
  bool powered_ = false;
  bool emergency_stop_ = false;
  bool power_down_pending_ = false;
  Nanoseconds now_ns_ = 0;
  std::uint64_t cycle_ = 0;
  JointFeedback measured_;
  FixedRing<JointSample> samples_;
  FixedRing<TriggerEvent> triggers_;
  TriggerSchedule schedule_;
  Nanoseconds schedule_start_ns_ = 0;
  std::uint64_t schedule_count_ = 0;  ///< triggers sent under the current schedule
  Nanoseconds next_trigger_ns_ = 0;
  std::uint64_t next_trigger_index_ = 0;
};

}  // namespace rlw

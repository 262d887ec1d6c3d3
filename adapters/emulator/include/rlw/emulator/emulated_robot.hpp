// rlw/emulator/emulated_robot.hpp — EmulatedRobot: the emulated cell's robot arm and controller, an
// IRobot (thesis 2.4.1 the CS8 joint control structure, 3.5.4 the robot controller model, 6.3
// trajectory-based control, 6.5.1 the joint buffer and the triggers).
//
// Each 4 ms controller cycle:
//   1. the setpoint generator (rlw::MotionController::cycle()) gives the joint setpoint q_d, q̇_d
//      for the end of the cycle, and the equipment state;
//   2. with power, the joint controller (JointController) moves the motors towards it; without,
//      the brakes hold them; the elastic links follow the motors (JointElasticityConfig);
//   3. the encoders measure the motor angles: the true position plus seeded noise of ± one encoder
//      step, quantised to the step; the measured velocity is their difference over the cycle;
//   4. a JointSample (t, cycle, q_d, q̇_d, q_m, q̇_m) enters the joint stream, a fixed-capacity ring
//      that drops (and counts) its oldest sample when full: every cycle, moving or not;
//   5. the trigger events due in the cycle enter their stream, stamped with their exact controller
//      times: phase and rate of the TriggerSchedule, independent of the cycle (thesis 6.5.1); the
//      emulated controller sends at most kMaxTriggerRateHz. The cell hands them to its sensor too.
// With EmulatedCellConfig::identified_model the generator's setpoints are corrected to first order
// (rlw/kinematics/first_order_igm_correction.hpp) before they reach the servo, joint targets of moveJ
// are mapped into the generator's nominal joints so that the arm arrives at them, and here(tool,
// frame) uses the identified model.
// Power: motion (oscillate included) is refused without it (kRefused). disablePower while moving
// stops on the emergency ramp (StopReason kPowerLost); the emergency stop
// (EmulatedCell::pressEmergencyStop) stops on the emergency ramp too (kEmergencyStop). In both
// cases the power drops once the generator is at rest and the arm has settled (every joint within
// one encoder step of its setpoint), at most one second later; enablePower is refused while the
// emergency stop is engaged.
// Every call first catches the cell's simulation up to the wall clock (SimulatedClock). A call that
// fails changes nothing. Not thread-safe: one host thread drives a cell.
#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "rlw/core/random.hpp"
#include "rlw/emulator/emulated_cell_config.hpp"
#include "rlw/emulator/joint_controller.hpp"
#include "rlw/interfaces/i_robot.hpp"
#include "rlw/kinematics/first_order_igm_correction.hpp"
#include "rlw/motion/motion_controller.hpp"

namespace rlw {

class EmulatedCell;
namespace emulator_detail {
template <typename T>
class FixedRing;
}  // namespace emulator_detail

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
  EmulatedRobot(EmulatedCell& cell, const EmulatedCellConfig& config,
                std::unique_ptr<MotionController> motion);

  // The cell's side.
  /// One controller cycle ending at controller time `t_end_ns`; returns its setpoint.
  Setpoint step(Nanoseconds t_end_ns) noexcept;
  void pressEmergencyStop() noexcept;
  void releaseEmergencyStop() noexcept;
  /// The link angles the arm really has (what the actual model turns into tool poses), and their
  /// velocities.
  const JointVector& linkJoints() const noexcept { return servo_.linkPosition(); }
  const JointVector& linkVelocities() const noexcept { return servo_.linkVelocity(); }
  /// The triggers sent in the last cycle, in order.
  std::span<const TriggerEvent> cycleTriggers() const noexcept { return cycle_triggers_; }

  /// kRefused unless a motion may start: power on, no emergency stop, no power-down under way.
  Status readyToMove() const noexcept;
  /// Power off and brakes on once the generator rests and the arm has settled (or after the wait).
  void finishPowerDown() noexcept;
  /// Reads the encoders: q_m and q̇_m of this cycle.
  void measure() noexcept;
  /// The triggers due before `t_end_ns`.
  void emitTriggers(Nanoseconds t_end_ns) noexcept;
  /// With the IGM correction: the setpoint's joints corrected (thesis 7.2), its velocity by the
  /// correction's change over the cycle. Where the correction cannot be computed, the last one is
  /// kept.
  void correct(Setpoint& setpoint) noexcept;

  EmulatedCell* cell_;
  RobotSpec spec_;
  Nanoseconds cycle_ns_;
  std::size_t trajectory_capacity_;
  double encoder_resolution_rad_;
  std::unique_ptr<MotionController> motion_;
  JointController servo_;
  std::optional<FirstOrderIgmCorrection> correction_;
  JointVector correction_delta_ = JointVector::Zero();  ///< q_c − q_n of the last setpoint
  Random noise_;
  bool powered_ = false;
  bool emergency_stop_ = false;
  bool power_down_pending_ = false;
  int power_down_wait_cycles_ = 0;
  std::uint64_t cycle_ = 0;
  JointVector q_setpoint_;  ///< the last setpoint the servo was given
  JointVector q_measured_rad_;
  JointVector qd_measured_rad_s_;
  std::unique_ptr<emulator_detail::FixedRing<JointSample>> samples_;
  std::unique_ptr<emulator_detail::FixedRing<TriggerEvent>> triggers_;
  TriggerSchedule schedule_;
  Nanoseconds schedule_start_ns_ = 0;
  std::uint64_t schedule_count_ = 0;  ///< triggers sent under the current schedule
  Nanoseconds next_trigger_ns_ = 0;
  std::vector<TriggerEvent> cycle_triggers_;  ///< reserved for a cycle at kMaxTriggerRateHz
  std::uint64_t next_trigger_index_ = 0;
};

}  // namespace rlw

// rlw/emulator/emulated_joint_port.hpp — EmulatedJointPort: the emulated cell's joint level, the
// IJointPort its controller runtime runs on (thesis 2.4.1 the CS8 joint control structure, 3.5.4
// the robot controller model, 6.5.2 the elastic links).
//
//   - the drives: with power, the joint controller (JointController) moves the motors towards each
//     setpoint over the cycle; without, the brakes hold them; the elastic links follow the motors
//     (JointElasticityConfig);
//   - the encoders: the motor angles plus seeded noise of ± one encoder step, quantised to the
//     step; the measured velocity is their difference over the cycle;
//   - power: switchPowerOn is refused while the emergency stop is engaged; switchPowerOff brakes
//     and cuts the power once every joint is within one encoder step of its setpoint and moves less
//     than a step a cycle, or a second after it was first asked;
//   - the emergency-stop input and the process outputs, which the cell wires to its world (the
//     laser, EmulatedLaser).
// The cycle is the cell's (EmulatedCell): one writeSetpoint is one cycle of the arm.
#pragma once

#include "rlw/controller/i_joint_port.hpp"
#include "rlw/core/random.hpp"
#include "rlw/core/units.hpp"
#include "rlw/emulator/joint_controller.hpp"
#include "rlw/emulator/joint_elasticity_config.hpp"

namespace rlw {

struct EmulatedCellConfig;

class EmulatedJointPort final : public IJointPort {
 public:
  /// At rest at config.q_initial_rad, brakes on, power off; encoder noise seeded by config.seed.
  /// The config must validate (EmulatedCellConfig::validate).
  explicit EmulatedJointPort(const EmulatedCellConfig& config);

  JointVector heldPosition() noexcept override { return q_held_rad_; }
  void writeSetpoint(const JointVector& q_rad, const JointVector& qd_rad_s) noexcept override;
  JointFeedback readEncoders() noexcept override;
  void writeProcessOutputs(const ProcessOutputs& outputs) noexcept override { outputs_ = outputs; }
  Status switchPowerOn() noexcept override;
  bool switchPowerOff() noexcept override;
  bool emergencyStopEngaged() noexcept override { return emergency_stop_; }

  // The cell's side: the world around the joint level.
  void setEmergencyStop(bool engaged) noexcept { emergency_stop_ = engaged; }
  const ProcessOutputs& processOutputs() const noexcept { return outputs_; }
  bool powered() const noexcept { return powered_; }
  /// The link angles the arm really has (what the actual model turns into tool poses), and their
  /// velocities.
  const JointVector& linkJoints() const noexcept { return servo_.linkPosition(); }
  const JointVector& linkVelocities() const noexcept { return servo_.linkVelocity(); }

 private:
  Nanoseconds cycle_ns_;
  double encoder_resolution_rad_;
  JointVector q_held_rad_;
  JointController servo_;
  Random noise_;
  bool powered_ = false;
  bool emergency_stop_ = false;
  int power_off_wait_cycles_ = 0;
  JointVector q_setpoint_;  ///< the last setpoint the drives were given
  JointVector q_measured_rad_;
  ProcessOutputs outputs_;
};

}  // namespace rlw

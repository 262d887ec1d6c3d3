// rlw/controller/i_joint_port.hpp — IJointPort: a robot controller's joint level, the port the
// controller runtime (ControllerRuntime) runs on (thesis 2.4.1 the CS8's joint control structure,
// figure 2.5: a desired position and velocity every 4 ms, interpolated by the drives; 6.3).
//
// The level Stäubli's Low Level Interface gives on a CS8, and KUKA RSI, ABB EGM or a UR in servo
// mode give elsewhere: encoders in, joint setpoints out, every cycle; arm power and brakes; the
// emergency-stop input; digital and analog outputs for the process equipment. What a binding must
// do, with its timing: docs/adapters.md. The emulated cell's binding is EmulatedJointPort
// (adapters/emulator).
//
// Timing. The runtime's cycle is driven by the binding: once per controller cycle (4 ms on the
// CS8), at a fixed period, it calls ControllerRuntime::cycle(t), which calls, in this order and from
// that one thread: emergencyStopEngaged, writeSetpoint (the target for the end of the cycle),
// readEncoders, writeProcessOutputs, and switchPowerOff while a power-down is under way. None of them may block
// or allocate: the whole cycle, the runtime's work included, must end well inside the period.
// The IRobot side (the host's requests) calls emergencyStopEngaged first too, switchPowerOn and
// switchPowerOff; never during a cycle.
#pragma once

#include "rlw/controller/joint_feedback.hpp"
#include "rlw/controller/process_outputs.hpp"
#include "rlw/core/result.hpp"
#include "rlw/kinematics/joint_vector.hpp"

namespace rlw {

class IJointPort {
 public:
  virtual ~IJointPort() = default;

  /// The joint positions the drives hold when the runtime starts (brakes on, at rest): where the
  /// setpoint generator starts. Called once, before the first cycle.
  virtual JointVector heldPosition() noexcept = 0;

  /// This cycle's joint setpoint (q_d, q̇_d), the target for the end of the cycle. With the arm
  /// powered the drives follow it (position loop with velocity feed-forward); without power the
  /// brakes hold the motors and the setpoint is not used.
  virtual void writeSetpoint(const JointVector& q_rad, const JointVector& qd_rad_s) noexcept = 0;

  /// The encoders at the end of the cycle: q_m and q̇_m (JointFeedback).
  virtual JointFeedback readEncoders() noexcept = 0;

  /// The process outputs of this cycle (ProcessOutputs): the binding maps them to the controller's
  /// outputs (configuration) and writes them at once.
  virtual void writeProcessOutputs(const ProcessOutputs& outputs) noexcept = 0;

  /// Switches the arm's power on (brakes released, drives holding the last setpoint). kRefused
  /// when the controller does not allow it (emergency stop engaged, safety chain open), naming why.
  virtual Status switchPowerOn() noexcept = 0;

  /// Asks the drives to switch the arm's power off, the setpoint at rest: they engage the brakes
  /// and cut the power once the arm has settled on the last setpoint (every joint within an
  /// encoder step) or at most a second after the first request. Returns true once the power is
  /// off. The runtime calls it when it wants the power off and then once per cycle until true.
  virtual bool switchPowerOff() noexcept = 0;

  /// The emergency-stop input: true while the emergency stop is engaged.
  virtual bool emergencyStopEngaged() noexcept = 0;
};

}  // namespace rlw

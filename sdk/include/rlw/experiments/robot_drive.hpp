// rlw/experiments/robot_drive.hpp — RobotDrive: the one loop by which RLW drives a robot through
// IRobot and IClock alone (thesis 6.3): power and a joint move to a start pose, time passing on the
// controller's clock in ticks of whole cycles, the joint stream drained every tick, the wait until
// the robot rests. The motion experiments (rlw/experiments/motion_experiment.hpp), the conformance
// suite's Robot.Motion checks, the reference calibrations (rlw/calibration), point-to-point teaching
// (rlw/teaching/measurement_at_rest.hpp: waitUntilAtRest) and the `rlw` tool drive every robot with it.
#pragma once

#include <cstddef>
#include <string_view>
#include <vector>

#include "rlw/core/result.hpp"
#include "rlw/core/units.hpp"
#include "rlw/geometry/pose.hpp"
#include "rlw/interfaces/i_clock.hpp"
#include "rlw/interfaces/i_robot.hpp"
#include "rlw/interfaces/joint_sample.hpp"
#include "rlw/kinematics/robot_spec.hpp"

namespace rlw {

/// Reads every joint sample the robot holds (in batches of 64), appending them to `into` when
/// given; `last`, when given, gets the last one read. Returns how many were read.
Result<std::size_t> drainJointStream(IRobot& robot, std::vector<JointSample>* into, JointSample* last = nullptr);

/// kInternal when a motion that has come to rest did not complete: its stop reason and its error,
/// "{what} ended with ...".
Status completedAtRest(const RobotStatus& status, std::string_view what);

class RobotDrive {
 public:
  /// Ticks of `cycles_per_tick` controller cycles of `cycle_ns` each (RobotInfo::cycle_time_ns).
  RobotDrive(IRobot& robot, IClock& clock, Nanoseconds cycle_ns, int cycles_per_tick) noexcept
      : robot_(&robot), clock_(&clock), tick_ns_(cycle_ns * cycles_per_tick) {}

  IRobot& robot() noexcept { return *robot_; }
  IClock& clock() noexcept { return *clock_; }
  Nanoseconds tickNs() const noexcept { return tick_ns_; }

  /// Starts the grid of ticks at the clock's present time.
  void restartTicks() { next_tick_ns_ = clock_->now(); }
  /// Sleeps until the next tick of the grid — one tick from now when the clock has passed it —,
  /// drains the joint stream (into `into` when given) and returns the robot's status.
  /// kInvalidArgument when the tick is not positive (a robot that reports no cycle time).
  Result<RobotStatus> tick(std::vector<JointSample>* into);
  /// Waits until the robot rests and returns its status then: lets a tick() pass and asks, until it
  /// reports rest (so the wait after a command starts with a tick: a robot reports a command it
  /// accepted as moving at once; a call at rest costs one tick). The status says how the motion
  /// ended: the caller judges it (completedAtRest). kTimeout when it still moves `limit_ns` of
  /// controller time after the call; the robot's and clock's errors.
  Result<RobotStatus> untilRest(Nanoseconds limit_ns, std::vector<JointSample>* into);
  /// Powers the robot, moves it in joint space (JointMotion{}: half of every joint's speed and
  /// acceleration) to the joints that put its flange at T_B_N in the configuration
  /// lefty-above-positive of `spec` (the IGM near the present joints), waits until it rests there
  /// and forgets the joint stream so far. `what` names the target in errors: "{what} does not suit
  /// this robot: …" (the IGM's kind), "the joint move to {what} ended with …" (kInternal); the
  /// robot's and clock's errors; kTimeout after `limit_ns`.
  Status moveToRest(const RobotSpec& spec, const Pose& T_B_N, Nanoseconds limit_ns, std::string_view what);

 private:
  IRobot* robot_;
  IClock* clock_;
  Nanoseconds tick_ns_;
  Nanoseconds next_tick_ns_ = 0;
};

}  // namespace rlw

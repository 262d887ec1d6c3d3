// rlw/motion/motion_controller.hpp — MotionController: the controller-side motion of RLW: the Tool
// Trajectory Buffer and the real-time setpoint generator of thesis 6.3–6.4, the point-to-point
// moves, and the stop ramps, behind one state machine that a robot controller (the emulator, the
// CS8 server) runs once per cycle.
//
// Commands (start, append, move, stop) are not real-time: they validate, plan and precompute, and
// a refused command changes nothing. cycle() is the 4 ms step: no allocation, no exception, a
// bounded amount of work; it returns the next setpoint.
//
// Trajectories (docs/motion.md has the equations):
//   - positions: a cubic Hermite per segment with tangents from the three-point (Bessel) formula
//     on chord-length knots — the thesis' central difference (ERRATA, eq. 6.6) scaled to the
//     segment (eq. 6.7–6.8); orientations: squad (eq. 6.11) with intermediate quaternions
//     generalised to the same knots (eq. 6.13 when the knots are equal);
//   - the path parameter s is continuous across segments; dλ/dt is rescaled at every boundary so
//     that the tool velocity is (the ERRATA's eq. 6.19, derived from continuity);
//   - λ control: ds/dt rises at the acceleration bounds to the velocity bounds of the segment it is
//     in, and slows down ahead of anything slower — a slower segment, a rotation, a joint speed or
//     acceleration limit — so that no bound is exceeded inside any segment; it comes to rest
//     exactly on the last location (the ERRATA's eq. 6.22/6.24, discretised exactly);
//   - each setpoint goes through the IGM in the configuration the motion started in.
//
// What happens at the limits (also in docs/motion.md):
//   - a joint speed or acceleration limit along the path: the generator slows down there;
//   - a place the held configuration cannot reach (out of reach, joint range, another
//     configuration needed): the generator decelerates on its ramp and stops before it; the motion
//     ends with StopReason kMotionError and a typed error (kUnreachable or kJointLimit) naming the
//     location;
//   - appending after the final deceleration has begun: refused with kRefused; the motion ends
//     cleanly on the last location.
#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <span>

#include "rlw/core/result.hpp"
#include "rlw/core/units.hpp"
#include "rlw/kinematics/robot_spec.hpp"
#include "rlw/motion/frame.hpp"
#include "rlw/motion/joint_motion.hpp"
#include "rlw/motion/oscillation.hpp"
#include "rlw/motion/path_point.hpp"
#include "rlw/motion/setpoint.hpp"
#include "rlw/motion/stop_reason.hpp"
#include "rlw/motion/tool.hpp"

namespace rlw {

struct MotionControllerConfig {
  Nanoseconds cycle_ns = 4'000'000;     ///< T_s
  std::size_t trajectory_capacity = 512;  ///< locations the Tool Trajectory Buffer holds
  /// The emergency ramp: the stop deceleration as a multiple of each segment's deceleration bounds
  /// (still within the joint acceleration limits).
  double emergency_deceleration_scale = 3.0;
};

class MotionController {
 public:
  /// Fails with kInvalidArgument for a bad spec or config. Allocates its buffers here, once.
  static Result<std::unique_ptr<MotionController>> create(const RobotSpec& spec, const MotionControllerConfig& config,
                                                          const JointVector& q_initial);
  ~MotionController();
  MotionController(const MotionController&) = delete;
  MotionController& operator=(const MotionController&) = delete;

  /// Trajectory from the current desired pose through `points`, for this tool and frame.
  /// kRefused while a motion runs or when the points do not fit the buffer; kInvalidArgument for
  /// no points or a bad descriptor; kUnreachable / kJointLimit when a location cannot be reached
  /// in the current configuration.
  Status startTrajectory(const Tool& tool, const Frame& frame, std::span<const PathPoint> points);
  /// More locations for the running trajectory; all or none. kRefused when no trajectory runs,
  /// once the final deceleration has begun, or without room; the others as startTrajectory.
  Status appendTrajectory(std::span<const PathPoint> points);
  /// ToolMovel: a straight line (slerp orientation) to T_F_T; errors as startTrajectory.
  Status moveL(const Pose& T_F_T, const Tool& tool, const Frame& frame, const MotionDescriptor& motion);
  /// JointMovej to joint positions. kRefused while a motion runs; kJointLimit out of range.
  Status moveJ(const JointVector& target_rad, const JointMotion& motion);
  /// ToolMovej to a tool pose in the current configuration; plus kUnreachable.
  Status moveJ(const Pose& T_F_T, const Tool& tool, const Frame& frame, const JointMotion& motion);

  /// The sine motion of the synchronisation experiment (oscillation.hpp), about the tool's current
  /// pose. kRefused while a motion runs; the planning errors of Oscillation::plan.
  Status oscillate(const Tool& tool, const Frame& frame, const OscillationMove& move);

  /// Decelerate on the stop ramp (the segments' deceleration bounds, or the joint move's) and end
  /// the motion with `reason`; with `emergency`, on the emergency ramp. At rest: no effect.
  void stop(StopReason reason, bool emergency) noexcept;

  /// One cycle: the next setpoint. Real-time: no allocation, bounded work.
  Setpoint cycle() noexcept;

  bool moving() const noexcept;
  bool deceleratingToEnd() const noexcept;
  std::size_t bufferRoom() const noexcept;
  StopReason lastStop() const noexcept;
  const std::optional<Error>& lastError() const noexcept;
  /// The desired joint positions now (where the last setpoint left the robot).
  const JointVector& desiredJoints() const noexcept;
  const RobotSpec& spec() const noexcept;

  class Impl;

 private:
  explicit MotionController(std::unique_ptr<Impl> impl) noexcept;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rlw

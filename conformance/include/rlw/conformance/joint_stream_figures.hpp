// rlw/conformance/joint_stream_figures.hpp — figures of the joint stream alone (thesis 6.4.4:
// "both the joint angles and joint velocities are continuous"; 2.4.1, 6.5.1 the joint samples):
// positions consistent with velocities, velocity continuity against the joint acceleration limits,
// joint speeds against the velocity limits, lost samples. docs/conformance.md has the definitions
// and the reasons for the thresholds.
//
// Consecutive samples are pairs whose cycle indices differ by one; the sample period is T_s =
// MotionRecord::cycle_ns. Per-joint thresholds: each figure reports the joint nearest to failing
// (the largest fraction of its own threshold), with that joint's value and threshold.
#pragma once

#include "rlw/conformance/figure.hpp"
#include "rlw/conformance/motion_record.hpp"

namespace rlw::conformance {

enum class JointStream { kDesired, kMeasured };

/// "desired_trapezoid_residual_rad" / "measured_trapezoid_residual_rad": the largest
///   r = |q_k − q_k−1 − T_s (q̇_k + q̇_k−1) / 2|
/// (the trapezoid rule). Exact velocities of a motion within the acceleration limit q̈_max leave
/// r ≤ T_s² q̈_max / 4 (an acceleration jump from +q̈_max to −q̈_max inside a period), the threshold
/// for the desired stream. Measured velocities are commonly the encoder difference over a cycle,
/// half a cycle late, and quantised: the threshold is T_s² q̈_max / 2 + 10 encoder steps
/// (MotionRecord::encoderResolutionRad: RobotInfo's, or 1 µrad when the robot reports none).
Figure trapezoidResidual(const MotionRecord& record, JointStream stream);

/// "max_joint_velocity_jump_rad_s": the largest |q̇_d,k − q̇_d,k−1| of the desired stream, against
/// q̈_max · T_s of its joint (RobotInfo::spec limits).
Figure velocityJump(const MotionRecord& record);

/// "max_joint_speed_rad_s": the largest |q̇_d| of the desired stream, against q̇_max of its joint.
Figure jointSpeed(const MotionRecord& record);

/// "max_desired_joint_motion_rad": the largest |q_d,k − q_d,0| of any joint over the stream,
/// against 0: for a robot that must not move.
Figure desiredJointMotion(const MotionRecord& record);

/// "samples_lost": cycles missing from the stream (gaps in the cycle index), against 0.
Figure samplesLost(const MotionRecord& record);

}  // namespace rlw::conformance

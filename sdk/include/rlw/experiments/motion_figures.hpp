// rlw/experiments/motion_figures.hpp — the figures by which thesis 6.4.4 judges the setpoint
// generator and the joint controller, computed from a robot's joint stream alone (so that they
// can be measured on any IRobot): the desired tool motion of every sample (figures 6.6, 6.9) and
// the tracking error of the flange (figure 6.10). The one definition of the tool's pose and of its
// Cartesian speed from a joint stream, for the emulator's tests, `rlw sim motion` and the
// conformance suite's figures (rlw/conformance/motion_record.hpp, cartesian_figures.hpp).
//
// Definitions, for the samples k = 0 … K of a run, cycle T_s (RobotInfo::cycle_time_ns):
//   tool pose             T_F_T(q) = T_B_F⁻¹ · DGM(q) · T_N_T (nominal model, eq. 3.32); the
//                         desired tool pose of a sample is T_F_T(q_d,k) = (R_k, p_k)
//   tool speeds           v_k = |p_k − p_k−1| / T_s (mm/s) and ω_k = ∠(R_k−1, R_k) / T_s (rad/s):
//                         the mean speeds over the cycle that ends at sample k, from the desired
//                         positions alone — what any robot's joint stream supports, and what the
//                         conformance suite must use, since the velocities a robot reports are
//                         themselves under test (its check JointPositionsMatchVelocities). Not
//                         defined for k = 0 nor after a missing sample (cycle numbers not
//                         consecutive): NaN there
//   accelerations         |v_k − v_k−1| / T_s and |ω_k − ω_k−1| / T_s: the rate of change of the
//                         speeds, which the motion descriptor bounds (centripetal terms are not)
//   tracking error        e_k = |p_N(q_d,k) − p_N(q_m,k)|: the distance between the flange origins
//                         of the desired and the measured joints (nominal DGM)
//   constant velocity     the samples at which the speeds have changed by less than
//                         kSteadyLinearAccelerationMmS2 and kSteadyAngularAccelerationRadS2 per
//                         second for the last kSteadyWindowNs, while moving; split into those at
//                         which the tool does not turn (ω below kTurningRadS: a straight, thesis
//                         fig. 6.10's "constant velocity regions") and those at which it turns at
//                         a steady rate (an arc at the rotational bound)
#pragma once

#include <span>
#include <vector>

#include <Eigen/Core>

#include "rlw/core/units.hpp"
#include "rlw/geometry/pose.hpp"
#include "rlw/interfaces/joint_sample.hpp"
#include "rlw/kinematics/joint_vector.hpp"
#include "rlw/kinematics/robot_spec.hpp"
#include "rlw/motion/frame.hpp"
#include "rlw/motion/tool.hpp"

namespace rlw {

inline constexpr double kSteadyLinearAccelerationMmS2 = 10.0;
inline constexpr double kSteadyAngularAccelerationRadS2 = degToRad(6.0);
inline constexpr Nanoseconds kSteadyWindowNs = 48'000'000;
inline constexpr double kTurningRadS = degToRad(1.0);

/// T_F_T(q) = T_B_F⁻¹ · DGM(q) · T_N_T.
Pose toolPose(const RobotGeometry& geometry, const Tool& tool, const Frame& frame, const JointVector& q) noexcept;

/// The mean speeds of the tool between two poses a time apart.
struct SpeedsOverCycle {
  double linear_mm_s = 0.0;
  double angular_rad_s = 0.0;
};
SpeedsOverCycle speedsOverCycle(const Pose& T_F_T_from, const Pose& T_F_T_to, double dt_s) noexcept;

/// The tool speeds of every sample of a run (above): element k the speeds over the cycle from
/// sample k−1 to k, speedsOverCycle(T_F_T(q_d,k−1), T_F_T(q_d,k), T_s) with T_s = `cycle_ns`; NaN
/// for k = 0 and where sample k−1 is not the cycle before sample k.
std::vector<SpeedsOverCycle> desiredToolSpeeds(const RobotGeometry& geometry, const Tool& tool, const Frame& frame,
                                               std::span<const JointSample> samples, Nanoseconds cycle_ns);

/// The desired pose of the tool at one sample, and the flange's tracking error there.
struct ToolMotion {
  Pose T_F_T;
  double tracking_error_mm = 0.0;
};

ToolMotion toolMotion(const RobotGeometry& geometry, const Tool& tool, const Frame& frame,
                      const JointSample& sample) noexcept;

struct MotionFigures {
  double duration_s = 0.0;  ///< from the first sample to the last
  double peak_linear_speed_mm_s = 0.0;
  double peak_angular_speed_rad_s = 0.0;
  double peak_linear_acceleration_mm_s2 = 0.0;
  double peak_angular_acceleration_rad_s2 = 0.0;
  double max_tracking_error_mm = 0.0;
  /// The largest tracking error at the constant-velocity samples where the tool does not turn (0
  /// when there are none).
  double max_tracking_error_constant_velocity_mm = 0.0;
  /// The same where the tool turns at a steady rate: the flange swings round the tool, and a joint
  /// controller lags the joints' acceleration (0 when there are none).
  double max_tracking_error_constant_rotation_mm = 0.0;
};

/// The figures of consecutive samples (one per cycle of `cycle_ns`) of a run; the speeds are
/// desiredToolSpeeds.
MotionFigures motionFigures(const RobotGeometry& geometry, const Tool& tool, const Frame& frame,
                            std::span<const JointSample> samples, Nanoseconds cycle_ns);

}  // namespace rlw

// rlw/conformance/motion_record.hpp — MotionRecord: what the Robot.Motion checks measure: the
// locations a trajectory was given (thesis 6.3, the Tool Trajectory Buffer) and the joint stream the
// robot produced while following it (JointSample: desired and measured joints every cycle).
#pragma once

#include <string>
#include <vector>

#include "rlw/core/units.hpp"
#include "rlw/geometry/pose.hpp"
#include "rlw/interfaces/joint_sample.hpp"
#include "rlw/kinematics/joint_vector.hpp"
#include "rlw/kinematics/robot_spec.hpp"
#include "rlw/motion/frame.hpp"
#include "rlw/motion/path_point.hpp"
#include "rlw/motion/tool.hpp"

namespace rlw::conformance {

/// The encoder step the thresholds assume for a robot that reports none (RobotInfo): the emulated
/// cell's, 1 µrad (a 22-bit encoder over a turn, near what an RX90's resolver gives).
inline constexpr double kAssumedEncoderResolutionRad = 1e-6;

struct MotionRecord {
  std::string motion;  ///< the trajectory's name, for messages
  RobotSpec spec;      ///< the nominal model the robot reports (RobotInfo::spec)
  Nanoseconds cycle_ns = 4'000'000;
  /// RobotInfo::encoder_resolution_rad; 0: not reported (kAssumedEncoderResolutionRad is used).
  double encoder_resolution_rad = 0.0;
  Tool tool;
  Frame frame;
  Pose T_F_T_start;
  /// Every location the robot accepted, in order: the started ones, then the appended ones.
  std::vector<PathPoint> points;
  /// Controller time of the start command.
  Nanoseconds t_start_ns = 0;
  /// The joint stream from the start command until the robot had rested for a while.
  std::vector<JointSample> samples;

  /// T_F_T of joint positions q by the nominal DGM: T_B_F⁻¹ · DGM(q) · T_N_T (eq. 3.32).
  Pose toolPose(const JointVector& q) const noexcept;
  /// toolPose() of the desired joints of every sample.
  std::vector<Pose> desiredToolPoses() const;
  /// The encoder step the thresholds on measured joints use: the reported one, or the assumed.
  double encoderResolutionRad() const noexcept {
    return encoder_resolution_rad > 0.0 ? encoder_resolution_rad : kAssumedEncoderResolutionRad;
  }
  /// Seconds from the start command, for messages.
  double secondsSinceStart(Nanoseconds t_ns) const noexcept { return nsToSeconds(t_ns - t_start_ns); }
};

}  // namespace rlw::conformance

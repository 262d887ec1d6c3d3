// rlw/motion/oscillation.hpp — Oscillation: the sine motion of the thesis' synchronisation
// experiment (6.5.2): the tool moves to and fro along one of its own axes, y(t) = a(t) sin(2π f t),
// about the pose it starts at, for a number of periods.
//
// The amplitude a(t) rises from 0 to A over the first period and falls back over the last, as a
// raised cosine, so the motion starts and ends at rest without a jump in velocity or acceleration;
// in between it is a pure sine. Time is the parameter: each cycle evaluates the pose at t and
// turns it into joints with the IGM in the current configuration. The command checks beforehand,
// at every cycle time, that the joints stay in range and within their velocity and acceleration
// limits, and refuses an oscillation that would not.
#pragma once

#include "rlw/core/result.hpp"
#include "rlw/core/units.hpp"
#include "rlw/geometry/pose.hpp"
#include "rlw/kinematics/configuration.hpp"
#include "rlw/kinematics/robot_spec.hpp"
#include "rlw/motion/frame.hpp"
#include "rlw/motion/setpoint.hpp"
#include "rlw/motion/tool.hpp"

namespace rlw {

struct OscillationMove {
  Eigen::Vector3d axis = Eigen::Vector3d::UnitY();  ///< in the tool frame (unit length after validation)
  double amplitude_mm = 2.0;
  double frequency_hz = 1.5;
  int periods = 6;  ///< including the ramp-in and ramp-out periods; at least 3

  /// The longest oscillation (periods / frequency) a robot plans: ten minutes.
  static constexpr double kMaxDurationS = 600.0;

  /// kInvalidArgument for a zero axis, an amplitude or frequency not positive and finite, fewer
  /// than 3 periods, or more than kMaxDurationS of them.
  Status validate() const noexcept;
};

class Oscillation {
 public:
  /// Plans the oscillation of `tool` about its pose at `q_start`. kInvalidArgument for bad
  /// settings; kUnreachable / kJointLimit when a setpoint would be out of reach, out of range, or
  /// too fast for a joint (the message says where and by how much).
  static Result<Oscillation> plan(const RobotSpec& spec, const Tool& tool, const Frame& frame,
                                  const JointVector& q_start, const OscillationMove& move, Nanoseconds cycle_ns);

  /// The tool's displacement along the axis at time t, mm (a(t) sin 2π f t).
  double displacementMm(double t_s) const noexcept;
  /// The next setpoint; after the last period, the start pose at rest.
  Setpoint next() noexcept;
  /// Slows the motion's clock from real time to a standstill over `ramp_s`, along the same path,
  /// and ends there (not at the start pose).
  void stop(double ramp_s) noexcept;
  bool done() const noexcept { return done_; }
  double durationS() const noexcept { return duration_s_; }

 private:
  Oscillation() = default;
  Result<JointVector> jointsAt(double t_s, const JointVector& reference) const noexcept;

  RobotSpec spec_;
  Pose T_B_F_;
  Pose T_F_T0_;
  Pose T_T_N_;
  Configuration configuration_;
  OscillationMove move_;
  double ts_ = 0.004;
  double duration_s_ = 0.0;
  double t_ = 0.0;
  double rate_ = 1.0;       // d(motion time)/d(real time): 1, or falling to 0 on a stop
  double rate_step_ = 0.0;  // its decrease per cycle while stopping
  JointVector q_ = JointVector::Zero();
  bool done_ = false;
};

}  // namespace rlw

// stream_support.hpp — synthetic joint streams for the figure tests, sampled like a 4 ms
// controller: every joint on one trapezoidal velocity profile (exact positions and velocities), or
// the tool on a straight line of the conformance frame with a trapezoidal speed profile (joints by
// the IGM).
#pragma once

#include <algorithm>
#include <cmath>

#include "rlw/conformance/motion_record.hpp"
#include "rlw/conformance/test_trajectory.hpp"
#include "rlw/kinematics/igm.hpp"

namespace rlw::conformance::test {

/// All joints together from the RX90's rest pose: accelerate at `acceleration_fraction` of each
/// joint's limit to `speed_fraction` of its speed limit, cruise, decelerate; 1.2 s at 4 ms.
inline MotionRecord trapezoidalRecord(double acceleration_fraction, double speed_fraction) {
  MotionRecord r;
  r.motion = "synthetic";
  r.spec = RobotSpec::rx90();
  r.cycle_ns = 4'000'000;
  r.tool = conformanceTool();
  r.frame = conformanceFrame(r.spec);
  const JointVector a = r.spec.limits.max_acceleration_rad_s2 * acceleration_fraction;
  const JointVector v = r.spec.limits.max_velocity_rad_s * speed_fraction;
  const JointVector q0 = jointsFromDegrees((JointVector() << 0.0, 10.0, 90.0, 0.0, 60.0, 0.0).finished());
  const double t_ramp = v[0] / a[0];  // the same for every joint: the limits have one ratio
  const double duration = 1.2;
  for (int k = 0; k * 0.004 <= duration + 1e-12; ++k) {
    const double t = k * 0.004;
    JointSample s;
    s.cycle = static_cast<std::uint64_t>(k);
    s.t_ns = static_cast<Nanoseconds>(k) * r.cycle_ns;
    const double t_end = duration;
    const double accel = std::min(t, t_ramp);
    const double decel = std::max(0.0, t - (t_end - t_ramp));
    // Position along the profile, per unit of a and v: ½ a t² while accelerating, then cruising,
    // minus the deceleration's ½ a τ².
    for (int j = 0; j < kJointCount; ++j) {
      const double cruise = std::max(0.0, t - t_ramp);
      s.q_desired_rad[j] = q0[j] + 0.5 * a[j] * accel * accel + v[j] * cruise - 0.5 * a[j] * decel * decel;
      s.qd_desired_rad_s[j] = a[j] * accel - a[j] * decel;
    }
    s.q_measured_rad = s.q_desired_rad;
    s.qd_measured_rad_s = s.qd_desired_rad_s;
    r.samples.push_back(s);
  }
  return r;
}

/// The tool along x_F from the origin: accelerating at `acceleration_mm_s2` to `speed_mm_s`, and
/// from `t_stop_s` on decelerating at `deceleration_mm_s2` to rest; 0.3 s more at rest. Locations
/// at x = `locations_mm`, each segment with the descriptor `motion`. Desired = measured joints.
inline MotionRecord lineRecord(double speed_mm_s, double acceleration_mm_s2, double t_stop_s,
                               double deceleration_mm_s2, const std::vector<double>& locations_mm,
                               const MotionDescriptor& motion) {
  MotionRecord r;
  r.motion = "synthetic-line";
  r.spec = RobotSpec::rx90();
  r.cycle_ns = 4'000'000;
  r.tool = conformanceTool();
  r.frame = conformanceFrame(r.spec);
  for (const double x : locations_mm) r.points.push_back({Pose::translation(x, 0.0, 0.0), motion, {}});
  const double t_ramp = speed_mm_s / acceleration_mm_s2;
  const double x_stop = speed_mm_s * (t_stop_s - t_ramp / 2.0);
  const double t_rest = t_stop_s + speed_mm_s / deceleration_mm_s2;
  JointVector reference = JointVector::Zero();
  for (int k = 0; k * 0.004 <= t_rest + 0.3; ++k) {
    const double t = k * 0.004;
    double x = 0.0;
    if (t < t_ramp) {
      x = 0.5 * acceleration_mm_s2 * t * t;
    } else if (t < t_stop_s) {
      x = speed_mm_s * (t - t_ramp / 2.0);
    } else {
      const double tau = std::min(t, t_rest) - t_stop_s;
      x = x_stop + speed_mm_s * tau - 0.5 * deceleration_mm_s2 * tau * tau;
    }
    const Pose T_B_N = r.frame.T_B_F * Pose::translation(x, 0.0, 0.0) * r.tool.T_N_T.inverse();
    const Result<JointVector> q =
        igm(r.spec, T_B_N, Configuration{Shoulder::kLefty, Elbow::kAbove, Wrist::kPositive}, reference);
    reference = q.ok() ? *q : reference;
    JointSample s;
    s.cycle = static_cast<std::uint64_t>(k);
    s.t_ns = static_cast<Nanoseconds>(k) * r.cycle_ns;
    s.q_desired_rad = s.q_measured_rad = reference;
    r.samples.push_back(s);
  }
  return r;
}

}  // namespace rlw::conformance::test

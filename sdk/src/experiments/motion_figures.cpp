// motion_figures.cpp — desired tool motion and tracking error from a joint stream
// (rlw/experiments/motion_figures.hpp).
#include "rlw/experiments/motion_figures.hpp"

#include <algorithm>
#include <cmath>

#include "rlw/kinematics/dgm.hpp"
#include "rlw/kinematics/jacobian.hpp"

namespace rlw {
namespace {

// Below this desired tool speed a sample does not count as moving at constant velocity.
constexpr double kMovingSpeedMmS = 1.0;

}  // namespace

Pose toolPose(const RobotGeometry& geometry, const Tool& tool, const Frame& frame, const JointVector& q) noexcept {
  return frame.T_B_F.inverse() * dgm(geometry, q) * tool.T_N_T;
}

SpeedsOverCycle speedsOverCycle(const Pose& T_F_T_from, const Pose& T_F_T_to, double dt_s) noexcept {
  return {T_F_T_to.distanceTo(T_F_T_from) / dt_s, T_F_T_to.angleTo(T_F_T_from) / dt_s};
}

ToolMotion toolMotion(const RobotGeometry& geometry, const Tool& tool, const Frame& frame,
                      const JointSample& sample) noexcept {
  ToolMotion m;
  const Pose T_B_N = dgm(geometry, sample.q_desired_rad);
  m.T_F_T = toolPose(geometry, tool, frame, sample.q_desired_rad);
  const Jacobian jac = geometricJacobian(geometry, sample.q_desired_rad, tool.T_N_T);
  const Eigen::Matrix<double, 6, 1> twist = jac * sample.qd_desired_rad_s;
  m.linear_velocity_mm_s = twist.head<3>();
  m.angular_velocity_rad_s = twist.tail<3>();
  m.tracking_error_mm = (T_B_N.position() - dgm(geometry, sample.q_measured_rad).position()).norm();
  return m;
}

MotionFigures motionFigures(const RobotGeometry& geometry, const Tool& tool, const Frame& frame,
                            std::span<const JointSample> samples) noexcept {
  MotionFigures f;
  if (samples.empty()) return f;
  f.duration_s = nsToSeconds(samples.back().t_ns - samples.front().t_ns);
  double v_previous = 0.0;
  double w_previous = 0.0;
  Nanoseconds unsteady_since_ns = samples.front().t_ns;
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const ToolMotion m = toolMotion(geometry, tool, frame, samples[k]);
    const double v = m.linear_velocity_mm_s.norm();
    const double w = m.angular_velocity_rad_s.norm();
    f.peak_linear_speed_mm_s = std::max(f.peak_linear_speed_mm_s, v);
    f.peak_angular_speed_rad_s = std::max(f.peak_angular_speed_rad_s, w);
    f.max_tracking_error_mm = std::max(f.max_tracking_error_mm, m.tracking_error_mm);
    const Nanoseconds t = samples[k].t_ns;
    if (k > 0) {
      const double dt_s = nsToSeconds(t - samples[k - 1].t_ns);
      const double a = std::abs(v - v_previous) / dt_s;
      const double alpha = std::abs(w - w_previous) / dt_s;
      f.peak_linear_acceleration_mm_s2 = std::max(f.peak_linear_acceleration_mm_s2, a);
      f.peak_angular_acceleration_rad_s2 = std::max(f.peak_angular_acceleration_rad_s2, alpha);
      if (a > kSteadyLinearAccelerationMmS2 || alpha > kSteadyAngularAccelerationRadS2 ||
          v < kMovingSpeedMmS) {
        unsteady_since_ns = t;
      }
    }
    if (t - unsteady_since_ns >= kSteadyWindowNs) {
      double& figure = w < kTurningRadS ? f.max_tracking_error_constant_velocity_mm
                                        : f.max_tracking_error_constant_rotation_mm;
      figure = std::max(figure, m.tracking_error_mm);
    }
    v_previous = v;
    w_previous = w;
  }
  return f;
}

}  // namespace rlw

// motion_figures.cpp — desired tool poses, speeds and tracking error from a joint stream
// (rlw/experiments/motion_figures.hpp).
#include "rlw/experiments/motion_figures.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "rlw/kinematics/dgm.hpp"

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

std::vector<SpeedsOverCycle> desiredToolSpeeds(const RobotGeometry& geometry, const Tool& tool, const Frame& frame,
                                               std::span<const JointSample> samples, Nanoseconds cycle_ns) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<SpeedsOverCycle> speeds(samples.size(), SpeedsOverCycle{nan, nan});
  const double ts = nsToSeconds(cycle_ns);
  Pose previous;
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const Pose T_F_T = toolPose(geometry, tool, frame, samples[k].q_desired_rad);
    if (k > 0 && samples[k].cycle == samples[k - 1].cycle + 1) speeds[k] = speedsOverCycle(previous, T_F_T, ts);
    previous = T_F_T;
  }
  return speeds;
}

ToolMotion toolMotion(const RobotGeometry& geometry, const Tool& tool, const Frame& frame,
                      const JointSample& sample) noexcept {
  ToolMotion m;
  const Pose T_B_N = dgm(geometry, sample.q_desired_rad);
  m.T_F_T = toolPose(geometry, tool, frame, sample.q_desired_rad);
  m.tracking_error_mm = (T_B_N.position() - dgm(geometry, sample.q_measured_rad).position()).norm();
  return m;
}

MotionFigures motionFigures(const RobotGeometry& geometry, const Tool& tool, const Frame& frame,
                            std::span<const JointSample> samples, Nanoseconds cycle_ns) {
  MotionFigures f;
  if (samples.empty()) return f;
  f.duration_s = nsToSeconds(samples.back().t_ns - samples.front().t_ns);
  const std::vector<SpeedsOverCycle> speeds = desiredToolSpeeds(geometry, tool, frame, samples, cycle_ns);
  const double ts = nsToSeconds(cycle_ns);
  Nanoseconds unsteady_since_ns = samples.front().t_ns;
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const ToolMotion m = toolMotion(geometry, tool, frame, samples[k]);
    const double v = speeds[k].linear_mm_s;
    const double w = speeds[k].angular_rad_s;
    f.max_tracking_error_mm = std::max(f.max_tracking_error_mm, m.tracking_error_mm);
    const Nanoseconds t = samples[k].t_ns;
    // Where a speed is not defined (the first sample, a sample missing) the motion is not steady.
    bool steady = !std::isnan(v);
    if (steady) {
      f.peak_linear_speed_mm_s = std::max(f.peak_linear_speed_mm_s, v);
      f.peak_angular_speed_rad_s = std::max(f.peak_angular_speed_rad_s, w);
      steady = !std::isnan(speeds[k - 1].linear_mm_s);
    }
    if (steady) {
      const double a = std::abs(v - speeds[k - 1].linear_mm_s) / ts;
      const double alpha = std::abs(w - speeds[k - 1].angular_rad_s) / ts;
      f.peak_linear_acceleration_mm_s2 = std::max(f.peak_linear_acceleration_mm_s2, a);
      f.peak_angular_acceleration_rad_s2 = std::max(f.peak_angular_acceleration_rad_s2, alpha);
      steady = a <= kSteadyLinearAccelerationMmS2 && alpha <= kSteadyAngularAccelerationRadS2 && v >= kMovingSpeedMmS;
    }
    if (!steady) unsteady_since_ns = t;
    if (t - unsteady_since_ns >= kSteadyWindowNs) {
      double& figure = w < kTurningRadS ? f.max_tracking_error_constant_velocity_mm
                                        : f.max_tracking_error_constant_rotation_mm;
      figure = std::max(figure, m.tracking_error_mm);
    }
  }
  return f;
}

}  // namespace rlw

// stop_figures.cpp — how a stop decelerates (rlw/conformance/stop_figures.hpp).
#include "rlw/conformance/stop_figures.hpp"

#include <algorithm>
#include <cstddef>
#include <limits>

#include <fmt/format.h>

namespace rlw::conformance {
namespace {

// At rest: no desired joint velocity (beyond rounding) and the same desired joints as the last sample.
bool resting(const JointSample& s, const JointSample& last) noexcept {
  return s.qd_desired_rad_s.cwiseAbs().maxCoeff() <= 1e-9 &&
         (s.q_desired_rad - last.q_desired_rad).cwiseAbs().maxCoeff() <= 1e-12;
}

}  // namespace

StopFigures stopFigures(const MotionRecord& record, Nanoseconds t_command_ns, const MotionDescriptor& ramp) {
  StopFigures f{{"stop_time_s", std::numeric_limits<double>::infinity(), 0.0, record.motion},
                {"stop_distance_mm", std::numeric_limits<double>::infinity(), 0.0, record.motion}};
  const std::vector<JointSample>& s = record.samples;
  // The last sample at or before the command, and the one before it: the speeds v0, w0.
  std::size_t k0 = 0;
  while (k0 + 1 < s.size() && s[k0 + 1].t_ns <= t_command_ns) ++k0;
  if (s.size() < 3 || k0 == 0 || s[k0].t_ns > t_command_ns) {
    f.time.where = f.distance.where = fmt::format("{}: no samples around the stop command", record.motion);
    return f;
  }
  const double ts = nsToSeconds(record.cycle_ns);
  const Pose before = record.toolPose(s[k0 - 1].q_desired_rad);
  Pose previous = record.toolPose(s[k0].q_desired_rad);
  const double v0 = previous.distanceTo(before) / ts;
  const double w0 = previous.angleTo(before) / ts;
  const double ramp_s = std::max(v0 / ramp.linear_deceleration_mm_s2, w0 / ramp.angular_deceleration_rad_s2);
  f.time.threshold = (1.0 + kStopTolerance) * ramp_s + 2.0 * ts;
  f.distance.threshold = (1.0 + kStopTolerance) * v0 * ramp_s / 2.0 + 2.0 * ts * v0;
  // The first sample from which the desired joints rest for good.
  std::size_t rest = s.size() - 1;
  while (rest > k0 && resting(s[rest - 1], s.back())) --rest;
  double distance = 0.0;
  for (std::size_t k = k0 + 1; k <= rest; ++k) {
    const Pose here = record.toolPose(s[k].q_desired_rad);
    distance += here.distanceTo(previous);
    previous = here;
  }
  const std::string where = fmt::format("{}, stop at t = {:.3f} s from {:.4g} mm/s and {:.4g} rad/s",
                                        record.motion, record.secondsSinceStart(t_command_ns), v0, w0);
  f.time.value = nsToSeconds(s[rest].t_ns - t_command_ns);
  f.distance.value = distance;
  f.time.where = f.distance.where = where;
  // At rest for good: resting from there on for at least 50 ms of the record.
  if (!resting(s[rest], s.back()) || s.back().t_ns - s[rest].t_ns < 50'000'000) {
    f.time.value = f.distance.value = std::numeric_limits<double>::infinity();
    f.time.where = f.distance.where = where + ": still moving at the end of the record";
  }
  return f;
}

Figure lineDeviation(const MotionRecord& record, const Eigen::Vector3d& a_mm, const Eigen::Vector3d& b_mm) {
  Figure f{"max_path_deviation_um", 0.0, 1.0, record.motion};
  const Eigen::Vector3d u = (b_mm - a_mm).normalized();
  for (const JointSample& s : record.samples) {
    const Eigen::Vector3d d = record.toolPose(s.q_desired_rad).position() - a_mm;
    const double deviation_um = (d - d.dot(u) * u).norm() * 1e3;
    if (!(deviation_um <= f.value)) {
      f.value = deviation_um;
      f.where = fmt::format("{}, t = {:.3f} s", record.motion, record.secondsSinceStart(s.t_ns));
    }
  }
  return f;
}

}  // namespace rlw::conformance

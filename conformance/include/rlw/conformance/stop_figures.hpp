// rlw/conformance/stop_figures.hpp — how a stop decelerates: the time and the path length from the
// command until the robot is at rest, against the ramp of the segment's descriptor, and how far the
// tool strays from a straight path meanwhile (thesis 6.3, 6.6.5; IRobot::stop: "on its
// deceleration ramp, along the path").
#pragma once

#include <Eigen/Core>

#include "rlw/conformance/figure.hpp"
#include "rlw/conformance/motion_record.hpp"
#include "rlw/motion/motion_descriptor.hpp"

namespace rlw::conformance {

/// The ramp may be this much slower than its bounds (a generator planning with a margin).
inline constexpr double kStopTolerance = 0.05;

struct StopFigures {
  /// "stop_time_s": from the command until the desired joints rest for good (no velocity, no
  /// motion, for the rest of the record and at least 50 ms), against
  /// (1 + tol) · max(v0 / a_dec, w0 / ẇ_dec) + 2 T_s, where v0 and w0 are the tool's linear and
  /// rotational speed over the last period before the command (one period for the command to take
  /// effect, one for the last setpoint).
  Figure time;
  /// "stop_distance_mm": the desired tool's path length meanwhile, against
  /// (1 + tol) · v0 · max(v0 / a_dec, w0 / ẇ_dec) / 2 + 2 T_s v0.
  Figure distance;
};

/// `t_command_ns`: controller time just before the stop command; `ramp`: the descriptor of the
/// segment the tool was in.
StopFigures stopFigures(const MotionRecord& record, Nanoseconds t_command_ns, const MotionDescriptor& ramp);

/// "max_path_deviation_um": the largest distance of the desired tool position from the straight
/// line through `a_mm` and `b_mm` (in frame F), against 1 µm.
Figure lineDeviation(const MotionRecord& record, const Eigen::Vector3d& a_mm, const Eigen::Vector3d& b_mm);

}  // namespace rlw::conformance

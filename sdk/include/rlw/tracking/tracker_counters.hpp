// rlw/tracking/tracker_counters.hpp — TrackerCounters and TrackerProgress: what a seam tracker has
// done so far, and how far its path reaches ahead of the laser (thesis 6.6.2, 6.6.5: the robot
// must never reach the end of the Tool Trajectory Buffer while the seam goes on).
#pragma once

#include <array>
#include <cstddef>

#include "rlw/tracking/tracker_verdict.hpp"

namespace rlw {

struct TrackerCounters {
  std::size_t observations = 0;  ///< synchronised results given to the tracker
  std::array<std::size_t, kTrackerVerdictCount> by_verdict{};
  std::size_t path_points_emitted = 0;
  /// Filtered locations not added because they were too far from the nominal trajectory (6.6.2).
  std::size_t path_points_rejected_far = 0;
  /// Orientation corrections (6.6.3): applied; the last one kept because the laser is within l of
  /// the end of the nominal trajectory; none because the nominal trajectory is shorter than l or
  /// the intersection did not converge.
  std::size_t corrections_applied = 0;
  std::size_t corrections_kept = 0;
  std::size_t corrections_none = 0;

  std::size_t count(TrackerVerdict verdict) const noexcept { return by_verdict[static_cast<std::size_t>(verdict)]; }
};

/// Positions along the nominal trajectory (arc length from its start, mm, of the nearest point).
struct TrackerProgress {
  double nominal_length_mm = 0.0;
  double sensor_at_mm = 0.0;      ///< the sensor of the latest observation
  double laser_at_mm = 0.0;       ///< the laser tool at the latest observation
  double last_point_at_mm = 0.0;  ///< the last path point given out
  /// How far the path points given out reach ahead of the laser: last_point_at − laser_at.
  double reach_ahead_mm = 0.0;
  bool sensor_past_nominal_end = false;
  bool finished = false;          ///< no more locations will be added
  bool has_path = false;          ///< at least one path point was given out
};

}  // namespace rlw

// rlw/interfaces/sensor_result.hpp — SensorResult: what the seam sensor sends back for one image:
// the index of the trigger that started it, the features and Onsheet, and optionally the profile
// (thesis 3.5.2, 6.5.1).
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "rlw/core/units.hpp"
#include "rlw/sensor/sensor_features.hpp"

namespace rlw {

struct SensorResult {
  /// The index of the trigger that started the acquisition (the index, not the arrival time, ties
  /// a result to its trigger — docs/errata.md, section 6.5). In free-running mode, the sensor's own count.
  std::uint64_t trigger_index = 0;
  /// Controller time at which the result arrived at the robot controller, ns. Not the
  /// acquisition time: that is t_T + ΔT (section 6.5.1). In free-running mode, where there is no
  /// trigger, it is all a host has.
  Nanoseconds t_received_ns = 0;
  SensorFeatures features;
  /// True when the trigger arrived while the sensor was still busy with the previous image (it
  /// takes at most one image per 1/200 s): no image was taken, the features are off-sheet. The
  /// result is still sent, so that the host can tell a skipped trigger from a lost packet.
  bool skipped = false;
  /// The laser-line profile in the sensor frame, (s_y, s_z) per point, when the sensor sends it;
  /// empty otherwise.
  std::vector<Eigen::Vector2d> profile_mm;
};

}  // namespace rlw

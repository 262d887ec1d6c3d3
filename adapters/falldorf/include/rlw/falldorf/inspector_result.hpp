// rlw/falldorf/inspector_result.hpp — InspectorResult: one image as the sensor's image processing
// (Falldorf's Inspector) hands it to the sensor-PC runtime: the features with Onsheet, the profile,
// or that the image was skipped (thesis 2.4.4, 3.5.2, 6.5.1).
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "rlw/core/units.hpp"
#include "rlw/sensor/sensor_features.hpp"

namespace rlw {

struct InspectorResult {
  /// The number of the acquisition: the trigger index it was started for, or, free-running, the
  /// image processing's own count from 0.
  std::uint64_t image = 0;
  /// When the result was ready to be sent, ns (the sensor PC's clock, in controller time).
  Nanoseconds t_ready_ns = 0;
  /// No image was taken: the camera was still busy (frame-rate limit or the previous exposure);
  /// the features are off-sheet.
  bool skipped = false;
  SensorFeatures features;
  /// The laser-line profile (s_y, s_z) in the sensor frame, mm; empty when not sent.
  std::vector<Eigen::Vector2d> profile_mm;
};

}  // namespace rlw

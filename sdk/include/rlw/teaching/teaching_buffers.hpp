// rlw/teaching/teaching_buffers.hpp — TeachingBuffers: the Sensor Trajectory Buffer and the Sensor
// Measurement Buffer of the teaching phase (thesis 5.2.1, eq. 5.2–5.3), and the seam locations they
// give by eq. 5.1: T_F_G,p = T_F_S,p · T_S_G,p.
#pragma once

#include <cstddef>
#include <vector>

#include "rlw/geometry/pose.hpp"
#include "rlw/sensor/sensor_features.hpp"

namespace rlw {

struct TeachingBuffers {
  /// T_F_S,1 … T_F_S,p: where the sensor tool was (the robot's Here) at each teach step.
  std::vector<Pose> sensor_trajectory;
  /// T_S_G,1 … T_S_G,p: what it measured there (eq. 3.12).
  std::vector<Pose> sensor_measurements;
  /// The raw features behind each measurement.
  std::vector<SensorFeatures> features;

  std::size_t size() const noexcept { return sensor_trajectory.size(); }
  /// Eq. 5.1 for step p (0-based).
  Pose seamLocation(std::size_t p) const noexcept { return sensor_trajectory[p] * sensor_measurements[p]; }
  /// Every seam location, in order.
  std::vector<Pose> seamTrajectory() const;
};

}  // namespace rlw

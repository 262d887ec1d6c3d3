// rlw/emulator/acquisition_truth.hpp — AcquisitionTruth: what really happened in one image of the
// emulated sensor, for tests and conformance to score against (docs/emulator.md: known
// truth; thesis 6.5.1: the trigger time t_T and the true acquisition time t_S of image i).
#pragma once

#include <cstdint>

#include "rlw/core/units.hpp"
#include "rlw/geometry/pose.hpp"
#include "rlw/sensor/sensor_features.hpp"

namespace rlw {

struct AcquisitionTruth {
  /// The index of the trigger that started the image (triggered), or the sensor's own count
  /// (free-running): the trigger_index of its SensorResult.
  std::uint64_t trigger_index = 0;
  /// Controller time at which the trigger was sent, t_T; free-running, the start of the image.
  Nanoseconds t_trigger_ns = 0;
  /// Controller time at which the acquisition started.
  Nanoseconds t_start_ns = 0;
  /// The true t_S: half-way through the acquisition, when the seam is detected.
  Nanoseconds t_acquisition_ns = 0;
  /// T_B_S^a(t_S) = DGM^a(q_link(t_S)) · T_N_S: where the sensor really was, in B.
  Pose T_B_S_actual;
  /// The noise-free features there (the laser-line model on the first seam it is onsheet on).
  SensorFeatures ideal_features;
  /// Index into EmulatedCellConfig::seams of that seam; −1 when off-sheet on every seam.
  int seam_index = -1;
};

}  // namespace rlw

// rlw/emulator/teaching_experiment.hpp — the point-to-point teaching simulations of thesis 5.6 on
// the emulated cell: a standard seam taught with the sensor tool (teachSeam), the taught locations
// replayed with the laser tool (reteachSeam), and at each the actual focal point scored against
// the true seam — the emulator's truth, as the thesis' virtual sensor at the laser tool measured it
// (5.6.1, eq. 5.16).
//
// Error sources one at a time, as the thesis studies them: none but the sensor's noise and
// quantisation (5.6.1); the sensor tool mounted 0.2 mm off in x, y and z, or turned 5° about each
// axis, while the host uses the nominal one (5.6.2); each of the three geometric robot models
// (5.6.3). The seam lies where the standard seams lie (kDefaultStandardSeamT_B_H); teaching starts
// with the sensor 1 mm along it and teaches its length less 2 mm.
#pragma once

#include <cstdint>
#include <functional>
#include <string_view>

#include "rlw/core/result.hpp"
#include "rlw/emulator/emulated_cell_config.hpp"
#include "rlw/kinematics/actual_robot_model.hpp"
#include "rlw/seam/standard_seam.hpp"
#include "rlw/teaching/point_to_point_teaching.hpp"
#include "rlw/tracking/weld_score.hpp"

namespace rlw {

/// How the sensor tool is really mounted, against the nominal one the host uses (thesis 5.6.2).
enum class SensorToolError {
  kNone,
  kPosition,     ///< [−257.2, −43.2, 163.2 mm, 0, 90, −90°]: 0.2 mm off in x, y, z
  kOrientation,  ///< [−257, −43, 163 mm, 5, 95, −95°]: 5° about each axis
};
/// "none", "sensor-position", "sensor-orientation".
std::string_view toString(SensorToolError error) noexcept;
Result<SensorToolError> sensorToolErrorFromName(std::string_view name);
/// T_N_S as mounted for that error.
Pose mountedSensorTool(SensorToolError error) noexcept;

struct TeachingExperiment {
  StandardSeam seam = StandardSeam::kSine;
  TeachingAlgorithm algorithm = TeachingAlgorithm::kPolyfit;
  ActualModelKind robot_errors = ActualModelKind::kNominal;
  SensorToolError tool_error = SensorToolError::kNone;
  /// The cell's seed and the actual model's.
  std::uint64_t seed = 1;
  TractrixParameters tractrix;
  PolyfitParameters polyfit;

  /// The cell it runs on.
  EmulatedCellConfig cellConfig() const;
};

struct TeachingExperimentResult {
  TaughtSeam taught;
  /// The actual focal point at every re-taught location, against the true seam.
  WeldScore score;
  /// Simulated process time of teaching and re-teaching.
  double duration_s = 0.0;
};

/// Runs the experiment on a fresh cell. Errors: those of teachSeam (kNotFound when the seam leaves
/// the field of view) and reteachSeam, and of making the cell. `progress` gets a line now and then.
Result<TeachingExperimentResult> runTeachingExperiment(const TeachingExperiment& experiment,
                                                       const std::function<void(std::string_view)>& progress = {});

}  // namespace rlw

// tracking_output.hpp — what `rlw sim track` and `rlw sim weld` share: the seams of the real-time
// experiments (thesis 6.6.6), a scored tracking run's fields as JSON and whether it completed
// (docs/tracking.md).
#pragma once

#include <string_view>

#include "json_writer.hpp"
#include "rlw/core/result.hpp"
#include "rlw/emulator/tracking_experiment.hpp"
#include "rlw/seam/standard_seam.hpp"

namespace rlw::cli {

/// line, corner or curved-sine; kNotFound listing them otherwise.
Result<StandardSeam> trackingSeamFromName(std::string_view name);

/// The run's fields, inside an object the caller opened: "completed", "error" when it failed
/// midway, "seam", "mode", "robot_errors", "compensate", "points", "lateral_error_mm",
/// "focal_error_mm", "duration_s", "length_welded_mm", "seam_length_mm", "results", "dropped",
/// "accepted", "min_reach_ahead_mm", "seed".
void writeTrackingFields(JsonWriter& w, const TrackingExperiment& e, const TrackingExperimentResult& r);

/// Whether the run is a weld to pass, for the exit code of both commands (1 otherwise): the run's
/// error when it failed midway; kRefused when it stopped short without one (the tracker's safety
/// rules left the robot at the end of its buffer: "the weld stopped after 80.0 of 200.0 mm: the
/// tracker accepted 12 of 40 results (the output's \"dropped\" says why)").
Status weldCompleted(const TrackingExperimentResult& r);

}  // namespace rlw::cli

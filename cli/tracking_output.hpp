// tracking_output.hpp — what `rlw sim track` and `rlw sim weld` share: the seams of the real-time
// experiments (thesis 6.6.6) and a scored tracking run's fields as JSON (docs/tracking.md).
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

}  // namespace rlw::cli

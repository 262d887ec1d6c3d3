// weld_output.hpp — what `rlw sim teach` and `rlw sim track` share: the --robot-errors names and
// the error statistics of a scored weld as JSON (docs/tracking.md, "Scoring").
#pragma once

#include <string_view>

#include "json_writer.hpp"
#include "rlw/core/result.hpp"
#include "rlw/kinematics/actual_robot_model.hpp"
#include "rlw/tracking/weld_score.hpp"

namespace rlw::cli {

/// "none" for the nominal arm, else encoder-offsets, arm-lengths or link-angles; kNotFound listing
/// them otherwise.
Result<ActualModelKind> robotErrorsFromName(std::string_view name);
/// The name robotErrorsFromName reads.
std::string_view robotErrorsName(ActualModelKind kind) noexcept;
/// `"key":{"max":..,"rms":..,"p95":..}` in mm.
void writeErrorStatistics(JsonWriter& w, std::string_view key, const ErrorStatistics& s);
/// kInconclusive when no focal point of the weld was on the true seam (every one beyond its ends):
/// no figure to print, rather than zeros that would read as a perfect weld.
Status requireScored(const WeldScore& score);
/// `"error":{"kind":..,"message":..}`.
void writeError(JsonWriter& w, const Error& error);

}  // namespace rlw::cli

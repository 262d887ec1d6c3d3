// tracking_output.cpp — the tracking seams, a scored tracking run as JSON and whether it completed
// (tracking_output.hpp).
#include "tracking_output.hpp"

#include <fmt/format.h>

#include "weld_output.hpp"
#include "rlw/sync/synchroniser.hpp"

namespace rlw::cli {

Result<StandardSeam> trackingSeamFromName(std::string_view name) {
  const Result<StandardSeam> seam = standardSeamFromName(name);
  if (seam.ok() &&
      (*seam == StandardSeam::kLine || *seam == StandardSeam::kCorner || *seam == StandardSeam::kCurvedSine)) {
    return seam;
  }
  return Error::format(ErrorKind::kNotFound, "unknown seam '{}' for tracking; allowed: line, corner, curved-sine",
                       name);
}

void writeTrackingFields(JsonWriter& w, const TrackingExperiment& e, const TrackingExperimentResult& r) {
  const TrackingReport& report = r.report;
  w.key("completed").value(report.completed);
  if (report.error) {
    writeError(w, *report.error);
  }
  w.key("seam").value(toString(e.seam));
  w.key("mode").value(toString(e.mode));
  w.key("robot_errors").value(robotErrorsName(e.robot_errors));
  w.key("compensate").value(e.compensate);
  w.key("points").value(static_cast<std::uint64_t>(report.path_points_appended));
  writeErrorStatistics(w, "lateral_error_mm", r.score.lateral);
  writeErrorStatistics(w, "focal_error_mm", r.score.focal);
  w.key("duration_s").value(report.durationS());
  w.key("length_welded_mm").value(r.score.length_welded_mm);
  w.key("seam_length_mm").value(r.score.seam_length_mm);
  w.key("results").value(static_cast<std::uint64_t>(report.results));
  w.key("dropped").beginObject();
  for (std::size_t i = 0; i < kSyncDropReasonCount; ++i) {
    if (report.sync_dropped[i] == 0) continue;
    w.key(fmt::format("sync_{}", toString(static_cast<SyncDropReason>(i))))
        .value(static_cast<std::uint64_t>(report.sync_dropped[i]));
  }
  for (std::size_t v = 1; v < kTrackerVerdictCount; ++v) {  // every verdict but accepted
    const auto verdict = static_cast<TrackerVerdict>(v);
    if (report.tracker.count(verdict) == 0) continue;
    w.key(toString(verdict)).value(static_cast<std::uint64_t>(report.tracker.count(verdict)));
  }
  if (report.tracker.path_points_rejected_far > 0) {
    w.key("path_points_too_far").value(static_cast<std::uint64_t>(report.tracker.path_points_rejected_far));
  }
  w.endObject();
  w.key("accepted").value(static_cast<std::uint64_t>(report.tracker.count(TrackerVerdict::kAccepted)));
  w.key("min_reach_ahead_mm").value(report.min_reach_ahead_mm);
  w.key("seed").value(e.seed);
}

Status weldCompleted(const TrackingExperimentResult& r) {
  const TrackingReport& report = r.report;
  if (report.error) return *report.error;
  if (report.completed) return {};
  // The tracker's safety rules stopped it (the robot at the end of its buffer): a weld that did not
  // reach the seam's end is not a weld to pass.
  return Error::format(ErrorKind::kRefused,
                       "the weld stopped after {:.1f} of {:.1f} mm: the tracker accepted {} of {} results (the "
                       "output's \"dropped\" says why)",
                       r.score.length_welded_mm, r.score.seam_length_mm, report.tracker.count(TrackerVerdict::kAccepted),
                       report.results);
}

}  // namespace rlw::cli

// cell_tracking_checks.cpp — the checks of the profile Cell.Tracking
// (rlw/conformance/cell_tracking_checks.hpp; definitions in docs/conformance.md).
#include "rlw/conformance/cell_tracking_checks.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include <fmt/format.h>

#include "rlw/seam/closest_point.hpp"
#include "rlw/tracking/thesis_seam_tracker.hpp"

namespace rlw::conformance {
namespace {

struct TrackingRunResult {
  TrackingCellUnderTest cell;
  TrackingReport report;
  std::string where;  ///< "tracker thesis, curved-sine"
};

// A fresh cell under the conditions, the tracker for it, and a real-time tracking run; nullopt after
// recording why not (a skip for kUnsupported, a problem otherwise).
std::optional<TrackingRunResult> runTracking(const TrackingCellFactory& cells, const TrackerFactory& trackers,
                                             const TrackingCellConditions& conditions, CheckOutcome& outcome,
                                             const std::function<void(TrackingCellUnderTest&, const TrackerProgress&)>& on_cycle = {}) {
  const std::string seam(toString(conditions.seam));
  Result<TrackingCellUnderTest> made = cells(conditions);
  if (!made.ok()) {
    if (made.error().kind() == ErrorKind::kUnsupported) {
      outcome.skipped = fmt::format("the cell cannot make the {} seam with {} robot errors{}: {}", seam,
                                    toString(conditions.robot_errors), conditions.compensate ? " and the IGM correction" : "",
                                    made.error().message());
    } else {
      outcome.problems.push_back(fmt::format("the cell factory failed: {}", made.error().describe()));
    }
    return std::nullopt;
  }
  TrackingRunResult run{std::move(*made), {}, {}};
  Result<std::unique_ptr<ISeamTracker>> tracker = trackers(run.cell);
  if (!tracker.ok()) {
    outcome.problems.push_back(fmt::format("the tracker factory failed: {}", tracker.error().describe()));
    return std::nullopt;
  }
  run.where = fmt::format("tracker {}, {}", (*tracker)->name(), seam);
  TrackingJob job = run.cell.job;
  job.mode = TrackingMode::kRealTimeTrack;
  job.keep_observations = true;
  if (on_cycle) job.on_cycle = [&](const TrackerProgress& p) { on_cycle(run.cell, p); };
  Result<TrackingReport> report =
      runSeamTracking(*run.cell.robot, *run.cell.sensor, *run.cell.laser, *run.cell.clock, **tracker, job);
  if (!report.ok()) {
    outcome.problems.push_back(fmt::format("the tracking run could not start: {}", report.error().describe()));
    return std::nullopt;
  }
  run.report = std::move(*report);
  if (run.report.error) outcome.problems.push_back(fmt::format("the tracking run failed: {}", run.report.error->describe()));
  return run;
}

/// The nominal arc length of every observation's sensor and seam location, in order.
struct Along {
  std::vector<double> sensor_mm;
  std::vector<double> location_mm;
  std::vector<double> location_off_mm;  ///< distance of the seam location from the nominal trajectory
};
Along alongNominal(const SeamModel& nominal, const std::vector<TrackedObservation>& log) {
  Along a;
  ClosestPointHint sensor_hint;
  ClosestPointHint location_hint;
  for (const TrackedObservation& t : log) {
    const SeamProjection s = closestPoint(nominal, t.observation.T_F_S.position(), sensor_hint);
    a.sensor_mm.push_back(nominal.arcLength(s.location));
    const SeamProjection g = closestPoint(nominal, t.observation.T_F_G.position(), location_hint);
    a.location_mm.push_back(nominal.arcLength(g.location));
    a.location_off_mm.push_back(g.distance_mm);
  }
  return a;
}

void addCounts(CheckOutcome& o, const TrackingReport& report, const std::string& where) {
  o.add({"results", static_cast<double>(report.results), std::nullopt, where});
  for (std::size_t v = 0; v < kTrackerVerdictCount; ++v) {
    const auto verdict = static_cast<TrackerVerdict>(v);
    o.add({fmt::format("tracker_{}", toString(verdict)), static_cast<double>(report.tracker.count(verdict)),
           std::nullopt, where});
  }
}

// The weld against the truth, or why it cannot be verified.
void addWeldFigures(CheckOutcome& o, const TrackingRunResult& run, double limit_mm) {
  const TrackingTruth& truth = run.cell.truth;
  if (!truth.true_seam || !truth.focal_points) {
    o.skipped = "not verified: the cell offers no truth of where the seam is and where the laser fired";
    return;
  }
  const std::vector<FocalSample> focal = truth.focal_points();
  const Result<WeldScore> score = scoreWeld(focal, *truth.true_seam);
  if (!score.ok()) {
    o.problems.push_back(fmt::format("the weld cannot be scored: {}", score.error().describe()));
    return;
  }
  o.add({"lateral_error_max_mm", score->lateral.max_mm, limit_mm, run.where});
  o.add({"focal_error_max_mm", score->focal.max_mm, limit_mm, run.where});
  o.add({"lateral_error_rms_mm", score->lateral.rms_mm, std::nullopt, run.where});
  o.add({"lateral_error_p95_mm", score->lateral.p95_mm, std::nullopt, run.where});
  o.add({"focal_error_rms_mm", score->focal.rms_mm, std::nullopt, run.where});
  o.add({"focal_error_p95_mm", score->focal.p95_mm, std::nullopt, run.where});
  o.add({"length_welded_mm", score->length_welded_mm, std::nullopt, run.where});
  // The ends of the actual seam may lie a little beyond the nominal one's: 2 mm unwelded at most.
  o.add({"unwelded_length_mm", score->seam_length_mm - score->length_welded_mm, 2.0, run.where});
  Series lateral{"weld errors along the seam", "lateral", "along the true seam (mm)", "error (mm)", {}, {}, false};
  Series focal_error{"weld errors along the seam", "focal", lateral.x_label, lateral.y_label, {}, {}, false};
  for (const WeldScoreSample& s : score->along) {
    if (!s.on_seam) continue;
    lateral.x.push_back(s.seam_at_mm);
    lateral.y.push_back(s.lateral_mm);
    focal_error.x.push_back(s.seam_at_mm);
    focal_error.y.push_back(s.focal_mm);
  }
  o.addSeries(std::move(lateral));
  o.addSeries(std::move(focal_error));
  if (!run.report.completed) o.problems.push_back("the weld did not run to the end of the seam");
}

}  // namespace

CheckOutcome checkKeepsTheSensorOnTheSeam(const TrackingCellFactory& cells, const TrackerFactory& trackers) {
  CheckOutcome o;
  const std::optional<TrackingRunResult> run = runTracking(cells, trackers, {}, o);
  if (!run) return o;
  const std::vector<TrackedObservation>& log = run->report.observations;
  const SeamModel& nominal = *run->cell.job.nominal;
  const Along along = alongNominal(nominal, log);
  double first = std::numeric_limits<double>::infinity();
  double last = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < log.size(); ++i) {
    if (log[i].verdict != TrackerVerdict::kAccepted) continue;
    first = std::min(first, along.location_mm[i]);
    last = std::max(last, along.location_mm[i]);
  }
  if (!(last > first)) {
    o.problems.push_back("the tracker accepted no seam location");
    return o;
  }
  // Off-sheet results while the sensor was over the stretch of seam the tracker followed.
  std::size_t offsheet = 0;
  std::string where = run->where;
  for (std::size_t i = 0; i < log.size(); ++i) {
    if (log[i].observation.features.onsheet) continue;
    if (along.sensor_mm[i] > first + 1.0 && along.sensor_mm[i] < last - 1.0) {
      if (offsheet++ == 0) where = fmt::format("{}, first at {:.1f} mm", run->where, along.sensor_mm[i]);
    }
  }
  o.add({"offsheet_results_on_seam", static_cast<double>(offsheet), 0.0, where});
  // The seam locations cover the nominal trajectory to its ends (3 mm for the actual seam's own
  // place, a few millimetres off the nominal one).
  o.add({"untracked_length_mm", nominal.length() - (last - first), 3.0, run->where});
  addCounts(o, run->report, run->where);
  if (!run->report.completed) o.problems.push_back("the weld did not run to the end of the seam");
  return o;
}

CheckOutcome checkDropsNothingItShouldNot(const TrackingCellFactory& cells, const TrackerFactory& trackers) {
  CheckOutcome o;
  TrackingCellConditions conditions;
  conditions.reorder_fraction = 0.03;
  conditions.loss_fraction = 0.02;
  const std::optional<TrackingRunResult> run = runTracking(cells, trackers, conditions, o);
  if (!run) return o;
  const std::vector<TrackedObservation>& log = run->report.observations;
  const SeamModel& nominal = *run->cell.job.nominal;
  const Along along = alongNominal(nominal, log);
  const SeamTrackerConfig rules;  // the thesis' thresholds (6.6.2)
  std::size_t wrongly_dropped = 0;
  std::size_t wrongly_kept = 0;
  std::size_t out_of_order = 0;
  std::string dropped_where = run->where;
  std::string kept_where = run->where;
  bool have_last = false;
  const SeamObservation* last = nullptr;
  double last_along = 0.0;
  for (std::size_t i = 0; i < log.size(); ++i) {
    const TrackedObservation& t = log[i];
    if (t.verdict == TrackerVerdict::kPastNominalEnd || t.verdict == TrackerVerdict::kNotTracking) continue;
    const SeamObservation& obs = t.observation;
    const bool older = have_last && (obs.trigger_index <= last->trigger_index || obs.t_sensor_ns <= last->t_sensor_ns);
    out_of_order += have_last && obs.trigger_index <= last->trigger_index ? 1 : 0;
    const bool drop = !obs.features.onsheet || older ||
                      (have_last && (obs.T_F_G.position() - last->T_F_G.position()).norm() < rules.min_spacing_mm) ||
                      along.location_off_mm[i] > rules.max_nominal_deviation_mm ||
                      (have_last && along.location_mm[i] < last_along - rules.min_spacing_mm);
    const bool accepted = t.verdict == TrackerVerdict::kAccepted;
    if (!drop && !accepted && wrongly_dropped++ == 0) {
      dropped_where = fmt::format("{}, trigger {} ({})", run->where, obs.trigger_index, toString(t.verdict));
    }
    if (drop && accepted && wrongly_kept++ == 0) kept_where = fmt::format("{}, trigger {}", run->where, obs.trigger_index);
    if (accepted) {
      have_last = true;
      last = &obs;
      last_along = along.location_mm[i];
    }
  }
  o.add({"wrongly_dropped_results", static_cast<double>(wrongly_dropped), 0.0, dropped_where});
  o.add({"wrongly_kept_results", static_cast<double>(wrongly_kept), 0.0, kept_where});
  o.add({"out_of_order_results", static_cast<double>(out_of_order), std::nullopt, run->where});
  addCounts(o, run->report, run->where);
  return o;
}

CheckOutcome checkStopsSmoothlyWhenResultsStop(const TrackingCellFactory& cells, const TrackerFactory& trackers) {
  CheckOutcome o;
  TrackingCellConditions conditions;
  conditions.seam = StandardSeam::kLine;
  bool stopped = false;
  double stopped_at_mm = 0.0;
  double reach_mm = 0.0;
  const std::optional<TrackingRunResult> run =
      runTracking(cells, trackers, conditions, o, [&](TrackingCellUnderTest& cell, const TrackerProgress& p) {
        if (stopped || !p.has_path || p.laser_at_mm < 0.4 * p.nominal_length_mm) return;
        stopped = true;  // the results stop coming: the sensor stops
        stopped_at_mm = p.laser_at_mm;
        reach_mm = p.reach_ahead_mm;
        if (const Status s = cell.sensor->stop(); !s) o.problems.push_back(fmt::format("ISensor::stop failed: {}", s.error().describe()));
      });
  if (!run) return o;
  if (!stopped) o.problems.push_back("the laser never got 40 % along the seam: the results were not stopped");
  const std::string where = fmt::format("{}, results stopped with the laser at {:.1f} mm", run->where, stopped_at_mm);
  o.add({"max_joint_acceleration_ratio", run->report.max_joint_acceleration_ratio, 1.0, where});
  o.add({"reach_ahead_when_results_stopped_mm", reach_mm, std::nullopt, where});
  const Result<RobotStatus> status = run->cell.robot->status();
  if (!status.ok()) {
    o.problems.push_back(fmt::format("IRobot::status failed: {}", status.error().describe()));
  } else {
    if (status->moving) o.problems.push_back("the robot is still moving after the run");
    if (status->last_stop != StopReason::kCompleted) {
      o.problems.push_back(fmt::format("the robot stopped by {}, not at the end of its path", toString(status->last_stop)));
    }
  }
  const Result<LaserStatus> laser = run->cell.laser->status();
  if (laser.ok() && laser->firing) o.problems.push_back("the laser still fires with the robot at rest");
  return o;
}

CheckOutcome checkTracksTheLineWithoutRobotErrors(const TrackingCellFactory& cells, const TrackerFactory& trackers) {
  CheckOutcome o;
  TrackingCellConditions conditions;
  conditions.seam = StandardSeam::kLine;
  const std::optional<TrackingRunResult> run = runTracking(cells, trackers, conditions, o);
  if (run) addWeldFigures(o, *run, kLineErrorLimitMm);
  return o;
}

CheckOutcome checkTracksTheCurvedSineWithTheCorrection(const TrackingCellFactory& cells,
                                                       const TrackerFactory& trackers) {
  CheckOutcome o;
  TrackingCellConditions conditions;
  conditions.seam = StandardSeam::kCurvedSine;
  conditions.robot_errors = ActualModelKind::kEncoderOffsets;
  conditions.compensate = true;
  const std::optional<TrackingRunResult> run = runTracking(cells, trackers, conditions, o);
  if (run) addWeldFigures(o, *run, kCurvedSineCorrectedLimitMm);
  return o;
}

}  // namespace rlw::conformance

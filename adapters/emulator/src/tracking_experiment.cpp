// tracking_experiment.cpp — real-time teaching and tracking of a standard seam on the emulated
// cell, scored by the weld record (rlw/emulator/tracking_experiment.hpp; thesis 6.6.6).
#include "rlw/emulator/tracking_experiment.hpp"

#include <fmt/format.h>

#include "rlw/emulator/emulated_cell.hpp"
#include "rlw/kinematics/first_order_igm_correction.hpp"
#include "rlw/tracking/thesis_seam_tracker.hpp"

namespace rlw {

TrackingExperiment TrackingExperiment::make(StandardSeam seam, TrackingMode mode) {
  TrackingExperiment e;
  e.seam = seam;
  e.mode = mode;
  // Table 6.1 (teaching) and 6.2 (tracking); the corner, which the thesis could not track, at its
  // teaching parameters.
  double speed = 50.0;
  double add_mm = 3.0;
  switch (seam) {
    case StandardSeam::kLine: speed = 100.0; add_mm = 10.0; break;
    case StandardSeam::kCorner: speed = 30.0; break;
    default: break;
  }
  e.sensor_speed_mm_s = speed;
  e.tracker.add_distance_mm = add_mm;
  e.tracker.min_spacing_mm = 0.2;
  e.tracker.fit_order = 2;
  e.tracker.fit_points = 32;
  e.tracker.weld_motion.linear_velocity_mm_s = speed;
  return e;
}

std::shared_ptr<const SeamModel> TrackingExperiment::nominal() const {
  return std::make_shared<const SeamModel>(*makeStandardSeam(seam, StandardSeamParameters{}));
}

ActualRobotModel TrackingExperiment::identifiedModel() const {
  const EmulatedCellConfig defaults = EmulatedCellConfig::defaults();
  const ActualRobotModel actual =
      ActualRobotModel::generate(defaults.robot.geometry, robot_errors, seed, defaults.actual_model_magnitudes);
  return partiallyIdentifiedModel(defaults.robot.geometry, actual, kIdentificationErrorLeft);
}

EmulatedCellConfig TrackingExperiment::cellConfig() const {
  EmulatedCellConfig config = EmulatedCellConfig::defaults();
  config.seed = seed;
  config.actual_model = robot_errors;
  config.actual_model_seed = seed;
  if (compensate) config.identified_model = identifiedModel();
  StandardSeamParameters actual;
  actual.T_B_H = actual.T_B_H * T_H_Ha;
  config.seams = {*makeStandardSeam(seam, actual)};
  config.T_N_L = T_N_L_mounted;
  config.T_N_S = T_N_S_mounted;
  return config;
}

TrackingJob TrackingExperiment::job() const {
  TrackingJob job;
  job.mode = mode;
  job.nominal = nominal();
  job.frame = Frame{"base", Pose::identity()};
  job.sensor_tool = Tool{"sensor", T_N_S_believed};
  job.laser_tool = Tool{"laser", T_N_L_believed};
  job.sensor_motion = tracker.weld_motion;
  job.sensor_motion.linear_velocity_mm_s = sensor_speed_mm_s;
  job.nominal_spacing_mm = std::max(tracker.add_distance_mm, 1.0);
  if (compensate) job.model = identifiedModel();
  return job;
}

Result<TrackingExperimentResult> runTrackingExperiment(const TrackingExperiment& experiment, ISeamTracker* tracker,
                                                       const std::function<void(std::string_view)>& progress) {
  Result<std::unique_ptr<EmulatedCell>> made = EmulatedCell::create(experiment.cellConfig());
  if (!made.ok()) return made.error();
  EmulatedCell& cell = **made;
  std::unique_ptr<ThesisSeamTracker> own;
  if (tracker == nullptr) {
    Result<std::unique_ptr<ThesisSeamTracker>> created = ThesisSeamTracker::create(experiment.tracker);
    if (!created.ok()) return created.error();
    own = std::move(*created);
    tracker = own.get();
  }
  TrackingJob job = experiment.job();
  if (progress) {
    double next_report_mm = 0.0;
    job.on_cycle = [&progress, next_report_mm](const TrackerProgress& p) mutable {
      if (p.sensor_at_mm >= next_report_mm) {
        progress(fmt::format("sensor at {:.0f} of {:.0f} mm, laser at {:.0f} mm{}", p.sensor_at_mm,
                             p.nominal_length_mm, p.laser_at_mm, p.finished ? " (seam taught)" : ""));
        next_report_mm = p.sensor_at_mm + 25.0;
      }
    };
  }
  Result<TrackingReport> report = runSeamTracking(cell.robot(), cell.sensor(), cell.laser(), cell, *tracker, job);
  if (!report.ok()) return report.error();
  TrackingExperimentResult out;
  out.report = std::move(*report);
  const std::span<const WeldSample> record = cell.weldRecord();
  out.weld.assign(record.begin(), record.end());
  out.weld_samples_dropped = cell.weldSamplesDropped();
  std::vector<FocalSample> focal;
  focal.reserve(out.weld.size());
  for (const WeldSample& w : out.weld) focal.push_back({w.t_ns, w.focal_point_mm});
  if (focal.empty()) {
    return Error(ErrorKind::kNotFound, out.report.error ? out.report.error->message() : "the laser never fired");
  }
  Result<WeldScore> score = scoreWeld(focal, cell.config().seams.front());
  if (!score.ok()) return score.error();
  out.score = std::move(*score);
  return out;
}

}  // namespace rlw

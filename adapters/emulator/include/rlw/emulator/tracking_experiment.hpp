// rlw/emulator/tracking_experiment.hpp — the real-time teaching and tracking experiments of thesis
// 6.6.6 on the emulated cell: a standard seam whose product lies a little off its nominal place,
// taught along the nominal trajectory and welded, or tracked and welded at once
// (runSeamTracking), scored by the weld record — where the laser's focal point really was while
// it fired — against the true seam.
//
// The nominal trajectory is the standard seam at its nominal place (kDefaultStandardSeamT_B_H);
// the product, and the actual seam with it, lies at T_H_Ha from there (by default 1 mm to the
// side, 0.5 mm low and turned 0.3° about the sheet's normal: 2 mm off at the end of 200 mm — "a few
// millimetres", thesis 6.6.1 and 6.6.6). Parameters of tables 6.1 and 6.2: seam location distance
// 0.2 mm, fit order 2, m = 32; the line at 100 mm/s adding a location every 10 mm, the corner at
// 30 mm/s and the curved sine at 50 mm/s every 3 mm. With `compensate` the emulated controller
// corrects its IGM to first order with an identified model, the true actual model with 10 % of
// each parameter's error left (thesis 7.2; rlw/kinematics/first_order_igm_correction.hpp), and the
// host synchronises with the same model.
#pragma once

#include <cstdint>
#include <functional>
#include <string_view>
#include <vector>

#include "rlw/core/result.hpp"
#include "rlw/emulator/emulated_cell_config.hpp"
#include "rlw/emulator/weld_sample.hpp"
#include "rlw/job/reference_tools.hpp"
#include "rlw/kinematics/actual_robot_model.hpp"
#include "rlw/seam/standard_seam.hpp"
#include "rlw/tracking/i_seam_tracker.hpp"
#include "rlw/tracking/seam_tracker_config.hpp"
#include "rlw/tracking/tracking_run.hpp"
#include "rlw/tracking/weld_score.hpp"

namespace rlw {

/// The fraction of each parameter's error an "identified" model keeps (thesis 7.2: an imperfect
/// identification).
inline constexpr double kIdentificationErrorLeft = 0.1;

struct TrackingExperiment {
  StandardSeam seam = StandardSeam::kLine;
  TrackingMode mode = TrackingMode::kRealTimeTrack;
  ActualModelKind robot_errors = ActualModelKind::kNominal;
  /// The first-order IGM correction with the identified model, in the controller and the host.
  bool compensate = false;
  std::uint64_t seed = 1;
  /// Where the product really is, in its nominal frame H.
  Pose T_H_Ha = Pose::translation(0.0, 1.0, -0.5) * Pose::rotZ(0.3 * 3.14159265358979323846 / 180.0);
  /// The sensor pass along the nominal trajectory and the weld (tables 6.1, 6.2).
  double sensor_speed_mm_s = 100.0;
  SeamTrackerConfig tracker;
  /// The head's tools as mounted on the emulated flange (the cell's truth: where the sensor looks
  /// from, where the laser fires) and as the host believes them (the job's). Both the reference
  /// tools by default; the emulated weld (rlw/emulator/weld_experiment.hpp) mounts them off their
  /// nominal and believes what its calibration found.
  Pose T_N_L_mounted = referenceLaserTool();
  Pose T_N_S_mounted = referenceSensorTool();
  Pose T_N_L_believed = referenceLaserTool();
  Pose T_N_S_believed = referenceSensorTool();

  /// The thesis' parameters for a seam and a mode (line, corner, curved-sine; tables 6.1, 6.2).
  static TrackingExperiment make(StandardSeam seam, TrackingMode mode);
  /// The cell: the actual seam in the scene, the robot errors, the correction.
  EmulatedCellConfig cellConfig() const;
  /// The nominal trajectory, in B.
  std::shared_ptr<const SeamModel> nominal() const;
  /// The identified model of `compensate`: the cell's actual model with kIdentificationErrorLeft
  /// of each parameter's error left.
  ActualRobotModel identifiedModel() const;
  /// The job runSeamTracking runs (with the identified model when compensating).
  TrackingJob job() const;
};

struct TrackingExperimentResult {
  TrackingReport report;
  WeldScore score;
  std::vector<WeldSample> weld;  ///< the weld record
  std::size_t weld_samples_dropped = 0;
};

/// Runs the experiment on a fresh cell with `tracker` (the thesis' tracker with the experiment's
/// config when null). Errors: those of making the cell and of runSeamTracking before it moved;
/// a run that fails midway is reported in the result (report.error), scored as far as it welded.
/// kNotFound when the laser never fired (nothing to score).
Result<TrackingExperimentResult> runTrackingExperiment(const TrackingExperiment& experiment,
                                                       ISeamTracker* tracker = nullptr,
                                                       const std::function<void(std::string_view)>& progress = {});

}  // namespace rlw

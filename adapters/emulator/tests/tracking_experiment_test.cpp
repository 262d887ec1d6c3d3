// tracking_experiment_test.cpp — real-time teaching and tracking on the emulated cell, scored by
// the weld record (rlw/emulator/tracking_experiment.hpp, rlw/tracking/tracking_run.hpp; thesis 6.6),
// and the first-order IGM correction of the emulated controller (thesis 7.2).
#include <algorithm>
#include <cmath>
#include <memory>

#include <gtest/gtest.h>

#include "allocation_counter.hpp"
#include "rlw/emulator/emulated_cell.hpp"
#include "rlw/emulator/tracking_experiment.hpp"
#include "rlw/job/reference_tools.hpp"
#include "rlw/kinematics/dgm.hpp"
#include "rlw/kinematics/first_order_igm_correction.hpp"
#include "rlw/seam/closest_point.hpp"
#include "rlw/tracking/thesis_seam_tracker.hpp"

namespace rlw {
namespace {

TrackingExperimentResult run(const TrackingExperiment& e) {
  Result<TrackingExperimentResult> r = runTrackingExperiment(e);
  EXPECT_TRUE(r.ok()) << r.error().describe();
  return std::move(*r);
}

// The experiment's cell and tracker, for runs that need a hand in the cell while it runs.
struct Rig {
  TrackingExperiment experiment;
  std::unique_ptr<EmulatedCell> cell;
  std::unique_ptr<ThesisSeamTracker> tracker;
  explicit Rig(const TrackingExperiment& e) : experiment(e) {
    cell = std::move(*EmulatedCell::create(e.cellConfig()));
    tracker = std::move(*ThesisSeamTracker::create(e.tracker));
  }
  Result<TrackingReport> run(const TrackingJob& job) {
    return runSeamTracking(cell->robot(), cell->sensor(), cell->laser(), *cell, *tracker, job);
  }
};

TEST(TrackingExperiment, TracksTheLineWithinHundredthsOfAMillimetre) {
  // Thesis 6.6.6: real-time tracking of the line, 100 mm/s, a location every 10 mm. The product is
  // 1 mm to the side, 0.5 mm low and turned 0.3°: the weld follows the actual seam, not the nominal.
  const TrackingExperimentResult r = run(TrackingExperiment::make(StandardSeam::kLine, TrackingMode::kRealTimeTrack));
  EXPECT_TRUE(r.report.completed);
  EXPECT_FALSE(r.report.error.has_value());
  EXPECT_LT(r.score.lateral.max_mm, 0.02);
  EXPECT_LT(r.score.focal.max_mm, 0.02);
  EXPECT_GT(r.score.length_welded_mm, 199.0);
  EXPECT_EQ(r.score.beyond_ends, 0U);
  EXPECT_EQ(r.report.path_points_refused, 0U);
  // The path reached well ahead of the laser all along: l less the filter's half window and a step.
  EXPECT_GT(r.report.min_reach_ahead_mm, 30.0);
  EXPECT_NEAR(r.report.look_ahead_mm, 55.0, 1e-9);
  // Nothing dropped but what the rules say: off-sheet before the seam began, and the results of the
  // sensor standing still during the laser's approach (too close).
  const TrackerCounters& n = r.report.tracker;
  EXPECT_EQ(n.count(TrackerVerdict::kTooFarFromNominal), 0U);
  EXPECT_EQ(n.count(TrackerVerdict::kOutOfOrder), 0U);
  EXPECT_EQ(n.count(TrackerVerdict::kBufferFull), 0U);
  EXPECT_GT(n.count(TrackerVerdict::kAccepted), 380U);
  EXPECT_LE(r.report.max_joint_acceleration_ratio, 1.0);
}

TEST(TrackingExperiment, TeachesTheLineAlongTheNominalAndWeldsIt) {
  const TrackingExperimentResult r = run(TrackingExperiment::make(StandardSeam::kLine, TrackingMode::kRealTimeTeach));
  EXPECT_TRUE(r.report.completed);
  EXPECT_LT(r.score.lateral.max_mm, 0.02);
  EXPECT_LT(r.score.focal.max_mm, 0.02);
  EXPECT_GT(r.score.length_welded_mm, 199.0);
  EXPECT_EQ(r.report.tracker.corrections_applied, 0U);  // teaching: no orientation correction
}

TEST(TrackingExperiment, TheIgmCorrectionCutsTheCurvedSineErrorOfEncoderOffsets) {
  // Thesis 6.6.6: about 0.5 mm on the curved sine with the robot's geometric errors; thesis 7.2:
  // a more accurate model should cut it. Here the correction with 10 % of each error left.
  TrackingExperiment e = TrackingExperiment::make(StandardSeam::kCurvedSine, TrackingMode::kRealTimeTrack);
  e.robot_errors = ActualModelKind::kEncoderOffsets;
  const TrackingExperimentResult plain = run(e);
  e.compensate = true;
  const TrackingExperimentResult corrected = run(e);
  EXPECT_TRUE(plain.report.completed);
  EXPECT_TRUE(corrected.report.completed);
  EXPECT_GT(plain.score.lateral.max_mm, 0.25);
  EXPECT_LT(corrected.score.lateral.max_mm, 0.1);
  EXPECT_LT(corrected.score.lateral.rms_mm, plain.score.lateral.rms_mm / 4.0);
  EXPECT_LT(corrected.score.focal.rms_mm, plain.score.focal.rms_mm / 4.0);
}

// The largest angle, over the images the sensor took on the true seam, between the laser line (y of
// the actual sensor frame) and the square to the seam there: asin |y_S · x_G|, x_G the seam's tangent.
double largestLineSkewDeg(EmulatedCell& cell) {
  const SeamModel& seam = cell.config().seams.front();
  double worst = 0.0;
  for (const AcquisitionTruth& a : cell.acquisitions()) {
    if (a.seam_index != 0) continue;
    ClosestPointHint hint = nearestBasePointHint(seam, a.T_B_S_actual.position());
    const SeamProjection at = closestPoint(seam, a.T_B_S_actual.position(), hint);
    if (at.before_start || at.beyond_end) continue;
    const Eigen::Vector3d y_S = a.T_B_S_actual.transformVector(Eigen::Vector3d::UnitY());
    const Eigen::Vector3d x_G = seam.frame(at.location).transformVector(Eigen::Vector3d::UnitX());
    worst = std::max(worst, radToDeg(std::asin(std::min(1.0, std::abs(y_S.dot(x_G))))));
  }
  return worst;
}

TEST(TrackingExperiment, TracksTheCornerOnlyBecauseTheEmulatedSensorSeesAtAnyAngle) {
  // Thesis 6.6.6: the corner could not be tracked in real time. Here it can, and the reason is
  // measured: to keep the sensor on the nominal trajectory 55 mm ahead, the correction turns the
  // tool to the chord, so at the corner the laser line crosses the seam far from square — which the
  // emulated sensor model measures at any angle and a real laser-line sensor does not (tracking.md).
  Rig corner(TrackingExperiment::make(StandardSeam::kCorner, TrackingMode::kRealTimeTrack));
  const Result<TrackingReport> report = corner.run(corner.experiment.job());
  ASSERT_TRUE(report.ok()) << report.error().describe();
  EXPECT_TRUE(report->completed);
  const double corner_skew_deg = largestLineSkewDeg(*corner.cell);
  EXPECT_GT(corner_skew_deg, 60.0);
  EXPECT_LT(corner_skew_deg, 75.0);
  const TrackingExperimentResult scored =
      run(TrackingExperiment::make(StandardSeam::kCorner, TrackingMode::kRealTimeTrack));
  EXPECT_LT(scored.score.lateral.max_mm, 0.2);
  EXPECT_GT(scored.score.length_welded_mm, 228.0);
  // On the line the line stays square to the seam within a few degrees.
  Rig line(TrackingExperiment::make(StandardSeam::kLine, TrackingMode::kRealTimeTrack));
  ASSERT_TRUE(line.run(line.experiment.job()).ok());
  EXPECT_LT(largestLineSkewDeg(*line.cell), 5.0);
}

TEST(TrackingExperiment, IsDeterministic) {
  const TrackingExperiment e = TrackingExperiment::make(StandardSeam::kLine, TrackingMode::kRealTimeTrack);
  const TrackingExperimentResult a = run(e);
  const TrackingExperimentResult b = run(e);
  ASSERT_EQ(a.weld.size(), b.weld.size());
  for (std::size_t i = 0; i < a.weld.size(); ++i) EXPECT_EQ(a.weld[i].focal_point_mm, b.weld[i].focal_point_mm);
}

TEST(TrackingRun, WhenResultsStopTheRobotStopsSmoothlyAtTheEndOfItsPath) {
  Rig rig(TrackingExperiment::make(StandardSeam::kLine, TrackingMode::kRealTimeTrack));
  TrackingJob job = rig.experiment.job();
  bool stopped = false;
  double stopped_at_mm = 0.0;
  double last_point_mm = 0.0;
  job.on_cycle = [&](const TrackerProgress& p) {
    if (!stopped && p.laser_at_mm > 80.0) {  // the sensor dies half-way
      ASSERT_TRUE(rig.cell->sensor().stop().ok());
      stopped = true;
      stopped_at_mm = p.laser_at_mm;
      last_point_mm = p.last_point_at_mm;
    }
  };
  const Result<TrackingReport> report = rig.run(job);
  ASSERT_TRUE(report.ok());
  EXPECT_TRUE(stopped);
  EXPECT_FALSE(report->completed);  // the seam was not welded to its end
  EXPECT_FALSE(report->error.has_value());
  const Result<RobotStatus> status = rig.cell->robot().status();
  EXPECT_FALSE(status->moving);
  EXPECT_EQ(status->last_stop, StopReason::kCompleted);  // at the end of its buffer, not by a fault
  // The weld ends at the last path point given out, well past where the results stopped.
  const std::span<const WeldSample> weld = rig.cell->weldRecord();
  ASSERT_FALSE(weld.empty());
  const SeamModel& truth = rig.cell->config().seams.front();
  const double end_mm = (weld.back().focal_point_mm - truth.position({0, 0.0})).norm();
  EXPECT_GT(end_mm, stopped_at_mm + 20.0);
  EXPECT_NEAR(end_mm, last_point_mm + 1.0, 12.0);  // the nominal and actual starts differ by ~1 mm
  // Smoothly: the desired joint velocities never change faster than the acceleration limits allow.
  EXPECT_LE(report->max_joint_acceleration_ratio, 1.0);
  EXPECT_GT(report->max_joint_acceleration_ratio, 0.0);
}

TEST(TrackingRun, RefusesToStartWithTheLaserInterlockOpen) {
  Rig rig(TrackingExperiment::make(StandardSeam::kLine, TrackingMode::kRealTimeTrack));
  rig.cell->setDoorClosed(false);
  const JointVector before = *rig.cell->robot().here();
  const Result<TrackingReport> report = rig.run(rig.experiment.job());
  ASSERT_FALSE(report.ok());
  EXPECT_EQ(report.error().kind(), ErrorKind::kRefused);
  EXPECT_EQ(*rig.cell->robot().here(), before);
  EXPECT_TRUE(rig.cell->weldRecord().empty());
}

TEST(TrackingRun, AnInterlockOpeningDuringTheWeldPutsTheLightOutAndStopsTheRobot) {
  Rig rig(TrackingExperiment::make(StandardSeam::kLine, TrackingMode::kRealTimeTrack));
  TrackingJob job = rig.experiment.job();
  Nanoseconds opened_at = -1;
  job.on_cycle = [&](const TrackerProgress& p) {
    if (opened_at < 0 && p.laser_at_mm > 60.0 && !rig.cell->weldRecord().empty()) {
      opened_at = rig.cell->now();
      rig.cell->setDoorClosed(false);
    }
  };
  const Result<TrackingReport> report = rig.run(job);
  ASSERT_TRUE(report.ok());
  ASSERT_GE(opened_at, 0);
  EXPECT_FALSE(report->completed);
  ASSERT_TRUE(report->error.has_value());
  EXPECT_EQ(report->error->kind(), ErrorKind::kRefused);
  EXPECT_FALSE(rig.cell->robot().status()->moving);
  for (const WeldSample& w : rig.cell->weldRecord()) EXPECT_LE(w.t_ns, opened_at);  // no light after it
}

TEST(IgmCorrection, TheEmulatedControllerPutsTheActualToolWhereItIsAsked) {
  // A straight move of the laser tool with the encoder-offsets arm: nominally the tool lands a few
  // tenths of a millimetre off; with the correction and the exact model, within micrometres; with
  // 10 % of the errors left, within a tenth of the uncorrected miss.
  const auto miss = [](const std::optional<ActualRobotModel>& identified) {
    EmulatedCellConfig config = EmulatedCellConfig::defaults();
    config.actual_model = ActualModelKind::kEncoderOffsets;
    config.identified_model = identified;
    std::unique_ptr<EmulatedCell> cell = std::move(*EmulatedCell::create(config));
    const SeamModel& seam = cell->config().seams.front();
    const Pose target = seam.frame(seam.locationAtArcLength(120.0));
    const Tool laser{"laser", referenceLaserTool()};
    EXPECT_TRUE(cell->robot().enablePower().ok());
    EXPECT_TRUE(cell->robot().moveJ(seam.frame(seam.locationAtArcLength(20.0)), laser, Frame{}, JointMotion{}).ok());
    EXPECT_TRUE(cell->sleepFor(3'000'000'000).ok());
    EXPECT_TRUE(cell->robot().moveL(target, laser, Frame{}, MotionDescriptor{}).ok());
    EXPECT_TRUE(cell->sleepFor(2'500'000'000).ok());
    EXPECT_FALSE(cell->robot().status()->moving);
    return (cell->actualToolPose(laser.T_N_T).position() - target.position()).norm();
  };
  const EmulatedCellConfig defaults = EmulatedCellConfig::defaults();
  const ActualRobotModel actual = ActualRobotModel::generate(defaults.robot.geometry, ActualModelKind::kEncoderOffsets, 1);
  const double nominal = miss(std::nullopt);
  const double exact = miss(actual);
  const double tenth = miss(partiallyIdentifiedModel(defaults.robot.geometry, actual, 0.1));
  EXPECT_GT(nominal, 0.2);
  EXPECT_LT(exact, 0.005);
  EXPECT_LT(tenth, 0.15 * nominal);
  EXPECT_GT(tenth, 0.05 * nominal);
}

TEST(IgmCorrection, JointTargetsAreReachedAndHereUsesTheIdentifiedModel) {
  EmulatedCellConfig config = EmulatedCellConfig::defaults();
  config.actual_model = ActualModelKind::kLinkAngles;
  const ActualRobotModel actual = ActualRobotModel::generate(config.robot.geometry, ActualModelKind::kLinkAngles, 1);
  config.identified_model = actual;
  std::unique_ptr<EmulatedCell> cell = std::move(*EmulatedCell::create(config));
  // At the start the arm rests where it was put, though the generator counts in nominal joints.
  EXPECT_LT((*cell->robot().here() - config.q_initial_rad).cwiseAbs().maxCoeff(), 3e-6);
  ASSERT_TRUE(cell->robot().enablePower().ok());
  const JointVector target = jointsFromDegrees((JointVector() << 10, 15, 80, -20, 60, 30).finished());
  ASSERT_TRUE(cell->robot().moveJ(target, JointMotion{}).ok());
  ASSERT_TRUE(cell->sleepFor(4'000'000'000).ok());
  EXPECT_LT((*cell->robot().here() - target).cwiseAbs().maxCoeff(), 3e-6);
  const Tool laser{"laser", referenceLaserTool()};
  EXPECT_TRUE(cell->robot().here(laser, Frame{})->isApprox(actual.dgm(*cell->robot().here()) * laser.T_N_T, 1e-9, 1e-12));
  // The corrected cycle does not allocate.
  ASSERT_TRUE(cell->robot().moveJ(config.q_initial_rad, JointMotion{}).ok());
  const test::AllocationCounter allocations;
  ASSERT_TRUE(cell->sleepFor(400'000'000).ok());
  EXPECT_EQ(allocations.count(), 0U);
}

}  // namespace
}  // namespace rlw

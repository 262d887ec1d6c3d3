// teaching_experiment_test.cpp — point-to-point teaching and re-teaching on the emulated cell,
// scored by its truth (rlw/emulator/teaching_experiment.hpp, rlw/teaching/*; thesis 5.2, 5.6).
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "rlw/emulator/emulated_cell.hpp"
#include "rlw/emulator/teaching_experiment.hpp"
#include "rlw/job/reference_tools.hpp"
#include "rlw/seam/closest_point.hpp"
#include "rlw/seam/standard_seam.hpp"
#include "rlw/teaching/point_to_point_teaching.hpp"
#include "rlw/teaching/reteaching.hpp"

namespace rlw {
namespace {

TeachingExperimentResult run(const TeachingExperiment& e) {
  Result<TeachingExperimentResult> r = runTeachingExperiment(e);
  EXPECT_TRUE(r.ok()) << r.error().describe();
  return std::move(*r);
}

TEST(TeachingExperiment, IdealTeachingLeavesOnlyTheSensorNoise) {
  // Thesis 5.6.1: without tool or robot errors the re-taught laser is off the seam only by the
  // sensor's noise and quantisation (table 3.1: ±10 µm noise, 12.5 µm steps on s_y, 5 µm on s_z).
  for (const TeachingAlgorithm algorithm : {TeachingAlgorithm::kTractrix, TeachingAlgorithm::kPolyfit}) {
    TeachingExperiment e;
    e.seam = StandardSeam::kCorner;
    e.algorithm = algorithm;
    const TeachingExperimentResult r = run(e);
    EXPECT_GT(r.taught.buffers.size(), 100U);
    EXPECT_GT(r.taught.length_mm, 228.0);
    EXPECT_LT(r.score.lateral.max_mm, 0.03) << toString(algorithm);
    EXPECT_LT(r.score.focal.max_mm, 0.03) << toString(algorithm);
    EXPECT_GT(r.score.length_welded_mm, 226.0);
  }
}

TEST(TeachingExperiment, ASensorToolPositionErrorIsAnOffsetOfTheWeld) {
  // Thesis 5.6.2: the sensor mounted 0.2 mm off in x, y and z: an offset of 0.2 mm across the seam
  // and in focus.
  TeachingExperiment e;
  e.tool_error = SensorToolError::kPosition;
  const TeachingExperimentResult r = run(e);
  EXPECT_NEAR(r.score.lateral.rms_mm, 0.2, 0.03);
  EXPECT_NEAR(r.score.focal.rms_mm, 0.2, 0.03);
}

TEST(TeachingExperiment, AToolPositionErrorIsTaughtToTheEndOfEverySeam) {
  // The last teach step is cut short to end on the length; polyfit once extrapolated it as a whole
  // step and, with the sensor 0.2 mm off, carried the sensor past the end of the corner seam.
  for (const StandardSeam seam : {StandardSeam::kCorner, StandardSeam::kSine, StandardSeam::kCurved}) {
    for (const TeachingAlgorithm algorithm : {TeachingAlgorithm::kTractrix, TeachingAlgorithm::kPolyfit}) {
      TeachingExperiment e;
      e.seam = seam;
      e.algorithm = algorithm;
      e.tool_error = SensorToolError::kPosition;
      const Result<TeachingExperimentResult> r = runTeachingExperiment(e);
      ASSERT_TRUE(r.ok()) << toString(seam) << " " << toString(algorithm) << ": " << r.error().describe();
      // Ended on its length (the polygon through the measured locations: their noise and the offset
      // on the curves make it up to 0.1 mm longer than the true seam's stretch).
      const double target_mm = makeStandardSeam(seam, StandardSeamParameters{})->length() - 2.0;
      EXPECT_GE(r->taught.length_mm, target_mm - 1e-3);
      EXPECT_LT(r->taught.length_mm, target_mm + 0.15);
    }
  }
}

TEST(TeachingExperiment, ASensorToolOrientationErrorMovesTheFocusByATenth) {
  // Thesis 5.6.2: the sensor turned 5° about each axis: "position errors around 0.1 mm", here in
  // focus (the turned diode plane measures the height off); across the seam the noise is left.
  TeachingExperiment e;
  e.tool_error = SensorToolError::kOrientation;
  const TeachingExperimentResult r = run(e);
  EXPECT_GT(r.score.focal.max_mm, 0.07);
  EXPECT_LT(r.score.focal.max_mm, 0.15);
  EXPECT_LT(r.score.lateral.max_mm, 0.03);
}

TEST(TeachingExperiment, EveryGeometricRobotModelStaysWithinTheThesisOrder) {
  // Thesis 5.6.3: up to 0.1 mm (encoder offsets about 0.1, arm lengths up to 0.1, link angles up to
  // 0.2); each well above the ideal case's noise (0.02 mm), so the model's error is what is seen.
  for (const ActualModelKind model :
       {ActualModelKind::kEncoderOffsets, ActualModelKind::kArmLengths, ActualModelKind::kLinkAngles}) {
    TeachingExperiment e;
    e.robot_errors = model;
    const TeachingExperimentResult r = run(e);
    EXPECT_LT(std::max(r.score.lateral.max_mm, r.score.focal.max_mm), 0.2) << toString(model);
    EXPECT_GT(std::max(r.score.lateral.max_mm, r.score.focal.max_mm), 0.025) << toString(model);
  }
}

TEST(Reteaching, ASensorAtTheToolMeasuresTheActualSeamAlongAnOffsetTrajectory) {
  // Thesis 5.2.2: re-teaching along a known trajectory — here one "by hand", the true seam shifted
  // 1 mm across and 0.5 mm up — with a sensor at the tool: every location sees the seam 1 mm to the
  // side, and eq. 5.1 puts it back on the true seam within the sensor's noise.
  TeachingExperiment e;
  Result<std::unique_ptr<EmulatedCell>> cell = EmulatedCell::create(e.cellConfig());
  ASSERT_TRUE(cell.ok());
  const SeamModel& seam = (*cell)->config().seams.front();
  ReteachingJob job;
  job.tool = Tool{"sensor", referenceSensorTool()};
  for (double s = 5.0; s <= 205.0; s += 20.0) {
    job.locations.push_back(seam.frame(seam.locationAtArcLength(s)) * Pose::translation(0.0, 1.0, 0.5));
  }
  job.sensor = &(*cell)->sensor();
  ASSERT_TRUE((*cell)->sensor().start(SensorMode::kTriggered).ok());
  const Result<std::vector<ReteachPoint>> points = reteachSeam((*cell)->robot(), **cell, job);
  ASSERT_TRUE(points.ok()) << points.error().describe();
  ASSERT_EQ(points->size(), job.locations.size());
  for (const ReteachPoint& p : *points) {
    ASSERT_TRUE(p.features.has_value() && p.features->onsheet);
    EXPECT_NEAR(std::abs(p.features->sy_mm), 1.0, 0.05);
    ASSERT_TRUE(p.T_F_G.has_value());
    ClosestPointHint hint = nearestBasePointHint(seam, p.T_F_G->position());
    EXPECT_LT(closestPoint(seam, p.T_F_G->position(), hint).distance_mm, 0.03);
  }
}

TEST(TeachingExperiment, TheCornerRunsJointFourIntoItsLimitAndTheWristIsUnwoundAtRest) {
  // The corner turns the tool 90° and winds joint 4 by about 110°; on the robot with encoder offsets
  // the tractrix's path takes it from −150° to −270° before the end. The refused step is taken
  // again after a turn of the wrist at rest, and the weld is as good as elsewhere.
  TeachingExperiment e;
  e.seam = StandardSeam::kCorner;
  e.algorithm = TeachingAlgorithm::kTractrix;
  e.robot_errors = ActualModelKind::kEncoderOffsets;
  const TeachingExperimentResult r = run(e);
  EXPECT_EQ(r.taught.wrist_unwindings, 1U);
  EXPECT_GT(r.taught.length_mm, 228.0);
  EXPECT_LT(r.score.lateral.max_mm, 0.25);
  EXPECT_GT(r.score.length_welded_mm, 226.0);
  // Without the robot's errors joint 4 stays within its range: nothing to unwind.
  e.robot_errors = ActualModelKind::kNominal;
  EXPECT_EQ(run(e).taught.wrist_unwindings, 0U);
}

TEST(TeachingExperiment, EncoderOffsetsGiveATenthOfAMillimetre) {
  // Thesis 5.6.3: the encoder-offsets model (0.06° on average): errors of about 0.1 mm, from the
  // different joint positions of teaching and welding 55 mm apart. A nominal arm gives a tenth.
  TeachingExperiment e;
  e.robot_errors = ActualModelKind::kEncoderOffsets;
  const TeachingExperimentResult r = run(e);
  EXPECT_GT(r.score.lateral.max_mm, 0.06);
  EXPECT_LT(r.score.lateral.max_mm, 0.25);
}

TEST(PointToPointTeaching, LeavingTheSeamEndsWithATypedErrorAndTheRobotAtRest) {
  TeachingExperiment e;
  Result<std::unique_ptr<EmulatedCell>> cell = EmulatedCell::create(e.cellConfig());
  ASSERT_TRUE(cell.ok());
  const SeamModel& seam = (*cell)->config().seams.front();
  TeachingJob job;
  job.sensor_tool = Tool{"sensor", referenceSensorTool()};
  // Started 20 mm beside the seam: the sensor (±7 mm) cannot see it.
  job.T_F_S_start = seam.frame(seam.locationAtArcLength(10.0)) * Pose::translation(0.0, 20.0, 0.0);
  job.length_mm = 50.0;
  const Result<TaughtSeam> taught = teachSeam((*cell)->robot(), (*cell)->sensor(), **cell, LaserLineSensorSpec::falldorfS5A(), job);
  ASSERT_FALSE(taught.ok());
  EXPECT_EQ(taught.error().kind(), ErrorKind::kNotFound);
  const Result<RobotStatus> status = (*cell)->robot().status();
  EXPECT_FALSE(status->moving);
  // The sensor is stopped again: it can be started.
  EXPECT_TRUE((*cell)->sensor().start(SensorMode::kTriggered).ok());
}

}  // namespace
}  // namespace rlw

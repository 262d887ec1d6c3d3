// teaching_experiment_test.cpp — point-to-point teaching and re-teaching on the emulated cell,
// scored by its truth (rlw/emulator/teaching_experiment.hpp, rlw/teaching/*; thesis 5.2, 5.6).
#include <gtest/gtest.h>

#include "rlw/emulator/emulated_cell.hpp"
#include "rlw/emulator/teaching_experiment.hpp"
#include "rlw/job/reference_tools.hpp"
#include "rlw/teaching/point_to_point_teaching.hpp"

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

// safety_test.cpp — the safety property of trajectory-based control (docs/interfaces.md, "Across a network"; thesis 6.3): if the host goes silent, the robot reaches the end of the Tool
// Trajectory Buffer and stops smoothly on its last location.
#include <gtest/gtest.h>

#include "cell_test_support.hpp"
#include "rlw/experiments/motion_experiment.hpp"
#include "rlw/experiments/motion_figures.hpp"
#include "rlw/kinematics/igm.hpp"

namespace rlw::test {
namespace {

TEST(Safety, WhenTheHostGoesSilentTheRobotStopsSmoothlyOnTheLastLocation) {
  auto cell = makeCell();
  // The line experiment's frame and tool; the host streams locations 10 mm apart.
  const MotionExperiment line = MotionExperiment::make(MotionExperimentKind::kLine);
  MotionDescriptor motion;
  motion.linear_velocity_mm_s = 100.0;
  const auto at = [&](int i) {
    return PathPoint{Pose::translation(10.0 * i, 0.0, 0.0), motion, Equipment{}};
  };
  ASSERT_TRUE(cell->robot().enablePower().ok());
  const Pose T_B_N = line.frame.T_B_F * at(0).T_F_T * line.tool.T_N_T.inverse();
  const Result<JointVector> q0 = igm(RobotSpec::rx90(), T_B_N, Configuration{}, *cell->robot().here());
  ASSERT_TRUE(q0.ok());
  ASSERT_TRUE(cell->robot().moveJ(*q0, JointMotion{}).ok());
  waitForRest(*cell);
  (void)drainSamples(cell->robot());

  std::vector<PathPoint> first = {at(1), at(2), at(3), at(4)};
  ASSERT_TRUE(cell->robot().startTrajectory(line.tool, line.frame, first).ok());
  int last = 4;
  std::vector<JointSample> samples;
  for (int k = 0; k < 5; ++k) {  // half a second of a host that keeps ahead: 20 mm per 100 ms
    ASSERT_TRUE(cell->sleepFor(100'000'000).ok());
    const std::vector<JointSample> more = drainSamples(cell->robot());
    samples.insert(samples.end(), more.begin(), more.end());
    const std::vector<PathPoint> next = {at(last + 1), at(last + 2)};
    ASSERT_TRUE(cell->robot().appendTrajectory(next).ok()) << "append " << k;
    last += 2;
  }
  // Silence. The robot carries on to the last location it was given and stops there.
  ASSERT_TRUE(statusOf(cell->robot()).moving);
  waitForRest(*cell, &samples);
  const RobotStatus s = statusOf(cell->robot());
  EXPECT_EQ(s.last_stop, StopReason::kCompleted);
  EXPECT_FALSE(s.last_error.has_value());
  EXPECT_TRUE(s.powered);

  const ToolMotion end = toolMotion(RobotSpec::rx90().geometry, line.tool, line.frame, samples.back());
  EXPECT_LT(end.T_F_T.distanceTo(at(last).T_F_T), 1e-6);
  EXPECT_LT(end.T_F_T.angleTo(at(last).T_F_T), 1e-9);
  EXPECT_EQ(samples.back().qd_desired_rad_s, JointVector::Zero());
  // Smoothly: within the descriptor's bounds all the way down (to the discrete cycle's rounding,
  // docs/motion.md), and the joint velocities continuous.
  const MotionFigures f = motionFigures(RobotSpec::rx90().geometry, line.tool, line.frame, samples, 4'000'000);
  EXPECT_LE(f.peak_linear_speed_mm_s, motion.linear_velocity_mm_s * 1.005);
  EXPECT_LE(f.peak_linear_acceleration_mm_s2, motion.linear_deceleration_mm_s2 * 1.02);
  const JointVector max_step = RobotSpec::rx90().limits.max_acceleration_rad_s2 * 0.004;
  for (std::size_t k = 1; k < samples.size(); ++k) {
    const JointVector step = (samples[k].qd_desired_rad_s - samples[k - 1].qd_desired_rad_s).cwiseAbs();
    ASSERT_TRUE((step.array() <= max_step.array()).all())
        << "joint velocity jumps at cycle " << samples[k].cycle;
  }
  // It stopped where the buffer ended, not before: the tool travelled the whole way.
  const ToolMotion start = toolMotion(RobotSpec::rx90().geometry, line.tool, line.frame, samples.front());
  EXPECT_GT(start.T_F_T.distanceTo(end.T_F_T), 10.0 * last - 0.01);
  // And the arm settles on it.
  ASSERT_TRUE(cell->sleepFor(300'000'000).ok());
  const JointSample rest = drainSamples(cell->robot()).back();
  EXPECT_LE((rest.q_measured_rad - rest.q_desired_rad).cwiseAbs().maxCoeff(), 2e-6);
}

}  // namespace
}  // namespace rlw::test

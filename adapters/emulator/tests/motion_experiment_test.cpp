// motion_experiment_test.cpp — the experiments of thesis 6.4.4 on the emulated robot: the desired
// motion keeps the motion descriptor's bounds and behaves as figures 6.6 and 6.9 show, and the
// joint controller tracks it as figure 6.10 measured: better than 0.05 mm at constant velocity,
// a few tenths of a millimetre at most while accelerating.
#include "rlw/experiments/motion_experiment.hpp"

#include <gtest/gtest.h>

#include "cell_test_support.hpp"
#include "rlw/experiments/motion_figures.hpp"
#include "rlw/experiments/robot_drive.hpp"

namespace rlw::test {
namespace {

struct Measured {
  MotionExperiment experiment;
  MotionRun run;
  MotionFigures figures;
};

Measured measure(MotionExperimentKind kind) {
  auto cell = makeCell();
  Measured m{MotionExperiment::make(kind), {}, {}};
  Result<MotionRun> run = runMotionExperiment(cell->robot(), *cell, m.experiment);
  EXPECT_TRUE(run.ok()) << (run.ok() ? "" : run.error().describe());
  if (!run.ok()) return m;
  m.run = std::move(*run);
  m.figures = motionFigures(m.run.info.spec.geometry, m.experiment.tool, m.experiment.frame, m.run.samples,
                            m.run.info.cycle_time_ns);
  return m;
}

ToolMotion motionAt(const Measured& m, const JointSample& s) {
  return toolMotion(m.run.info.spec.geometry, m.experiment.tool, m.experiment.frame, s);
}

std::vector<SpeedsOverCycle> speedsOf(const Measured& m) {
  return desiredToolSpeeds(m.run.info.spec.geometry, m.experiment.tool, m.experiment.frame, m.run.samples,
                           m.run.info.cycle_time_ns);
}

TEST(MotionExperiment, NamesRoundTrip) {
  for (const MotionExperimentKind k : {MotionExperimentKind::kLine, MotionExperimentKind::kCorner}) {
    EXPECT_EQ(*motionExperimentFromName(toString(k)), k);
  }
  EXPECT_EQ(motionExperimentFromName("sine").error().kind(), ErrorKind::kNotFound);
  EXPECT_EQ(MotionExperiment::make(MotionExperimentKind::kLine).locations.size(), 5U);
  EXPECT_EQ(MotionExperiment::make(MotionExperimentKind::kCorner).locations.size(), 7U);
}

TEST(MotionExperiment, LineKeepsEverySegmentsSpeedAndTheAccelerationBound) {
  const Measured m = measure(MotionExperimentKind::kLine);
  ASSERT_FALSE(m.run.samples.empty());
  const MotionFigures& f = m.figures;
  // The programmed bounds are reached and held, to the discrete cycle's rounding (docs/motion.md).
  EXPECT_LE(f.peak_linear_speed_mm_s, 100.0 * 1.005);
  EXPECT_GT(f.peak_linear_speed_mm_s, 99.9);
  EXPECT_LE(f.peak_linear_acceleration_mm_s2, 1000.0 * 1.02);
  EXPECT_GT(f.peak_linear_acceleration_mm_s2, 990.0);
  EXPECT_LT(f.peak_angular_speed_rad_s, 1e-6);
  // Figure 6.6: each segment within its own speed, and the speed reached where there is room.
  const double bound[] = {50.0, 100.0, 25.0, 100.0};
  const double start[] = {0.0, 50.0, 150.0, 200.0};
  double reached[] = {0.0, 0.0, 0.0, 0.0};
  const std::vector<SpeedsOverCycle> speeds = speedsOf(m);
  for (std::size_t k = 1; k < m.run.samples.size(); ++k) {
    const ToolMotion t = motionAt(m, m.run.samples[k]);
    const double x = t.T_F_T.position().x();
    const double v = speeds[k].linear_mm_s;
    for (std::size_t i = 0; i < 4; ++i) {
      if (x >= start[i] && (i == 3 || x <= start[i + 1])) {
        EXPECT_LE(v, bound[i] * 1.005) << "segment " << i + 1 << " at x = " << x;
        reached[i] = std::max(reached[i], v);
      }
    }
  }
  for (std::size_t i = 0; i < 4; ++i) EXPECT_GT(reached[i], 0.999 * bound[i]) << "segment " << i + 1;
  // Tracking (figure 6.10): small at constant velocity, a few tenths at most.
  EXPECT_LT(f.max_tracking_error_constant_velocity_mm, 0.05);
  EXPECT_LT(f.max_tracking_error_mm, 0.4);
  EXPECT_GT(f.max_tracking_error_mm, 0.05);  // the joint controller lags: it is not ideal
  // At rest on the last location at the end.
  const ToolMotion end = motionAt(m, m.run.samples.back());
  EXPECT_LT(end.T_F_T.distanceTo(m.experiment.locations.back().T_F_T), 1e-6);
}

TEST(MotionExperiment, CornerSlowsDownForTheRotationAndTracksLikeTheThesis) {
  const Measured m = measure(MotionExperimentKind::kCorner);
  ASSERT_FALSE(m.run.samples.empty());
  const MotionFigures& f = m.figures;
  EXPECT_LE(f.peak_linear_speed_mm_s, 100.0 * 1.005);
  EXPECT_GT(f.peak_linear_speed_mm_s, 99.9);
  EXPECT_LE(f.peak_angular_speed_rad_s, degToRad(60.0) * 1.005);
  EXPECT_GT(f.peak_angular_speed_rad_s, degToRad(59.9));
  EXPECT_LE(f.peak_linear_acceleration_mm_s2, 1000.0 * 1.02);
  EXPECT_LE(f.peak_angular_acceleration_rad_s2, degToRad(600.0) * 1.02);
  // Figure 6.9: in the arc the rotation bound governs, v = R ω ≤ 50 mm · 60°/s = 52.4 mm/s.
  double v_mid_arc = 0.0;
  double closest = 1e9;
  const std::vector<SpeedsOverCycle> speeds = speedsOf(m);
  for (std::size_t k = 1; k < m.run.samples.size(); ++k) {
    const ToolMotion t = motionAt(m, m.run.samples[k]);
    const double heading = radToDeg(t.T_F_T.eulerXyz().rz);
    if (std::abs(heading - 45.0) < closest) {
      closest = std::abs(heading - 45.0);
      v_mid_arc = speeds[k].linear_mm_s;
    }
  }
  EXPECT_LT(v_mid_arc, 52.4 + 0.5);
  EXPECT_GT(v_mid_arc, 51.0);
  EXPECT_LT(f.max_tracking_error_constant_velocity_mm, 0.05);  // on the straights, as the thesis
  // In the arc, turning steadily at 60°/s, the flange swings round the tool at about 0.3 m/s; the
  // 12 Hz joint controller lags its acceleration by ω² r / ω_n² ≈ 0.05 mm (docs/emulator.md).
  EXPECT_GT(f.max_tracking_error_constant_rotation_mm, 0.03);
  EXPECT_LT(f.max_tracking_error_constant_rotation_mm, 0.08);
  EXPECT_LT(f.max_tracking_error_mm, 0.4);
  EXPECT_GT(f.max_tracking_error_mm, 0.05);
  const ToolMotion end = motionAt(m, m.run.samples.back());
  EXPECT_LT(end.T_F_T.distanceTo(m.experiment.locations.back().T_F_T), 1e-6);
  EXPECT_LT(end.T_F_T.angleTo(m.experiment.locations.back().T_F_T), 1e-9);
}

TEST(MotionExperiment, TheRunStartsAtRestOnTheFirstLocation) {
  const Measured m = measure(MotionExperimentKind::kCorner);
  ASSERT_GT(m.run.samples.size(), 2U);
  const JointSample& first = m.run.samples.front();
  EXPECT_EQ(first.qd_desired_rad_s, JointVector::Zero());
  EXPECT_LT(motionAt(m, first).T_F_T.distanceTo(m.experiment.locations.front().T_F_T), 1e-6);
  EXPECT_LT(motionAt(m, first).tracking_error_mm, 0.005);  // settled
  for (std::size_t k = 1; k < m.run.samples.size(); ++k) {
    ASSERT_EQ(m.run.samples[k].cycle, m.run.samples[k - 1].cycle + 1);
  }
}

// The drive loop's refusals: no tick without a cycle time, a timeout while the robot still moves,
// a start the arm cannot reach named with its reason — and nothing moved by the refused start.
TEST(RobotDrive, RefusesNoTimeTimesOutAndNamesAStartOutOfReach) {
  auto cell = makeCell();
  RobotDrive timeless(cell->robot(), *cell, 0, 5);
  EXPECT_EQ(timeless.tick(nullptr).error().kind(), ErrorKind::kInvalidArgument);

  RobotDrive drive(cell->robot(), *cell, 4'000'000, 5);
  const JointVector q0 = *cell->robot().here();
  const Result<RobotStatus> moving = [&] {
    EXPECT_TRUE(cell->robot().enablePower().ok());
    JointVector far = q0;
    far[0] += 1.0;
    EXPECT_TRUE(cell->robot().moveJ(far, JointMotion{}).ok());
    return drive.untilRest(40'000'000, nullptr);  // 40 ms: a 1 rad joint move takes longer
  }();
  ASSERT_FALSE(moving.ok());
  EXPECT_EQ(moving.error().kind(), ErrorKind::kTimeout);
  ASSERT_TRUE(drive.untilRest(60'000'000'000, nullptr).ok());
  // At rest already: one tick passes. The calibrations and teaching wait with it after every move;
  // that the wait starts with a tick costs them nothing, as a robot reports a command it accepted
  // as moving at once.
  const Nanoseconds t_rest = cell->now();
  const Result<RobotStatus> rest = drive.untilRest(60'000'000'000, nullptr);
  ASSERT_TRUE(rest.ok());
  EXPECT_FALSE(rest->moving);
  EXPECT_EQ(rest->last_stop, StopReason::kCompleted);
  EXPECT_EQ(cell->now(), t_rest + drive.tickNs());
  ASSERT_TRUE(cell->robot().moveJ(q0, JointMotion{}).ok());
  EXPECT_TRUE(statusOf(cell->robot()).moving);
  ASSERT_TRUE(drive.untilRest(60'000'000'000, nullptr).ok());

  const JointVector q_rest = *cell->robot().here();
  const Status unreachable = drive.moveToRest(RobotSpec::rx90(), Pose::translation(5000.0, 0.0, 0.0), 60'000'000'000,
                                              "the far start");
  ASSERT_FALSE(unreachable.ok());
  EXPECT_EQ(unreachable.error().message().rfind("the far start does not suit this robot: ", 0), 0U)
      << unreachable.error().message();
  EXPECT_EQ(*cell->robot().here(), q_rest);
}

}  // namespace
}  // namespace rlw::test

// oscillation_test.cpp — the sine motion of the synchronisation experiment: a pure sine between
// smooth ramps, exact in time, within the joint limits, refused when too fast
// (rlw/motion/oscillation.hpp via MotionController).
#include <cmath>

#include <gtest/gtest.h>

#include "motion_test_support.hpp"

namespace rlw {
namespace {

TEST(Oscillation, IsASineInTimeAlongTheToolAxis) {
  const Pose start = test::toolAt(100, 0);
  auto c = test::controllerAt(start);
  OscillationMove move;
  move.amplitude_mm = 2.0;
  move.frequency_hz = 1.5;
  move.periods = 6;
  ASSERT_TRUE(c->oscillate(test::laserTool(), test::workFrame(), move).ok());
  const test::Recorded r = test::runToRest(*c);
  EXPECT_NEAR(static_cast<double>(r.setpoints.size()) * 0.004, 4.0, 0.004);
  double worst_mm = 0;
  JointVector previous_q = test::jointsAt(start);
  JointVector previous_qd = JointVector::Zero();
  double worst_consistency = 0;
  for (std::size_t k = 0; k < r.tool.size(); ++k) {
    const double t = 0.004 * static_cast<double>(k + 1);
    const Pose T_S0_T = start.inverse() * r.tool[k];
    // In the middle periods, y = A sin(2π f t) exactly; x, z and the orientation stay put.
    if (t > 1.0 / 1.5 && t < 4.0 - 1.0 / 1.5) {
      worst_mm = std::max(worst_mm, std::abs(T_S0_T.position().y() - 2.0 * std::sin(2 * kPi * 1.5 * t)));
    }
    EXPECT_LT(std::hypot(T_S0_T.position().x(), T_S0_T.position().z()), 1e-6);
    EXPECT_LT(T_S0_T.angleTo(Pose::identity()), 1e-9);
    const Setpoint& sp = r.setpoints[k];
    worst_consistency = std::max(
        worst_consistency, (sp.q_rad - previous_q - 0.002 * (sp.qd_rad_s + previous_qd)).cwiseAbs().maxCoeff());
    previous_q = sp.q_rad;
    previous_qd = sp.qd_rad_s;
  }
  EXPECT_LT(worst_mm, 1e-6);
  EXPECT_LT(worst_consistency, 1e-6);
  EXPECT_LT(r.tool.back().distanceTo(start), 1e-6);  // back at the start, at rest
  EXPECT_EQ(r.setpoints.back().qd_rad_s.norm(), 0.0);
  EXPECT_EQ(c->lastStop(), StopReason::kCompleted);
}

TEST(Oscillation, TooFastForTheJointsIsRefusedAndChangesNothing) {
  auto c = test::controllerAt(test::toolAt(100, 0));
  const JointVector q = c->desiredJoints();
  OscillationMove move;
  move.amplitude_mm = 50.0;
  move.frequency_hz = 10.0;  // 3 m/s peak: far beyond the joints
  const Status s = c->oscillate(test::laserTool(), test::workFrame(), move);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().kind(), ErrorKind::kJointLimit);
  EXPECT_NE(s.error().message().find("lower the amplitude or the frequency"), std::string_view::npos);
  EXPECT_FALSE(c->moving());
  EXPECT_EQ(c->desiredJoints(), q);
  move.periods = 2;
  EXPECT_EQ(c->oscillate(test::laserTool(), test::workFrame(), move).error().kind(), ErrorKind::kInvalidArgument);
}

TEST(Oscillation, MoreThanTenMinutesIsRefusedBeforeAnyWork) {
  OscillationMove move;
  move.frequency_hz = 1e-10;  // 6e10 s: cycles that no int counts
  const Status s = move.validate();
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().kind(), ErrorKind::kInvalidArgument);
  EXPECT_NE(s.error().message().find("at most 600 s"), std::string_view::npos) << s.error().message();
  move.frequency_hz = 6.0 / 600.0;  // exactly ten minutes
  EXPECT_TRUE(move.validate().ok());
  move.periods = 7;
  EXPECT_FALSE(move.validate().ok());
}

TEST(Oscillation, StopSlowsItsClockToAStandstill) {
  auto c = test::controllerAt(test::toolAt(100, 0));
  ASSERT_TRUE(c->oscillate(test::laserTool(), test::workFrame(), OscillationMove{}).ok());
  for (int k = 0; k < 300; ++k) c->cycle();
  c->stop(StopReason::kStopRequested, false);
  const test::Recorded r = test::runToRest(*c);
  EXPECT_LE(r.setpoints.size(), 27U);  // 0.1 s ramp
  EXPECT_EQ(c->lastStop(), StopReason::kStopRequested);
  EXPECT_EQ(r.setpoints.back().qd_rad_s.norm(), 0.0);
}

}  // namespace
}  // namespace rlw

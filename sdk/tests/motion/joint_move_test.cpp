// joint_move_test.cpp — the synchronised trapezoidal joint move (rlw/motion/joint_move.hpp).
#include <cmath>

#include <gtest/gtest.h>

#include "../support/test_cycle.hpp"

#include "rlw/core/units.hpp"
#include "rlw/motion/joint_move.hpp"

namespace rlw {
namespace {

using test::kCycleNs;
constexpr double kJointMoveTs = 0.004;

struct MoveRun {
  std::vector<JointVector> q;
  std::vector<JointVector> qd;
};

MoveRun runToEnd(JointMove& m) {
  MoveRun r;
  for (int k = 0; k < 100000 && !m.done(); ++k) {
    JointVector qd;
    r.q.push_back(m.next(qd));
    r.qd.push_back(qd);
  }
  return r;
}

TEST(JointMove, AllJointsArriveTogetherWithinTheirLimits) {
  const RobotSpec spec = RobotSpec::rx90();
  const JointVector from = JointVector::Zero();
  JointVector to;
  to << degToRad(90), degToRad(-30), degToRad(45), degToRad(180), degToRad(20), degToRad(-200);
  const JointMotion motion{0.8, 0.6};
  Result<JointMove> m = JointMove::plan(spec, from, to, motion, kCycleNs);
  ASSERT_TRUE(m.ok());
  const MoveRun r = runToEnd(*m);
  ASSERT_FALSE(r.q.empty());
  EXPECT_LT((r.q.back() - to).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_EQ(r.qd.back().norm(), 0.0);
  EXPECT_NEAR(static_cast<double>(r.q.size()) * kJointMoveTs, m->durationS(), kJointMoveTs);
  JointVector previous_qd = JointVector::Zero();
  JointVector previous_q = from;
  for (std::size_t k = 0; k < r.q.size(); ++k) {
    for (int j = 0; j < kJointCount; ++j) {
      ASSERT_LE(std::abs(r.qd[k][j]), motion.velocity_scale * spec.limits.max_velocity_rad_s[j] * (1 + 1e-12));
      ASSERT_LE(std::abs(r.qd[k][j] - previous_qd[j]) / kJointMoveTs,
                motion.acceleration_scale * spec.limits.max_acceleration_rad_s2[j] * (1 + 1e-9));
    }
    // All joints are at the same fraction of their travel: they start and arrive together.
    const JointVector fraction = (r.q[k] - from).cwiseQuotient(to - from);
    EXPECT_LT(fraction.maxCoeff() - fraction.minCoeff(), 1e-12) << k;
    // Positions and velocities agree (trapezoid rule, exact for a piecewise linear velocity except
    // at the corners of the profile).
    EXPECT_LT((r.q[k] - previous_q - 0.5 * kJointMoveTs * (r.qd[k] + previous_qd)).cwiseAbs().maxCoeff(), 1e-4);
    previous_qd = r.qd[k];
    previous_q = r.q[k];
  }
}

TEST(JointMove, TheSlowestJointSetsThePace) {
  const RobotSpec spec = RobotSpec::rx90();
  JointVector to = JointVector::Zero();
  to[1] = degToRad(100);  // joint 2: 200 deg/s at most
  const JointMotion full{1.0, 1.0};
  Result<JointMove> m = JointMove::plan(spec, JointVector::Zero(), to, full, kCycleNs);
  ASSERT_TRUE(m.ok());
  // Trapezoid: 100° at 200 deg/s with 800 deg/s²: 0.25 s up, 0.25 s flat, 0.25 s down.
  EXPECT_NEAR(m->durationS(), 0.75, 1e-9);
  const MoveRun r = runToEnd(*m);
  double peak = 0;
  for (const JointVector& qd : r.qd) peak = std::max(peak, qd[1]);
  EXPECT_NEAR(radToDeg(peak), 200.0, 1e-6);
}

TEST(JointMove, StopDeceleratesAlongTheMoveAndEndsBeforeTheTarget) {
  const RobotSpec spec = RobotSpec::rx90();
  JointVector to = JointVector::Zero();
  to[0] = degToRad(120);
  Result<JointMove> m = JointMove::plan(spec, JointVector::Zero(), to, JointMotion{0.5, 0.5}, kCycleNs);
  ASSERT_TRUE(m.ok());
  JointVector qd;
  for (int k = 0; k < 100; ++k) m->next(qd);
  const double v0 = qd[0];
  ASSERT_GT(v0, 0.0);
  m->stop(1.0);
  const MoveRun r = runToEnd(*m);
  double previous = v0;
  for (const JointVector& v : r.qd) {
    EXPECT_LE((previous - v[0]) / kJointMoveTs, 0.5 * spec.limits.max_acceleration_rad_s2[0] * (1 + 1e-9));
    previous = v[0];
  }
  EXPECT_EQ(r.qd.back()[0], 0.0);
  EXPECT_LT(r.q.back()[0], to[0]);
  // The rest position holds afterwards.
  EXPECT_EQ(m->next(qd)[0], r.q.back()[0]);
}

TEST(JointMove, RefusesTargetsOutOfRangeAndBadScales) {
  const RobotSpec spec = RobotSpec::rx90();
  JointVector to = JointVector::Zero();
  to[4] = degToRad(130);  // joint 5 reaches +120°
  const Result<JointMove> out_of_range = JointMove::plan(spec, JointVector::Zero(), to, JointMotion{}, kCycleNs);
  ASSERT_FALSE(out_of_range.ok());
  EXPECT_EQ(out_of_range.error().kind(), ErrorKind::kJointLimit);
  EXPECT_NE(out_of_range.error().message().find("joint 5"), std::string_view::npos);
  EXPECT_EQ(JointMove::plan(spec, JointVector::Zero(), JointVector::Zero(), JointMotion{1.5, 0.5}, kCycleNs).error().kind(),
            ErrorKind::kInvalidArgument);
  // A move to where the robot is: done at once.
  Result<JointMove> none = JointMove::plan(spec, JointVector::Zero(), JointVector::Zero(), JointMotion{}, kCycleNs);
  ASSERT_TRUE(none.ok());
  EXPECT_TRUE(none->done());
}

}  // namespace
}  // namespace rlw

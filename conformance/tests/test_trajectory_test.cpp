// test_trajectory_test.cpp — the suite's trajectories fit the arms it certifies: an RX90 and an
// RX130 with the thesis' laser tool follow every one in lefty-above-positive, well inside the joint
// limits and away from the wrist singularity; the random paths are reproducible.
#include "rlw/conformance/test_trajectory.hpp"

#include <algorithm>

#include <gtest/gtest.h>

#include "rlw/core/units.hpp"
#include "rlw/geometry/quaternion.hpp"
#include "rlw/kinematics/igm.hpp"

namespace rlw::conformance::test {
namespace {

// The smallest distance, over the trajectory sampled every 2 % of each segment, from a joint limit
// and from the wrist singularity q5 = 0; fails when a pose cannot be reached.
double smallestMarginDeg(const RobotSpec& spec, const TestTrajectory& t) {
  constexpr Configuration kConfiguration{Shoulder::kLefty, Elbow::kAbove, Wrist::kPositive};
  double margin = 180.0;
  JointVector reference = JointVector::Zero();
  Pose from = t.T_F_T_start;
  for (const PathPoint& p : t.points) {
    for (int i = 0; i <= 50; ++i) {
      const double s = i / 50.0;
      const Pose T_F_T((1.0 - s) * from.position() + s * p.T_F_T.position(),
                       slerp(from.orientation(), p.T_F_T.orientation(), s));
      const Result<JointVector> q =
          igm(spec, t.frame.T_B_F * T_F_T * t.tool.T_N_T.inverse(), kConfiguration, reference);
      if (!q.ok()) {
        ADD_FAILURE() << t.name << " on " << spec.name << ": " << q.error().describe();
        return 0.0;
      }
      reference = *q;
      const JointVector to_limits = (*q - spec.limits.min_rad).cwiseMin(spec.limits.max_rad - *q);
      margin = std::min({margin, radToDeg(to_limits.minCoeff()), radToDeg(std::abs((*q)[4]))});
    }
    from = p.T_F_T;
  }
  return margin;
}

TEST(TestTrajectories, FitAnRx90AndAnRx130WithTwentyDegreesToSpare) {
  for (const RobotSpec& spec : {RobotSpec::rx90(), RobotSpec::rx130()}) {
    for (const TestTrajectory& t :
         {lineTrajectory(spec), cornerTrajectory(spec), stopTrajectory(spec),
          randomSmoothTrajectory(spec, 2007, 10), randomSmoothTrajectory(spec, 2008, 13),
          randomSmoothTrajectory(spec, 2009, 10)}) {
      EXPECT_GE(smallestMarginDeg(spec, t), 20.0) << t.name << " on " << spec.name;
    }
  }
}

TEST(TestTrajectories, TheThesisExperimentsHaveTheirLocations) {
  const RobotSpec spec = RobotSpec::rx90();
  const TestTrajectory line = lineTrajectory(spec);
  ASSERT_EQ(line.points.size(), 4U);  // L2 … L5; L1 is the start
  EXPECT_NEAR(line.points.back().T_F_T.position().x(), 300.0, 1e-12);
  EXPECT_EQ(line.points[2].motion.linear_velocity_mm_s, 25.0);
  const TestTrajectory corner = cornerTrajectory(spec);
  ASSERT_EQ(corner.points.size(), 6U);  // 7 locations, 6 segments
  EXPECT_NEAR(corner.T_F_T_start.angleTo(corner.points.back().T_F_T), degToRad(90.0), 1e-12);
  EXPECT_TRUE(Pose::translation(150.0, 150.0, 0.0)
                  .isApprox(Pose::translation(corner.points.back().T_F_T.position())));
}

TEST(TestTrajectories, TheSameSeedGivesTheSamePath) {
  const RobotSpec spec = RobotSpec::rx90();
  const TestTrajectory a = randomSmoothTrajectory(spec, 7, 10);
  const TestTrajectory b = randomSmoothTrajectory(spec, 7, 10);
  const TestTrajectory c = randomSmoothTrajectory(spec, 8, 10);
  ASSERT_EQ(a.points.size(), 10U);
  for (std::size_t i = 0; i < a.points.size(); ++i) {
    EXPECT_TRUE(a.points[i].T_F_T.isApprox(b.points[i].T_F_T, 0.0, 0.0));
    EXPECT_EQ(a.points[i].motion, b.points[i].motion);
  }
  EXPECT_FALSE(a.points.back().T_F_T.isApprox(c.points.back().T_F_T));
}

}  // namespace
}  // namespace rlw::conformance::test

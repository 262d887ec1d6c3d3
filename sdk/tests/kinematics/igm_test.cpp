// igm_test.cpp — the IGM: DGM(IGM(T)) == T for all eight configurations, IGM(DGM(q)) contains q,
// configurations, singularities and unreachable poses (rlw/kinematics/igm.hpp).
#include <cmath>
#include <set>

#include <gtest/gtest.h>

#include "../support/random_geometry.hpp"

#include "rlw/core/random.hpp"
#include "rlw/core/units.hpp"
#include "rlw/kinematics/dgm.hpp"
#include "rlw/kinematics/igm.hpp"

namespace rlw {
namespace {

using test::randomJointsWithinLimits;

double jointDistance(const JointVector& a, const JointVector& b) {
  double worst = 0.0;
  for (int j = 0; j < kJointCount; ++j) worst = std::max(worst, std::abs(wrapAngle(a[j] - b[j])));
  return worst;
}

TEST(Igm, AllEightSolutionsReproduceThePoseOnRandomReachablePoses) {
  for (const RobotSpec& spec : {RobotSpec::rx90(), RobotSpec::rx130()}) {
    Random rng(3);
    int singular = 0;
    for (int i = 0; i < 10000; ++i) {
      const Pose T = dgm(spec.geometry, randomJointsWithinLimits(rng, spec.limits));
      const Result<IgmSolutions> sol = igmAll(spec, T);
      ASSERT_TRUE(sol.ok()) << sol.error().describe();
      singular += sol->singular.any() ? 1 : 0;
      for (const IgmSolution& s : sol->solutions) {
        const Pose back = dgm(spec.geometry, s.q_rad);
        ASSERT_LT(back.distanceTo(T), 1e-9) << spec.name << " pose " << i << " " << toString(s.configuration);
        ASSERT_LT(back.angleTo(T), 1e-11) << spec.name << " pose " << i;
        ASSERT_EQ(configurationOf(spec.geometry, s.q_rad), s.configuration)
            << spec.name << " pose " << i << " " << toString(s.configuration);
        ASSERT_EQ(s.within_limits, spec.limits.contains(s.q_rad));
      }
    }
    EXPECT_EQ(singular, 0) << "random poses should not hit singularities";
  }
}

TEST(Igm, SolutionsContainTheJointsThePoseCameFrom) {
  const RobotSpec spec = RobotSpec::rx90();
  Random rng(4);
  for (int i = 0; i < 10000; ++i) {
    const JointVector q = randomJointsWithinLimits(rng, spec.limits);
    const Result<IgmSolutions> sol = igmAll(spec, dgm(spec.geometry, q), q);
    ASSERT_TRUE(sol.ok());
    const IgmSolution& own = (*sol)[configurationOf(spec.geometry, q)];
    ASSERT_LT((own.q_rad - q).cwiseAbs().maxCoeff(), 1e-9) << i;  // the reference picks q4, q6 exactly
    ASSERT_TRUE(own.within_limits);
  }
}

TEST(Igm, EightDistinctSolutionsAwayFromSingularities) {
  const RobotSpec spec = RobotSpec::rx90();
  JointVector q;
  q << 0.3, 0.4, 0.9, 0.5, 0.7, -0.2;
  const Result<IgmSolutions> sol = igmAll(spec, dgm(spec.geometry, q));
  ASSERT_TRUE(sol.ok());
  for (std::size_t a = 0; a < 8; ++a) {
    for (std::size_t b = a + 1; b < 8; ++b) {
      EXPECT_GT(jointDistance(sol->solutions[a].q_rad, sol->solutions[b].q_rad), 1e-3);
    }
  }
}

TEST(Igm, SelectsOneConfigurationAndReportsLimits) {
  const RobotSpec spec = RobotSpec::rx90();
  JointVector q;
  q << 0.2, -0.3, 1.2, 0.1, 0.8, 0.3;
  const Pose T = dgm(spec.geometry, q);
  const Configuration config = configurationOf(spec.geometry, q);
  EXPECT_EQ(toString(config), "lefty-above-positive");
  const Result<JointVector> again = igm(spec, T, config);
  ASSERT_TRUE(again.ok());
  EXPECT_LT((*again - q).cwiseAbs().maxCoeff(), 1e-9);
  // The opposite shoulder puts joint 1 at 0.2 − 180° + ..., beyond its ±160° range here? Find
  // a configuration outside the limits and check the typed error names it.
  const Result<IgmSolutions> all = igmAll(spec, T);
  ASSERT_TRUE(all.ok());
  bool found_outside = false;
  for (const IgmSolution& s : all->solutions) {
    if (s.within_limits) continue;
    found_outside = true;
    const Result<JointVector> r = igm(spec, T, s.configuration);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().kind(), ErrorKind::kJointLimit);
    EXPECT_NE(r.error().message().find(toString(s.configuration)), std::string_view::npos);
    EXPECT_NE(r.error().message().find("outside its range"), std::string_view::npos);
  }
  EXPECT_TRUE(found_outside);
}

TEST(Igm, UnreachablePoseIsATypedError) {
  const RobotSpec spec = RobotSpec::rx90();
  const Result<IgmSolutions> r = igmAll(spec, Pose::translation(1200, 500, 600));
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().kind(), ErrorKind::kUnreachable);
  // Wrist centre = flange − 85 mm along the flange z (= base z here).
  const double reach = Eigen::Vector3d(1200, 500, 515).norm();
  EXPECT_EQ(r.error().message(),
            fmt::format("wrist centre {:.1f} mm from the shoulder, rx90 reaches "
                        "0.0 to 900.0 mm",
                        reach));
}

TEST(Igm, StretchedArmIsAtTheElbowSingularity) {
  const RobotSpec spec = RobotSpec::rx90();
  JointVector q;
  q << 0.4, 0.7, 0.0, 0.3, 0.6, 0.2;  // q3 = 0: fully stretched
  const Result<IgmSolutions> sol = igmAll(spec, dgm(spec.geometry, q), q);
  ASSERT_TRUE(sol.ok());
  EXPECT_TRUE(sol->singular.elbow);
  for (const IgmSolution& s : sol->solutions) {
    EXPECT_LT(dgm(spec.geometry, s.q_rad).distanceTo(dgm(spec.geometry, q)), 1e-6);
    EXPECT_NEAR(s.q_rad[2], 0.0, 1e-6);
  }
  const Configuration lefty_above{Shoulder::kLefty, Elbow::kAbove, Wrist::kPositive};
  const Configuration lefty_below{Shoulder::kLefty, Elbow::kBelow, Wrist::kPositive};
  EXPECT_LT(jointDistance((*sol)[lefty_above].q_rad, (*sol)[lefty_below].q_rad), 1e-6);
}

TEST(Igm, WristSingularityKeepsJoint4AtTheReference) {
  const RobotSpec spec = RobotSpec::rx90();
  JointVector q;
  q << 0.3, 0.2, 1.0, 0.9, 0.0, -0.4;  // q5 = 0: axes 4 and 6 aligned
  JointVector reference = q;
  reference[3] = 0.5;
  const Pose T = dgm(spec.geometry, q);
  const Result<IgmSolutions> sol = igmAll(spec, T, reference);
  ASSERT_TRUE(sol.ok());
  EXPECT_TRUE(sol->singular.wrist);
  const IgmSolution& s = (*sol)[configurationOf(spec.geometry, q)];
  EXPECT_NEAR(s.q_rad[3], 0.5, 1e-12);
  EXPECT_NEAR(s.q_rad[4], 0.0, 1e-9);
  EXPECT_NEAR(s.q_rad[3] + s.q_rad[5], q[3] + q[5], 1e-9);  // only the sum is defined
  for (const IgmSolution& each : sol->solutions) {
    EXPECT_LT(dgm(spec.geometry, each.q_rad).distanceTo(T), 1e-9);
    EXPECT_LT(dgm(spec.geometry, each.q_rad).angleTo(T), 1e-9);
  }
}

TEST(Igm, ShoulderSingularityKeepsJoint1AtTheReference) {
  const RobotSpec spec = RobotSpec::rx90();
  // Wrist centre on the base z axis: q2 = 0, q3 = 0 (straight up), any q1.
  JointVector q;
  q << 0.0, 0.0, 0.0, 0.0, 0.5, 0.0;
  JointVector reference = JointVector::Zero();
  reference[0] = 0.7;
  const Pose T = dgm(spec.geometry, q);
  const Result<IgmSolutions> sol = igmAll(spec, T, reference);
  ASSERT_TRUE(sol.ok());
  EXPECT_TRUE(sol->singular.shoulder);
  const Configuration lefty{Shoulder::kLefty, Elbow::kAbove, Wrist::kPositive};
  EXPECT_NEAR((*sol)[lefty].q_rad[0], 0.7, 1e-12);
  for (const IgmSolution& s : sol->solutions) {
    EXPECT_LT(dgm(spec.geometry, s.q_rad).distanceTo(T), 1e-9);
    EXPECT_LT(dgm(spec.geometry, s.q_rad).angleTo(T), 1e-9);
  }
}

TEST(Igm, Joints4And6UseTheRepresentativeNearestTheReference) {
  const RobotSpec spec = RobotSpec::rx90();
  JointVector q;
  q << 0.1, 0.3, 1.1, degToRad(200), 0.6, degToRad(-250);  // beyond ±180°, within ±270°
  const Pose T = dgm(spec.geometry, q);
  const Result<IgmSolutions> sol = igmAll(spec, T, q);
  ASSERT_TRUE(sol.ok());
  const IgmSolution& s = (*sol)[configurationOf(spec.geometry, q)];
  EXPECT_NEAR(s.q_rad[3], q[3], 1e-9);
  EXPECT_NEAR(s.q_rad[5], q[5], 1e-9);
  // With a zero reference the principal values come back instead.
  const Result<IgmSolutions> plain = igmAll(spec, T);
  ASSERT_TRUE(plain.ok());
  EXPECT_NEAR((*plain)[s.configuration].q_rad[3], q[3] - 2 * kPi, 1e-9);
  EXPECT_NEAR((*plain)[s.configuration].q_rad[5], q[5] + 2 * kPi, 1e-9);
}

TEST(Configuration, NamesRoundTrip) {
  std::set<std::string> names;
  for (const Configuration& c : Configuration::all()) {
    const Result<Configuration> back = configurationFromString(toString(c));
    ASSERT_TRUE(back.ok());
    EXPECT_EQ(*back, c);
    names.insert(std::string(toString(c)));
  }
  EXPECT_EQ(names.size(), 8U);
  const Result<Configuration> bad = configurationFromString("lefty-up-positive");
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().kind(), ErrorKind::kInvalidArgument);
  EXPECT_NE(bad.error().message().find("above|below"), std::string_view::npos);
}

}  // namespace
}  // namespace rlw

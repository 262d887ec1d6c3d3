// orientation_correction_test.cpp — look-ahead, R^rel and the orientation correction
// (rlw/tracking/orientation_correction.hpp; thesis eq. 6.32–6.42).
#include <cmath>
#include <memory>

#include <gtest/gtest.h>

#include "../seam/seam_test_support.hpp"

#include "rlw/core/random.hpp"
#include "rlw/job/reference_tools.hpp"
#include "rlw/seam/closest_point.hpp"
#include "rlw/seam/standard_seam.hpp"
#include "rlw/tracking/orientation_correction.hpp"

namespace rlw {
namespace {

TEST(LookAhead, IsTheDistanceBetweenTheThesisTools) {
  EXPECT_NEAR(lookAheadDistance(referenceSensorTool(), referenceLaserTool()), 55.0, 1e-12);  // eq. 6.32
  const Eigen::Vector3d P_L_S = sensorInLaserFrame(referenceSensorTool(), referenceLaserTool());
  EXPECT_LT((P_L_S - Eigen::Vector3d(55.0, 0.0, 0.0)).norm(), 1e-12);  // the sensor 55 mm ahead along x_L
}

TEST(RelativeRotation, TurnsOneDirectionOntoTheOtherAboutTheirNormal) {
  Random rng(2);
  for (int k = 0; k < 200; ++k) {
    const Eigen::Vector3d a(rng.symmetric(60.0), rng.symmetric(60.0), rng.symmetric(60.0));
    const Eigen::Vector3d b(rng.symmetric(60.0), rng.symmetric(60.0), rng.symmetric(60.0));
    const Eigen::Quaterniond r = relativeRotation(a, b);
    EXPECT_LT((r * a.normalized() - b.normalized()).norm(), 1e-12);
    // The axis is normal to both (eq. 6.42) and the angle the one between them (eq. 6.41).
    const Eigen::AngleAxisd aa(r);
    EXPECT_LT(std::abs(aa.axis().dot(a.normalized())), 1e-9);
    EXPECT_NEAR(aa.angle(), std::acos(a.normalized().dot(b.normalized())), 1e-9);
  }
  EXPECT_TRUE(relativeRotation({55, 0, 0}, {110, 0, 0}).isApprox(Eigen::Quaterniond::Identity()));
  const Eigen::Quaterniond flip = relativeRotation({1, 0, 0}, {-2, 0, 0});
  EXPECT_LT((flip * Eigen::Vector3d::UnitX() + Eigen::Vector3d::UnitX()).norm(), 1e-12);
}

// A seam location beside the nominal sine, its orientation the nominal frame there.
struct CorrectionCase {
  std::shared_ptr<const SeamModel> nominal =
      std::make_shared<const SeamModel>(*makeStandardSeam(StandardSeam::kSine, test::inProductFrame()));
  Eigen::Vector3d P_L_S = sensorInLaserFrame(referenceSensorTool(), referenceLaserTool());
  Pose location(double s, double lateral_mm) const {
    const Pose g = nominal->frame(nominal->locationAtArcLength(s));
    return Pose(g.transformPoint({0.0, lateral_mm, 0.3}), g.orientation());
  }
  // The projection of a point on the nominal trajectory (a search with no history).
  SeamProjection project(const Eigen::Vector3d& p) const {
    ClosestPointHint hint = nearestBasePointHint(*nominal, p);
    return closestPoint(*nominal, p, hint);
  }
  SeamLocation nearest(const Pose& g) const { return project(g.position()).location; }
  double distance(const Eigen::Vector3d& p) const { return project(p).distance_mm; }
};

TEST(OrientationCorrection, PutsTheSensorOnTheNominalTrajectory) {
  CorrectionCase c;
  SphereQuery tight;
  tight.tolerance_mm = 1e-9;
  OrientationCorrector corrector(c.nominal, c.P_L_S, tight);
  for (double s = 5.0; s < c.nominal->length() - 60.0; s += 7.0) {
    const Pose g = c.location(s, 1.2);
    const OrientationCorrectionResult r = corrector.correct(g, c.nearest(g));
    ASSERT_EQ(r.outcome, CorrectionOutcome::kCorrected) << s;
    // eq. 6.39: R^cor = R^uncor R^rel; the sensor of the laser tool at the corrected location.
    const Pose corrected(g.position(), g.orientation() * r.R_rel);
    const Eigen::Vector3d sensor = corrected.transformPoint(c.P_L_S);
    EXPECT_LT(c.distance(sensor), 1e-8) << s;
    EXPECT_LT((sensor - r.intersection_mm).norm(), 1e-8);
    // With the factors of eq. 6.42 as printed (u = ^L P_n × ^L P_S) the rotation goes the other way:
    // the sensor misses the nominal trajectory.
    const double uncorrected = c.distance(g.transformPoint(c.P_L_S));
    EXPECT_GT(uncorrected, 0.5) << s;
    const Eigen::AngleAxisd aa(r.R_rel);
    const Pose printed(g.position(), g.orientation() * Eigen::Quaterniond(Eigen::AngleAxisd(-aa.angle(), aa.axis())));
    EXPECT_GT(c.distance(printed.transformPoint(c.P_L_S)), 0.5) << s;
  }
}

TEST(OrientationCorrection, TheTwoCasesWithoutAnIntersection) {
  CorrectionCase c;
  OrientationCorrector corrector(c.nominal, c.P_L_S, SphereQuery{});
  // Within l of the end of the nominal trajectory: the sensor has passed it.
  const Pose near_end = c.location(c.nominal->length() - 30.0, 0.5);
  EXPECT_EQ(corrector.correct(near_end, c.nearest(near_end)).outcome, CorrectionOutcome::kPastNominalEnd);
  // A nominal trajectory shorter than l.
  StandardSeamParameters p = test::inProductFrame();
  p.line.length_mm = 40.0;
  const auto short_line = std::make_shared<const SeamModel>(*makeStandardSeam(StandardSeam::kLine, p));
  OrientationCorrector short_corrector(short_line, c.P_L_S, SphereQuery{});
  EXPECT_EQ(short_corrector.correct(Pose::translation(10, 0.5, 0), SeamLocation{0, 0.25}).outcome,
            CorrectionOutcome::kNominalTooShort);
}

}  // namespace
}  // namespace rlw

// sphere_intersection_test.cpp — the nominal trajectory ahead at distance l (rlw/seam/
// sphere_intersection.hpp; thesis eq. 6.33–6.38).
#include <cmath>

#include <gtest/gtest.h>

#include "seam_test_support.hpp"

#include "rlw/seam/closest_point.hpp"
#include "rlw/seam/sphere_intersection.hpp"
#include "rlw/seam/standard_seam.hpp"

namespace rlw {
namespace {

using test::inProductFrame;

TEST(SphereIntersection, IsLAheadAlongALine) {
  const SeamModel line = *makeStandardSeam(StandardSeam::kLine, inProductFrame());
  std::size_t hint = 0;
  SphereQuery tight;
  tight.tolerance_mm = 1e-9;
  // A centre 1 mm beside the line at x = 40: the point at distance 55 is x = 40 + √(55² − 1).
  const SphereIntersection hit =
      intersectSphereAhead(line, {40.0, 1.0, 0.0}, 55.0, SeamLocation{0, 0.2}, hint, tight);
  ASSERT_TRUE(hit.found());
  EXPECT_NEAR(hit.point_mm.x(), 40.0 + std::sqrt(55.0 * 55.0 - 1.0), 1e-8);
  EXPECT_NEAR((hit.point_mm - Eigen::Vector3d(40.0, 1.0, 0.0)).norm(), 55.0, 1e-9);  // eq. 6.33
}

TEST(SphereIntersection, FindsTheChordOnACircularArc) {
  // The corner's arc (R = 20) with base points 2 mm apart: a centre on the arc's start, radius r:
  // the chord r subtends 2 asin(r / 2R) at the centre of the circle.
  StandardSeamParameters p = inProductFrame();
  p.corner.leg_mm = 100.0;
  const SeamModel corner = *makeStandardSeam(StandardSeam::kCorner, p);
  const Eigen::Vector3d start(100.0, 0.0, 0.0);  // where the arc begins; circle centre (100, 20, 0)
  ClosestPointHint h;
  const SeamProjection foot = closestPoint(corner, start, h);
  std::size_t hint = 0;
  SphereQuery tight;
  tight.tolerance_mm = 1e-9;
  const double r = 15.0;
  const SphereIntersection hit = intersectSphereAhead(corner, start, r, foot.location, hint, tight);
  ASSERT_TRUE(hit.found());
  const double phi = 2.0 * std::asin(r / 40.0);
  const Eigen::Vector3d expected(100.0 + 20.0 * std::sin(phi), 20.0 - 20.0 * std::cos(phi), 0.0);
  EXPECT_LT((hit.point_mm - expected).norm(), 2e-3);  // the spline's arc is a circle to ~1 µm
  EXPECT_NEAR((hit.point_mm - start).norm(), r, 1e-9);
  EXPECT_LE(hit.iterations, 4);  // exact Newton: quadratic convergence from the bracket end
}

TEST(SphereIntersection, TheThesisToleranceHoldsAndTheHintSkipsPassedSegments) {
  const SeamModel sine = *makeStandardSeam(StandardSeam::kSine, inProductFrame());
  std::size_t hint = 0;
  ClosestPointHint h;
  std::size_t most = 0;
  for (double s = 0.0; s < sine.length() - 75.0; s += 0.5) {  // a chord of 55 mm ahead exists
    const Eigen::Vector3d c = sine.frame(sine.locationAtArcLength(s)).transformPoint({0.0, 1.0, 0.0});
    const SeamProjection foot = closestPoint(sine, c, h);
    const SphereIntersection hit = intersectSphereAhead(sine, c, 55.0, foot.location, hint);
    ASSERT_TRUE(hit.found()) << s;
    EXPECT_LT(std::abs((hit.point_mm - c).norm() - 55.0), 0.1);  // ε of eq. 6.38
    if (s > 0.0) most = std::max(most, hit.segments_searched);
  }
  EXPECT_LE(most, 3U);  // after the first call (28 segments), the hint: a couple of segments per call
}

TEST(SphereIntersection, ReportsTheEndAndAStartOutside) {
  const SeamModel line = *makeStandardSeam(StandardSeam::kLine, inProductFrame());
  std::size_t hint = 0;
  // 30 mm before the end: no point 55 mm ahead (second case of 6.6.3).
  EXPECT_EQ(intersectSphereAhead(line, {170.0, 0.0, 0.0}, 55.0, SeamLocation{0, 0.85}, hint).outcome,
            SphereOutcome::kNoCrossing);
  // A centre farther than r from `from`.
  EXPECT_EQ(intersectSphereAhead(line, {100.0, 60.0, 0.0}, 55.0, SeamLocation{0, 0.5}, hint).outcome,
            SphereOutcome::kStartsOutside);
}

}  // namespace
}  // namespace rlw

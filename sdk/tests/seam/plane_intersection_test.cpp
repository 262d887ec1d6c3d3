// plane_intersection_test.cpp — segment search, exact zeros at base points, the search radius,
// the hint, and the safeguarded Newton iteration (rlw/seam/plane_intersection.hpp; thesis
// eq. 3.14–3.21).
#include <algorithm>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "seam_test_support.hpp"

#include "rlw/core/random.hpp"
#include "rlw/core/units.hpp"
#include "rlw/seam/plane_intersection.hpp"
#include "rlw/seam/standard_seam.hpp"

namespace rlw {
namespace {

using test::inProductFrame;

SeamModel standard(StandardSeam kind, const StandardSeamParameters& p) {
  Result<SeamModel> seam = makeStandardSeam(kind, p);
  EXPECT_TRUE(seam.ok());
  return std::move(seam).value();
}

/// A straight seam along x from 0 to 200 mm with `points` base points.
SeamModel lineSeam(std::size_t points) {
  StandardSeamParameters p = inProductFrame();
  p.line.base_points = points;
  return standard(StandardSeam::kLine, p);
}

TEST(PlaneIntersection, FindsTheCrossingOfPlanesThroughTheSeam) {
  // Base points 10 mm apart on the sine: strongly curved segments.
  StandardSeamParameters p = inProductFrame();
  p.spacing_mm = 10.0;
  const SeamModel seam = standard(StandardSeam::kSine, p);
  Random rng(11);
  IntersectionQuery query;
  query.search_radius_mm = 1.0;
  int most_iterations = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const SeamLocation truth{rng.below(seam.segmentCount()), rng.uniform01()};
    // A plane through the seam point whose normal is within 60° of the tangent.
    const Eigen::Vector3d tangent = seam.derivative(truth).normalized();
    Eigen::Vector3d normal;
    do {
      normal = Eigen::Vector3d(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)).normalized();
    } while (std::abs(normal.dot(tangent)) < 0.5);
    const Plane plane{seam.position(truth), normal};
    IntersectionHint hint{rng.below(seam.segmentCount())};
    const PlaneIntersection hit = intersectPlane(seam, plane, query, hint);
    ASSERT_EQ(hit.outcome, IntersectionOutcome::kFound) << toString(hit.outcome);
    ASSERT_LT(std::abs(plane.signedDistance(hit.point_mm)), 1e-9);
    ASSERT_LT((hit.point_mm - plane.point_mm).norm(), 1e-6);
    ASSERT_EQ(hit.point_mm, seam.position(hit.location));
    ASSERT_EQ(hit.normal, seam.normal(hit.location));
    ASSERT_EQ(hint.segment, hit.location.segment);
    most_iterations = std::max(most_iterations, hit.iterations);
  }
  // Newton converges quadratically on these 10 mm segments: 4 steps at most (measured), far below
  // the bound of 50.
  EXPECT_LE(most_iterations, 4);
}

TEST(PlaneIntersection, AZeroAtABasePointIsFoundOnceWhateverTheHint) {
  const SeamModel seam = lineSeam(11);  // base points at x = 0, 20, …, 200
  for (std::size_t k = 0; k < seam.basePoints().size(); ++k) {
    const SeamLocation expected =
        k + 1 < seam.basePoints().size() ? SeamLocation{k, 0.0} : SeamLocation{k - 1, 1.0};
    for (const double direction : {1.0, -1.0}) {
      const Plane plane{seam.basePoints()[k].position_mm, Eigen::Vector3d(direction, 0, 0)};
      for (std::size_t start = 0; start < seam.segmentCount(); ++start) {
        IntersectionHint hint{start};
        const PlaneIntersection hit = intersectPlane(seam, plane, {}, hint);
        ASSERT_EQ(hit.outcome, IntersectionOutcome::kFound);
        ASSERT_EQ(hit.location, expected) << "base point " << k << ", hint " << start;
        ASSERT_EQ(hit.iterations, 0);
      }
    }
  }
}

TEST(PlaneIntersection, SearchesOutwardFromTheHint) {
  const SeamModel seam = lineSeam(501);                                       // 500 segments of 0.4 mm
  const Plane plane{Eigen::Vector3d(100.2, 0, 0), Eigen::Vector3d::UnitX()};  // in segment 250
  const auto searched = [&](std::size_t start) {
    IntersectionHint hint{start};
    const PlaneIntersection hit = intersectPlane(seam, plane, {}, hint);
    EXPECT_EQ(hit.location.segment, 250U);
    EXPECT_EQ(hint.segment, 250U);
    return hit.segments_searched;
  };
  EXPECT_EQ(searched(250), 1U);     // 250
  EXPECT_EQ(searched(249), 2U);     // 249, 250
  EXPECT_EQ(searched(251), 3U);     // 251, 252, 250
  EXPECT_EQ(searched(0), 251U);     // nothing below 0: 0, 1, …, 250
  EXPECT_EQ(searched(9999), 250U);  // clamped to 499, then 499, 498, …, 250
}

TEST(PlaneIntersection, TakesTheRootWithinTheSearchRadius) {
  // The plane y = 0 crosses the sine at x = 0, 50, 100, 150 and 200.
  const SeamModel seam = standard(StandardSeam::kSine, inProductFrame());
  IntersectionQuery query;
  query.search_radius_mm = 5.0;
  for (const double x : {50.0, 100.0, 150.0}) {
    for (const std::size_t start : {std::size_t{0}, std::size_t{40}, std::size_t{99}}) {
      IntersectionHint hint{start};
      const PlaneIntersection hit =
          intersectPlane(seam, {Eigen::Vector3d(x + 3.0, 0, 0), Eigen::Vector3d::UnitY()}, query, hint);
      ASSERT_EQ(hit.outcome, IntersectionOutcome::kFound);
      EXPECT_NEAR(hit.point_mm.x(), x, 1e-6);
    }
  }
}

TEST(PlaneIntersection, SaysWhyNothingWasFoundAndKeepsTheHint) {
  const SeamModel seam = standard(StandardSeam::kSine, inProductFrame());
  IntersectionQuery query;
  query.search_radius_mm = 5.0;
  IntersectionHint hint{42};
  // Beyond the end of the seam: no sign change anywhere.
  PlaneIntersection hit =
      intersectPlane(seam, {Eigen::Vector3d(250, 0, 0), Eigen::Vector3d::UnitX()}, {}, hint);
  EXPECT_EQ(hit.outcome, IntersectionOutcome::kNoCrossing);
  EXPECT_TRUE(hit.point_mm.hasNaN());
  EXPECT_EQ(hit.segments_searched, seam.segmentCount());
  // The plane y = 0 crosses the seam at x = 100, 20 mm from the plane's point: within a radius
  // of 20.5 mm, not within 19.5 mm (where the segments' bounding spheres still reach in).
  const Plane above{Eigen::Vector3d(100, 0, 20), Eigen::Vector3d::UnitY()};
  hit = intersectPlane(seam, above, {.search_radius_mm = 20.5}, hint);
  EXPECT_EQ(hit.outcome, IntersectionOutcome::kFound);
  hint.segment = 42;
  hit = intersectPlane(seam, above, {.search_radius_mm = 19.5}, hint);
  EXPECT_EQ(hit.outcome, IntersectionOutcome::kOutsideSearchRadius);
  EXPECT_TRUE(hit.point_mm.hasNaN());
  // Far from the seam every segment is rejected by its bounding sphere.
  hit = intersectPlane(seam, {Eigen::Vector3d(100, 0, 500), Eigen::Vector3d::UnitY()}, query, hint);
  EXPECT_EQ(hit.outcome, IntersectionOutcome::kNoCrossing);
  EXPECT_EQ(hint.segment, 42U);
}

/// A seam whose x coordinate on segment 1 is the smoothstep 3λ² − 2λ³: Catmull-Rom tangents are
/// (K_2 − K_0)/2 and (K_3 − K_1)/2, both zero in x for x = 1, 0, 1, 0.
SeamModel smoothstepSeam() {
  std::vector<SeamBasePoint> points;
  for (const double x : {1.0, 0.0, 1.0, 0.0}) {
    points.push_back({Eigen::Vector3d(x, static_cast<double>(points.size()), 0.0), Eigen::Vector3d::UnitZ()});
  }
  Result<SeamModel> seam = SeamModel::create(std::move(points));
  EXPECT_TRUE(seam.ok());
  return std::move(seam).value();
}

TEST(PlaneIntersection, BisectsWhereNewtonCannotStart) {
  // On x = 0.75 the better end is λ = 1, where f' = 0: a pure Newton step divides by zero.
  const SeamModel seam = smoothstepSeam();
  IntersectionHint hint{1};
  const PlaneIntersection hit =
      intersectPlane(seam, {Eigen::Vector3d(0.75, 0, 0), Eigen::Vector3d::UnitX()}, {}, hint);
  ASSERT_EQ(hit.outcome, IntersectionOutcome::kFound);
  ASSERT_EQ(hit.location.segment, 1U);
  const double l = hit.location.lambda;
  EXPECT_NEAR(3 * l * l - 2 * l * l * l, 0.75, 1e-9);
  EXPECT_NEAR(hit.point_mm.x(), 0.75, 1e-9);
  EXPECT_LE(hit.iterations, 10);
}

TEST(PlaneIntersection, GivesUpAfterTheIterationBound) {
  const SeamModel seam = smoothstepSeam();
  IntersectionHint hint{1};
  const PlaneIntersection hit = intersectPlane(seam, {Eigen::Vector3d(0.75, 0, 0), Eigen::Vector3d::UnitX()},
                                               {.max_iterations = 1}, hint);
  EXPECT_EQ(hit.outcome, IntersectionOutcome::kNotConverged);
  EXPECT_EQ(hit.iterations, 1);
  EXPECT_EQ(hit.location.segment, 1U);
  EXPECT_EQ(toString(hit.outcome), "not_converged");
}

TEST(PlaneIntersection, OutcomesHaveStableNames) {
  EXPECT_EQ(toString(IntersectionOutcome::kFound), "found");
  EXPECT_EQ(toString(IntersectionOutcome::kNoCrossing), "no_crossing");
  EXPECT_EQ(toString(IntersectionOutcome::kOutsideSearchRadius), "outside_search_radius");
}

}  // namespace
}  // namespace rlw

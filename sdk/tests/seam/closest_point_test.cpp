// closest_point_test.cpp — projection of points on the seam spline (rlw/seam/closest_point.hpp).
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "seam_test_support.hpp"

#include "../support/allocation_counter.hpp"
#include "rlw/core/random.hpp"
#include "rlw/seam/closest_point.hpp"
#include "rlw/seam/standard_seam.hpp"

namespace rlw {
namespace {

using test::inProductFrame;

SeamModel seamOf(StandardSeam kind) { return *makeStandardSeam(kind, inProductFrame()); }

// An independent answer: 65 samples per segment, then a golden-section search about the best
// sample of every segment that comes within 0.05 mm of the best (the sampling is finer than that:
// at most 0.08 mm between samples, so the distance at a sample is within a few µm of the segment's
// least), to 1e-10 of the parameter.
double bruteForceDistance(const SeamModel& seam, const Eigen::Vector3d& p) {
  constexpr int kSamples = 64;
  const auto distance = [&](std::size_t n, double t) { return (seam.position({n, t}) - p).norm(); };
  std::vector<std::pair<double, double>> best_of(seam.segmentCount());  // (distance, t)
  double coarse = std::numeric_limits<double>::infinity();
  for (std::size_t n = 0; n < seam.segmentCount(); ++n) {
    best_of[n] = {std::numeric_limits<double>::infinity(), 0.0};
    for (int i = 0; i <= kSamples; ++i) {
      const double t = static_cast<double>(i) / kSamples;
      best_of[n] = std::min(best_of[n], std::make_pair(distance(n, t), t));
    }
    coarse = std::min(coarse, best_of[n].first);
  }
  double best = coarse;
  const double phi = 0.5 * (std::sqrt(5.0) - 1.0);
  for (std::size_t n = 0; n < seam.segmentCount(); ++n) {
    if (best_of[n].first > coarse + 0.05) continue;
    double a = std::max(0.0, best_of[n].second - 1.0 / kSamples);
    double b = std::min(1.0, best_of[n].second + 1.0 / kSamples);
    while (b - a > 1e-10) {
      const double c = b - phi * (b - a);
      const double d = a + phi * (b - a);
      if (distance(n, c) < distance(n, d)) {
        b = d;
      } else {
        a = c;
      }
    }
    best = std::min({best, distance(n, a), distance(n, b)});
  }
  return best;
}

TEST(ClosestPoint, FindsTheFootPointOnALine) {
  const SeamModel line = seamOf(StandardSeam::kLine);  // (x, 0, 0), x ∈ [0, 200]
  ClosestPointHint hint;
  const SeamProjection foot = closestPoint(line, {73.25, 1.5, -2.0}, hint);
  EXPECT_NEAR(foot.point_mm.x(), 73.25, 1e-9);
  EXPECT_NEAR(foot.distance_mm, 2.5, 1e-9);
  EXPECT_NEAR(line.arcLength(foot.location), 73.25, 1e-9);
  EXPECT_FALSE(foot.before_start || foot.beyond_end);
}

TEST(ClosestPoint, AgreesWithABruteForceSearchOnCurvedSeams) {
  Random rng(3);
  for (const StandardSeam kind : {StandardSeam::kSine, StandardSeam::kCorner, StandardSeam::kCurvedSine}) {
    const SeamModel seam = seamOf(kind);
    ClosestPointHint hint;
    for (int k = 0; k < 40; ++k) {
      // Points within 3 mm of the seam, along it in order (as a tool moves).
      const double s = seam.length() * (k + 0.5) / 40.0;
      const Pose g = seam.frame(seam.locationAtArcLength(s));
      const Eigen::Vector3d p = g.transformPoint({rng.symmetric(0.5), rng.symmetric(3.0), rng.symmetric(3.0)});
      const SeamProjection foot = closestPoint(seam, p, hint);
      EXPECT_NEAR(foot.distance_mm, bruteForceDistance(seam, p), 2e-6) << toString(kind) << " at " << s;
      // The foot point: the offset is normal to the tangent.
      EXPECT_LT(std::abs((p - foot.point_mm).dot(seam.derivative(foot.location).normalized())), 1e-6);
      EXPECT_LE(foot.segments_searched, 12U);
    }
  }
}

TEST(ClosestPoint, SaysWhenThePointLiesBeyondAnEnd) {
  const SeamModel line = seamOf(StandardSeam::kLine);
  ClosestPointHint hint;
  const SeamProjection before = closestPoint(line, {-4.0, 1.0, 0.0}, hint);
  EXPECT_TRUE(before.before_start);
  EXPECT_EQ(before.location, (SeamLocation{0, 0.0}));
  const SeamProjection beyond = closestPoint(line, {203.0, 0.0, 1.0}, hint);
  EXPECT_TRUE(beyond.beyond_end);
  EXPECT_NEAR(beyond.distance_mm, std::sqrt(10.0), 1e-9);
}

TEST(ClosestPoint, MovingAlongTheSeamIsBoundedWorkWithoutAllocation) {
  const SeamModel seam = seamOf(StandardSeam::kSine);  // 100 segments
  ClosestPointHint hint;
  const test::AllocationCounter allocations;
  std::size_t most = 0;
  for (double s = 0.0; s <= seam.length(); s += 0.25) {
    const Pose g = seam.frame(seam.locationAtArcLength(s));
    const SeamProjection foot = closestPoint(seam, g.transformPoint({0.0, 1.0, 0.5}), hint);
    most = std::max(most, foot.segments_searched);
  }
  EXPECT_EQ(allocations.count(), 0U);
  EXPECT_LE(most, 8U);
}

}  // namespace
}  // namespace rlw

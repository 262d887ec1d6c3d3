// standard_seam_test.cpp — names, base points, placement, lengths and curvature of the standard
// seams (rlw/seam/standard_seam.hpp; thesis 5.4).
#include <cmath>
#include <functional>
#include <vector>

#include <gtest/gtest.h>

#include "seam_test_support.hpp"

#include "rlw/core/units.hpp"
#include "rlw/seam/standard_seam.hpp"

namespace rlw {
namespace {

constexpr std::array<StandardSeam, 5> kAllSeams = {StandardSeam::kLine, StandardSeam::kCorner,
                                                   StandardSeam::kSine, StandardSeam::kCurved,
                                                   StandardSeam::kCurvedSine};

using test::inProductFrame;

std::vector<SeamBasePoint> points(StandardSeam kind, const StandardSeamParameters& p) {
  Result<std::vector<SeamBasePoint>> result = standardSeamPoints(kind, p);
  EXPECT_TRUE(result.ok());
  return std::move(result).value();
}

SeamModel model(StandardSeam kind, const StandardSeamParameters& p) {
  Result<SeamModel> result = makeStandardSeam(kind, p);
  EXPECT_TRUE(result.ok());
  return std::move(result).value();
}

/// ∫₀^L g by composite Simpson with n (even) steps.
double simpson(const std::function<double(double)>& g, double length, int n) {
  const double h = length / n;
  double sum = g(0.0) + g(length);
  for (int i = 1; i < n; ++i) sum += (i % 2 == 1 ? 4.0 : 2.0) * g(h * i);
  return sum * h / 3.0;
}

/// The largest deviation from `distance_to_curve` of the spline, sampled within the segments
/// [first, last).
double largestDeviation(const SeamModel& seam, std::size_t first, std::size_t last,
                        const std::function<double(const Eigen::Vector3d&)>& distance_to_curve) {
  double worst = 0.0;
  for (std::size_t n = first; n < last; ++n) {
    for (const double lambda : {0.25, 0.5, 0.75})
      worst = std::max(worst, distance_to_curve(seam.position({n, lambda})));
  }
  return worst;
}

/// Arc angle φ = s / R of a point on the standard cylinder (axis ∥ y at z = −R).
double cylinderAngle(const Eigen::Vector3d& p, double r) {
  return std::atan2(p.x(), p.z() + r);
}

TEST(StandardSeam, NamesGoBothWays) {
  for (const StandardSeam kind : kAllSeams) {
    const Result<StandardSeam> back = standardSeamFromName(toString(kind));
    ASSERT_TRUE(back.ok());
    EXPECT_EQ(*back, kind);
  }
  EXPECT_EQ(toString(StandardSeam::kCurvedSine), "curved-sine");
  const Result<StandardSeam> unknown = standardSeamFromName("zigzag");
  ASSERT_FALSE(unknown.ok());
  EXPECT_EQ(unknown.error().kind(), ErrorKind::kNotFound);
  EXPECT_EQ(unknown.error().message(),
            "no standard seam is called \"zigzag\"; the standard seams are line, corner, sine, curved, "
            "curved-sine");
}

TEST(StandardSeam, RejectsInvalidParameters) {
  StandardSeamParameters p;
  p.corner.radius_mm = -20.0;
  const Result<std::vector<SeamBasePoint>> bad = standardSeamPoints(StandardSeam::kLine, p);
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().message(),
            "standard seam parameters: corner.radius_mm must be positive and finite, got -20");
  p = {};
  p.line.base_points = 1;
  EXPECT_FALSE(makeStandardSeam(StandardSeam::kLine, p).ok());
  p = {};
  p.spacing_mm = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(p.validate().ok());
  EXPECT_TRUE(StandardSeamParameters{}.validate().ok());
}

TEST(StandardSeam, BasePointsLieOnTheAnalyticCurves) {
  const StandardSeamParameters p = inProductFrame();
  const double eps = 1e-12;
  const std::vector<SeamBasePoint> line = points(StandardSeam::kLine, p);
  ASSERT_EQ(line.size(), 2U);
  EXPECT_EQ(line[1].position_mm, Eigen::Vector3d(200, 0, 0));

  const std::vector<SeamBasePoint> corner = points(StandardSeam::kCorner, p);
  ASSERT_EQ(corner.size(), 50U + 16U + 50U + 1U);  // 2 mm legs, 16 steps of 1.96 mm on the arc
  for (const SeamBasePoint& k : corner) {
    const Eigen::Vector3d& q = k.position_mm;
    const bool on_leg1 = std::abs(q.y()) < eps && q.x() <= 100 + eps;
    const bool on_arc = std::abs((q - Eigen::Vector3d(100, 20, 0)).norm() - 20) < eps && q.x() >= 100 - eps &&
                        q.y() <= 20 + eps;
    const bool on_leg2 = std::abs(q.x() - 120) < eps && q.y() >= 20 - eps;
    EXPECT_TRUE(on_leg1 || on_arc || on_leg2) << q.transpose();
    EXPECT_EQ(q.z(), 0.0);
    EXPECT_EQ(k.normal, Eigen::Vector3d::UnitZ());
  }
  EXPECT_LT((corner.back().position_mm - Eigen::Vector3d(120, 120, 0)).norm(), eps);

  const std::vector<SeamBasePoint> sine = points(StandardSeam::kSine, p);
  ASSERT_EQ(sine.size(), 101U);
  for (const SeamBasePoint& k : sine) {
    EXPECT_NEAR(k.position_mm.y(), 10.0 * std::sin(2 * kPi * k.position_mm.x() / 100.0), eps);
    EXPECT_EQ(k.normal, Eigen::Vector3d::UnitZ());
  }

  for (const StandardSeam kind : {StandardSeam::kCurved, StandardSeam::kCurvedSine}) {
    const std::vector<SeamBasePoint> curved = points(kind, p);
    ASSERT_EQ(curved.size(), 101U);
    for (std::size_t i = 0; i < curved.size(); ++i) {
      const Eigen::Vector3d& q = curved[i].position_mm;
      const double s = 2.0 * static_cast<double>(i);
      const double phi = s / 400.0;
      EXPECT_NEAR(cylinderAngle(q, 400.0), phi, eps);
      EXPECT_NEAR(std::hypot(q.x(), q.z() + 400.0), 400.0, 1e-9);
      const double y =
          kind == StandardSeam::kCurved ? 20.0 * (s / 200) * (s / 200) : 5.0 * std::sin(2 * kPi * s / 100);
      EXPECT_NEAR(q.y(), y, eps);
      EXPECT_LT((curved[i].normal - Eigen::Vector3d(std::sin(phi), 0, std::cos(phi))).norm(), eps);
    }
    EXPECT_NEAR(curved.back().position_mm.z(), 400.0 * (std::cos(0.5) - 1.0), eps);  // the sheet falls away
  }
}

TEST(StandardSeam, TheSplineStaysOnTheAnalyticCurveBetweenBasePoints) {
  // Inner segments: Catmull-Rom's tangents are central differences, exact for quadratics, so the
  // error is O(h³ · third derivative): 0.31 µm on the sine (h = 2 mm, A k³ = 2.5e-3 /mm²), half
  // that on the curved sine (A = 5 mm), and 0.16 nm on the curved seam, whose y = w (s/L)² is
  // quadratic. End segments: the virtual points make the end tangent the chord, about h κ / 2
  // off, which costs up to h² κ / 8 = 1.25 µm on the cylinder (κ = 1/400 mm); the sine has
  // κ = 0 at its ends.
  const StandardSeamParameters p = inProductFrame();
  const SeamModel sine = model(StandardSeam::kSine, p);
  const auto off_sine = [](const Eigen::Vector3d& q) {
    return std::abs(q.y() - 10.0 * std::sin(2 * kPi * q.x() / 100.0)) + std::abs(q.z());
  };
  EXPECT_LT(largestDeviation(sine, 0, sine.segmentCount(), off_sine), 4e-4);

  const SeamModel curved = model(StandardSeam::kCurved, p);
  const auto off_curved = [](const Eigen::Vector3d& q) {
    const double s = 400.0 * cylinderAngle(q, 400.0);
    return std::abs(std::hypot(q.x(), q.z() + 400.0) - 400.0) +
           std::abs(q.y() - 20.0 * (s / 200) * (s / 200));
  };
  const SeamModel curved_sine = model(StandardSeam::kCurvedSine, p);
  const auto off_curved_sine = [](const Eigen::Vector3d& q) {
    const double s = 400.0 * cylinderAngle(q, 400.0);
    return std::abs(std::hypot(q.x(), q.z() + 400.0) - 400.0) +
           std::abs(q.y() - 5.0 * std::sin(2 * kPi * s / 100));
  };
  const std::size_t last = curved.segmentCount() - 1;
  EXPECT_LT(largestDeviation(curved, 1, last, off_curved), 5e-7);
  EXPECT_LT(largestDeviation(curved_sine, 1, last, off_curved_sine), 2e-4);
  const double end_bound = 2.0 * 2.0 / (8.0 * 400.0);
  EXPECT_LT(largestDeviation(curved, 0, curved.segmentCount(), off_curved), end_bound);
  EXPECT_LT(largestDeviation(curved_sine, 0, curved.segmentCount(), off_curved_sine), end_bound);
}

TEST(StandardSeam, ArePlacedInTheBaseFrameByT_B_H) {
  const StandardSeamParameters in_h = inProductFrame();
  StandardSeamParameters in_b;
  in_b.T_B_H = Pose::fromXyzEulerDeg(600, -50, 120, 10, -20, 35);
  for (const StandardSeam kind : kAllSeams) {
    const std::vector<SeamBasePoint> h = points(kind, in_h);
    const std::vector<SeamBasePoint> b = points(kind, in_b);
    ASSERT_EQ(h.size(), b.size());
    for (std::size_t i = 0; i < h.size(); ++i) {
      ASSERT_LT((b[i].position_mm - in_b.T_B_H.transformPoint(h[i].position_mm)).norm(), 1e-12);
      ASSERT_LT((b[i].normal - in_b.T_B_H.transformVector(h[i].normal)).norm(), 1e-15);
    }
  }
  EXPECT_TRUE(StandardSeamParameters{}.T_B_H.isApprox(kDefaultStandardSeamT_B_H));
}

TEST(StandardSeam, LengthsMatchTheAnalyticCurves) {
  const StandardSeamParameters p;  // in B: length does not depend on the placement
  const double k = 2 * kPi / 100.0;
  const double line = 200.0;
  const double corner = 200.0 + 0.5 * kPi * 20.0;
  const double sine =
      simpson([&](double x) { return std::hypot(1.0, 10.0 * k * std::cos(k * x)); }, 200.0, 200000);
  // Curved: |dP/ds| = sqrt(1 + (2 w s / L²)²), integrated in closed form.
  const double c = 2 * 20.0 / (200.0 * 200.0);
  const double curved = 0.5 * (200.0 * std::hypot(1.0, c * 200.0) + std::asinh(c * 200.0) / c);
  const double curved_sine =
      simpson([&](double s) { return std::hypot(1.0, 5.0 * k * std::cos(k * s)); }, 200.0, 200000);
  EXPECT_NEAR(model(StandardSeam::kLine, p).length(), line, 1e-12);
  // The spline rounds the corner's curvature jumps at the two tangent points: 0.5 µm shorter.
  EXPECT_NEAR(model(StandardSeam::kCorner, p).length(), corner, 1e-3);
  // Smooth curves sampled every 2 mm: the interpolation error of Catmull-Rom, below 1e-6 relative.
  EXPECT_NEAR(model(StandardSeam::kSine, p).length(), sine, 1e-6 * sine);
  EXPECT_NEAR(model(StandardSeam::kCurved, p).length(), curved, 1e-6 * curved);
  EXPECT_NEAR(model(StandardSeam::kCurvedSine, p).length(), curved_sine, 1e-6 * curved_sine);
}

TEST(StandardSeam, CornerCurvatureIsOneOverTheRadiusMidArc) {
  const SeamModel corner = model(StandardSeam::kCorner, StandardSeamParameters{});
  // The arc runs from base point 50 to 66 in steps of 5.6°; base point 58 lies at 45°. On the
  // inner arc segments the cubic's curvature is 1/R within 1 % (+0.72 % at the base points,
  // −0.36 % between them); only the segments touching the tangent points round the jump.
  EXPECT_NEAR(corner.curvature({58, 0.0}), 1.0 / 20.0, 0.01 / 20.0);
  for (std::size_t n = 51; n < 65; ++n) {
    for (const double lambda : {0.0, 0.25, 0.5, 0.75}) {
      EXPECT_NEAR(corner.curvature({n, lambda}), 1.0 / 20.0, 0.01 / 20.0) << n << ", " << lambda;
    }
  }
  EXPECT_LT(corner.curvature({10, 0.5}), 1e-12);  // straight legs (rounding only)
  EXPECT_LT(corner.curvature({100, 0.5}), 1e-12);
}

TEST(StandardSeam, SinePeakCurvatureIsAmplitudeTimesWavenumberSquared) {
  const SeamModel sine = model(StandardSeam::kSine, StandardSeamParameters{});
  const double k = 2 * kPi / 100.0;
  // x = 25 mm (segment 12, λ = 0.5) is a crest, x = 75 mm a trough. The cubic's curvature is
  // O((k h)²) off, 0.33 % with h = 2 mm; a bound of 0.5 %.
  EXPECT_NEAR(sine.curvature({12, 0.5}), 10.0 * k * k, 5e-3 * 10.0 * k * k);
  EXPECT_NEAR(sine.curvature({37, 0.5}), 10.0 * k * k, 5e-3 * 10.0 * k * k);
}

TEST(StandardSeam, LineCanHaveMoreEvenlySpacedPoints) {
  StandardSeamParameters p = inProductFrame();
  p.line.base_points = 5;
  const std::vector<SeamBasePoint> line = points(StandardSeam::kLine, p);
  ASSERT_EQ(line.size(), 5U);
  for (std::size_t i = 0; i < line.size(); ++i) {
    EXPECT_LT((line[i].position_mm - Eigen::Vector3d(50.0 * static_cast<double>(i), 0, 0)).norm(), 1e-12);
  }
}

}  // namespace
}  // namespace rlw

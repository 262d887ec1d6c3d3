// location_tangents_test.cpp — the tangents and rates at the locations of a trajectory: exact on
// circles and lines, a straight run stays straight, a still leg keeps its orientation, and the
// Hermite tangent length keeps a cubic on its arc (rlw/motion/location_tangents.hpp).
#include "rlw/motion/location_tangents.hpp"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "rlw/core/random.hpp"
#include "rlw/core/units.hpp"
#include "rlw/geometry/cubic_segment.hpp"

namespace rlw {
namespace {

constexpr double kPi = 3.141592653589793;

Eigen::Vector3d onCircle(double radius, double angle_rad) {
  return {radius * std::cos(angle_rad), radius * std::sin(angle_rad), 0.0};
}
Eigen::Vector3d circleTangent(double angle_rad) { return {-std::sin(angle_rad), std::cos(angle_rad), 0.0}; }

// The window around points[n] as the generator fills it.
TangentWindow windowAt(const std::vector<Eigen::Vector3d>& points, std::size_t n) {
  TangentWindow w;
  w.before = static_cast<int>(std::min<std::size_t>(3, n));
  w.after = static_cast<int>(std::min<std::size_t>(3, points.size() - 1 - n));
  for (int i = -w.before; i <= w.after; ++i) {
    w.p[static_cast<std::size_t>(3 + i)] = points[static_cast<std::size_t>(static_cast<int>(n) + i)];
  }
  return w;
}

// The thesis' corner (6.4.4): a leg from (0, 0) to (100, 0), the R 50 arc in four 22.5° segments to
// (150, 50), a leg to (150, 150); `extra_leg_point` puts a location at (60, 0) on the first leg.
std::vector<Eigen::Vector3d> corner(bool extra_leg_point) {
  std::vector<Eigen::Vector3d> p = {{0, 0, 0}};
  if (extra_leg_point) p.push_back({60, 0, 0});
  for (int i = 0; i <= 4; ++i) {
    const double a = degToRad(22.5 * i);
    p.push_back({100 + 50 * std::sin(a), 50 * (1 - std::cos(a)), 0});
  }
  p.push_back({150, 150, 0});
  return p;
}

TEST(LocationTangents, CircleTangentIsPerpendicularToTheRadiusAndPointsOn) {
  Random rng(5);
  for (int trial = 0; trial < 200; ++trial) {
    const double r = rng.uniform(1.0, 500.0);
    const double a = rng.uniform(-kPi, kPi);
    const double b = a + rng.uniform(0.01, 1.5);
    const double c = b + rng.uniform(0.01, 1.5);
    const Eigen::Vector3d t = circleTangentAt(onCircle(r, a), onCircle(r, b), onCircle(r, c));
    EXPECT_NEAR((t - circleTangent(a)).norm(), 0.0, 1e-9) << trial;
    // The same circle seen from its other end, and from its middle point.
    EXPECT_NEAR((-circleTangentAt(onCircle(r, c), onCircle(r, b), onCircle(r, a)) - circleTangent(c)).norm(), 0.0,
                1e-9);
    EXPECT_NEAR((circleTangentAt(onCircle(r, b), onCircle(r, c), onCircle(r, a)) - circleTangent(b)).norm(), 0.0,
                1e-9);
  }
  // Collinear: the direction of a→b.
  EXPECT_NEAR((circleTangentAt({1, 1, 1}, {2, 3, 4}, {4, 7, 10}) - Eigen::Vector3d(1, 2, 3).normalized()).norm(), 0.0,
              1e-12);
  EXPECT_EQ(circleTangentAt({1, 1, 1}, {1, 1, 1}, {4, 7, 10}).norm(), 0.0);
}

TEST(LocationTangents, CircleCurvatureIsOneOverRAlongThePlanesNormalWhereverItIsTaken) {
  const Eigen::Vector3d centre(10, -20, 30);
  const Eigen::Vector3d k = circleCurvature(centre + onCircle(40, 0.1), centre + onCircle(40, 0.5),
                                            centre + onCircle(40, 1.2));
  EXPECT_NEAR((k - Eigen::Vector3d(0, 0, 1.0 / 40)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((circleCurvature(centre + onCircle(40, 2.0), centre + onCircle(40, 2.2), centre + onCircle(40, 3.0)) - k)
                  .norm(),
              0.0, 1e-15);
  // Travelled the other way round, the other sign.
  EXPECT_NEAR((circleCurvature(centre + onCircle(40, 1.2), centre + onCircle(40, 0.5), centre + onCircle(40, 0.1)) + k)
                  .norm(),
              0.0, 1e-15);
  EXPECT_EQ(circleCurvature({0, 0, 0}, {1, 1, 0}, {3, 3, 0}).norm(), 0.0);
}

TEST(LocationTangents, AnArcGetsItsCircleTangentsAndALineItsDirection) {
  // Unevenly spaced locations on a circle: every inner location gets the circle's tangent.
  std::vector<Eigen::Vector3d> arc;
  std::vector<double> angles;
  for (double a = 0.0; a < 2.5; a += 0.05 + 0.04 * std::sin(7 * a)) angles.push_back(a);
  for (double a : angles) arc.push_back(onCircle(80, a));
  for (std::size_t n = 1; n + 1 < arc.size(); ++n) {
    EXPECT_NEAR((locationTangent(windowAt(arc, n)) - circleTangent(angles[n])).norm(), 0.0, 1e-9) << n;
  }
  // And the ends mirror their neighbour's tangent about the chord: the circle's again, and along a
  // line its direction to the last bit (t1 a rounding off the chord).
  const Eigen::Vector3d first = endTangent(arc[1] - arc[0], locationTangent(windowAt(arc, 1)));
  EXPECT_NEAR((first - circleTangent(angles[0])).norm(), 0.0, 1e-9);
  const Eigen::Vector3d d = Eigen::Vector3d(1, 1, 0).normalized();
  EXPECT_NEAR((endTangent(4.878 * d + Eigen::Vector3d(0, 0, 1e-13), d) - d).norm(), 0.0, 1e-13);
  const std::vector<Eigen::Vector3d> line = {{0, 0, 0}, {50, 0, 0}, {150, 0, 0}, {200, 0, 0}, {300, 0, 0}};
  for (std::size_t n = 1; n + 1 < line.size(); ++n) {
    EXPECT_EQ(locationTangent(windowAt(line, n)), Eigen::Vector3d(1, 0, 0)) << n;
  }
}

TEST(LocationTangents, TheCornersLegsStayStraightAndItsArcGetsTheCircleTangents) {
  for (const bool extra : {false, true}) {
    const std::vector<Eigen::Vector3d> p = corner(extra);
    const std::size_t arc_start = extra ? 2 : 1;
    for (std::size_t n = 1; n + 1 < p.size(); ++n) {
      Eigen::Vector3d expected;
      if (n < arc_start) {
        expected = {1, 0, 0};
      } else if (n > arc_start + 4) {
        expected = {0, 1, 0};
      } else {
        const double a = degToRad(22.5 * static_cast<double>(n - arc_start));
        expected = {std::cos(a), std::sin(a), 0};
      }
      EXPECT_NEAR((locationTangent(windowAt(p, n)) - expected).norm(), 0.0, 1e-12) << "n " << n << " extra " << extra;
    }
  }
}

TEST(LocationTangents, APathThatTurnsBackOrStandsStillRestsItsPosition) {
  const std::vector<Eigen::Vector3d> back = {{0, 0, 0}, {10, 0, 0}, {20, 0, 0}, {10, 1, 0}, {0, 1, 0}};
  EXPECT_EQ(locationTangent(windowAt(back, 2)).norm(), 0.0);
  const std::vector<Eigen::Vector3d> still = {{0, 0, 0}, {10, 0, 0}, {10, 0, 1e-4}, {20, 0, 0}};
  EXPECT_EQ(locationTangent(windowAt(still, 1)).norm(), 0.0);
  EXPECT_EQ(locationTangent(windowAt(still, 2)).norm(), 0.0);
}

TEST(LocationTangents, TheHermiteTangentLengthKeepsTheCubicOnItsArc) {
  for (const double phi_deg : {5.0, 22.5, 45.0, 90.0}) {
    const double phi = degToRad(phi_deg);
    const double r = 50.0;
    const Eigen::Vector3d p0 = onCircle(r, 0.0);
    const Eigen::Vector3d p1 = onCircle(r, phi);
    const double m = hermiteTangentLength(p1 - p0, circleTangent(0.0), circleTangent(phi));
    EXPECT_NEAR(m, 4 * r * std::tan(phi / 4), 1e-9 * r) << phi_deg;
    const CubicSegment c = CubicSegment::hermite(p0, m * circleTangent(0.0), p1, m * circleTangent(phi));
    double worst = 0.0;
    for (int i = 0; i <= 1000; ++i) worst = std::max(worst, std::abs(c.value(i / 1000.0).norm() - r));
    // 4R tan(φ/4) is the classic best length: the error grows as φ⁶ (2.7e-4 R at 90°).
    EXPECT_LT(worst, 3e-4 * r * std::pow(phi / (kPi / 2), 6)) << phi_deg;
    if (phi_deg == 22.5) {
      EXPECT_LT(worst, 1e-5);  // the corner's arc segments, in mm: 0.01 µm
    }
  }
  // A line: the chord.
  EXPECT_DOUBLE_EQ(hermiteTangentLength({30, 40, 0}, Eigen::Vector3d(0.6, 0.8, 0), Eigen::Vector3d(0.6, 0.8, 0)), 50.0);
}

TEST(LocationTangents, AStillNeighbourGivesARateOfZeroOtherwiseTheThreePointRate) {
  RateWindow w;
  w.has_in = w.has_out = true;
  w.h_in = 10;
  w.h_out = 20;
  w.turns_in = false;
  w.turns_out = true;
  w.w_out = Eigen::Vector3d(0, 0, 0.02);
  EXPECT_EQ(locationRate(w).norm(), 0.0);  // the still leg before it wins
  w.turns_in = true;
  w.w_in = Eigen::Vector3d(0, 0, 0.01);
  w.w_out = Eigen::Vector3d(0, 0, 0.03);
  // The three-point formula (h_out w_in + h_in w_out) / (h_in + h_out).
  EXPECT_NEAR((locationRate(w) - Eigen::Vector3d(0, 0, (20 * 0.01 + 10 * 0.03) / 30)).norm(), 0.0, 1e-15);
  // The first and the last location: the one segment's rate.
  w.has_in = false;
  EXPECT_EQ(locationRate(w), w.w_out);
  w.has_in = true;
  w.has_out = false;
  EXPECT_EQ(locationRate(w), w.w_in);
}

}  // namespace
}  // namespace rlw

// euler_xyz_test.cpp — X-Y-Z Euler angles (Stäubli Rx Ry Rz) both ways, including β = ±90°
// (rlw/geometry/euler_xyz.hpp; thesis eq. 3.6 with the errata (docs/errata.md) of B.24–B.27).
#include <cmath>

#include <gtest/gtest.h>

#include "../support/random_geometry.hpp"
#include "rlw/core/units.hpp"
#include "rlw/geometry/euler_xyz.hpp"
#include "rlw/geometry/rotation.hpp"

namespace rlw {
namespace {

double angleDiff(double a, double b) { return std::abs(wrapAngle(a - b)); }

TEST(EulerXyz, IsTheProductRotXRotYRotZ) {
  // An independent construction: rotate the axes one at a time with the axis-angle formula B.15.
  const EulerXyz a{0.3, -0.7, 1.9};
  const Eigen::Matrix3d expected = rot(Eigen::Vector3d::UnitX(), a.rx) *
                                   rot(Eigen::Vector3d::UnitY(), a.ry) *
                                   rot(Eigen::Vector3d::UnitZ(), a.rz);
  EXPECT_LT((rotationFromEulerXyz(a) - expected).cwiseAbs().maxCoeff(), 1e-15);
  // And an element of the expanded product: r02 = sin β, r22 = cos γ cos β.
  const Eigen::Matrix3d r = rotationFromEulerXyz(a);
  EXPECT_NEAR(r(0, 2), std::sin(a.ry), 1e-15);
  EXPECT_NEAR(r(2, 2), std::cos(a.rx) * std::cos(a.ry), 1e-15);
}

TEST(EulerXyz, ThesisToolHasToolXAsWeldingDirection) {
  // Checked independently of the thesis: [0, 90, -90 deg] maps tool x onto flange −y.
  const Eigen::Matrix3d r = rotationFromEulerXyz({0.0, degToRad(90), degToRad(-90)});
  EXPECT_LT((r.col(0) - Eigen::Vector3d(0, -1, 0)).norm(), 1e-15);
  EXPECT_LT((r.col(2) - Eigen::Vector3d(1, 0, 0)).norm(), 1e-15);
}

TEST(EulerXyz, AnglesRoundTripAwayFromGimbalLock) {
  Random rng(1);
  for (int i = 0; i < 20000; ++i) {
    const EulerXyz a{rng.uniform(-kPi, kPi), rng.uniform(-0.4999 * kPi, 0.4999 * kPi),
                     rng.uniform(-kPi, kPi)};
    const EulerXyz b = eulerXyzFromRotation(rotationFromEulerXyz(a));
    ASSERT_LT(angleDiff(a.rx, b.rx), 1e-9) << i;
    ASSERT_LT(angleDiff(a.ry, b.ry), 1e-12) << i;
    ASSERT_LT(angleDiff(a.rz, b.rz), 1e-9) << i;
  }
}

TEST(EulerXyz, MatrixRoundTripOnRandomRotations) {
  Random rng(2);
  for (int i = 0; i < 20000; ++i) {
    const Eigen::Matrix3d r = test::randomQuaternion(rng).toRotationMatrix();
    const EulerXyz a = eulerXyzFromRotation(r);
    ASSERT_LE(std::abs(a.ry), kPi / 2);
    ASSERT_LE(std::abs(a.rx), kPi);
    ASSERT_LE(std::abs(a.rz), kPi);
    ASSERT_LT((rotationFromEulerXyz(a) - r).cwiseAbs().maxCoeff(), 1e-14) << i;
  }
}

TEST(EulerXyz, GimbalLockGivesRxZeroAndExactMatrix) {
  for (double ry_deg : {90.0, -90.0}) {
    for (double rx_deg : {-170.0, -30.0, 0.0, 45.0, 120.0}) {
      for (double rz_deg : {-90.0, 0.0, 10.0, 179.0}) {
        const EulerXyz a{degToRad(rx_deg), degToRad(ry_deg), degToRad(rz_deg)};
        const Eigen::Matrix3d r = rotationFromEulerXyz(a);
        const EulerXyz b = eulerXyzFromRotation(r);
        EXPECT_EQ(b.rx, 0.0);
        EXPECT_NEAR(b.ry, degToRad(ry_deg), 1e-7);
        // Only rz ± rx is defined at the lock: rz' = rz + rx at +90°, rz − rx at −90°.
        const double expected_rz = ry_deg > 0 ? a.rz + a.rx : a.rz - a.rx;
        EXPECT_LT(angleDiff(b.rz, expected_rz), 1e-9) << rx_deg << " " << rz_deg;
        EXPECT_LT((rotationFromEulerXyz(b) - r).cwiseAbs().maxCoeff(), 1e-14);
      }
    }
  }
}

TEST(EulerXyz, ThesisToolsComeBackUnchanged) {
  const EulerXyz tool{0.0, degToRad(90), degToRad(-90)};
  const EulerXyz b = eulerXyzFromRotation(rotationFromEulerXyz(tool));
  EXPECT_EQ(b.rx, 0.0);
  EXPECT_NEAR(radToDeg(b.ry), 90.0, 1e-12);
  EXPECT_NEAR(radToDeg(b.rz), -90.0, 1e-12);
}

TEST(EulerXyz, NearGimbalLockStaysExactInTheMatrix) {
  Random rng(3);
  for (double eps : {1e-3, 1e-6, 1e-9, 1e-11, 1e-13, 0.0}) {
    for (int i = 0; i < 200; ++i) {
      const double sign = i % 2 == 0 ? 1.0 : -1.0;
      const EulerXyz a{rng.uniform(-kPi, kPi), sign * (kPi / 2 - eps), rng.uniform(-kPi, kPi)};
      const Eigen::Matrix3d r = rotationFromEulerXyz(a);
      const EulerXyz b = eulerXyzFromRotation(r);
      ASSERT_LT((rotationFromEulerXyz(b) - r).cwiseAbs().maxCoeff(), 2e-14) << eps;
    }
  }
}

}  // namespace
}  // namespace rlw

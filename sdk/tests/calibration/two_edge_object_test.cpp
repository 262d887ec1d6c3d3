// two_edge_object_test.cpp — the two-edge object, its profile, the intersections P1–P3 and the
// sensor's pose from them (thesis 4.3.2, eq. 4.50–4.62; erratum of eq. 4.53 in docs/calibration.md), against the laser plane
// cut with the object's edges directly.
#include <array>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "rlw/calibration/edge_object_pose.hpp"
#include "rlw/calibration/profile_intersections.hpp"
#include "rlw/calibration/two_edge_object.hpp"
#include "rlw/core/random.hpp"
#include "rlw/core/units.hpp"
#include "rlw/sensor/laser_line_sensor_spec.hpp"
#include "rlw/sensor/sensor_noise.hpp"
#include "rlw/sensor/solid_profile.hpp"

namespace rlw {
namespace {

const LaserLineSensorSpec kSpec = LaserLineSensorSpec::falldorfS5A();

ConvexSolid solidOf(const TwoEdgeObject& object) {
  ConvexSolid s;
  for (const Eigen::Vector4d& h : object.halfSpaces()) s.half_spaces.push_back(h);
  return s;
}

// Where the laser plane of the sensor at T_E_S (through S, normal (cos α, 0, −sin α) in S) cuts
// edge i, in S.
Eigen::Vector3d cut(const TwoEdgeObject& object, int i, const Pose& T_E_S) {
  const double a = kSpec.diode_angle_rad;
  const Eigen::Vector3d r = T_E_S.transformVector(Eigen::Vector3d(std::cos(a), 0.0, -std::sin(a)));
  const Eigen::Vector3d n = object.edge(i);
  return T_E_S.inverse().transformPoint(r.dot(T_E_S.position()) / r.dot(n) * n);
}

TEST(TwoEdgeObject, EachEdgeLiesOnItsTwoFaces) {
  const TwoEdgeObject object;
  const auto h = object.halfSpaces();
  const std::array<std::array<int, 2>, 3> faces = {{{0, 1}, {0, 2}, {1, 2}}};  // ridge A∩B, A∩top, B∩top
  for (int i = 1; i <= 3; ++i) {
    const Eigen::Vector3d n = object.edge(i);
    EXPECT_NEAR(n.norm(), 1.0, 1e-15);
    for (const int f : faces[static_cast<std::size_t>(i - 1)]) {
      EXPECT_NEAR(h[static_cast<std::size_t>(f)].head<3>().dot(n), 0.0, 1e-15) << "edge " << i << " face " << f;
    }
  }
  // The ridge is virtual beyond the apex: above the top face.
  EXPECT_GT(h[2].head<3>().dot(5.0 * object.edge(1)), 0.0);
}

TEST(TwoEdgeObject, TheProfileLiesOnTheFacesAndKinksAtTheEdges) {
  const TwoEdgeObject object;
  const Pose T_E_S = Pose::translation(5.5, 0.2, -3.0) * Pose::fromXyzEulerDeg(0, 0, 0, 4, -3, 7);
  const ConvexSolid in_S = solidOf(object).transformed(T_E_S.inverse());
  std::vector<Eigen::Vector2d> profile;
  solidProfile(std::span<const ConvexSolid>(&in_S, 1), kSpec, 512, profile);
  ASSERT_GT(profile.size(), 400U);
  const double t = std::tan(kSpec.diode_angle_rad);
  for (const Eigen::Vector2d& p : profile) {
    const Eigen::Vector3d x_E = T_E_S.transformPoint(Eigen::Vector3d(p.y() * t, p.x(), p.y()));
    // On the surface: inside every half-space, on one of the upper faces.
    double top = -1e9;
    for (const Eigen::Vector4d& h : object.halfSpaces()) top = std::max(top, h.head<3>().dot(x_E) - h.w());
    ASSERT_NEAR(top, 0.0, 1e-9);
  }
  const Result<ProfileIntersections> found = profileIntersections(profile, kSpec.diode_angle_rad, true);
  ASSERT_TRUE(found.ok()) << found.error().message();
  for (int i = 1; i <= 3; ++i) {
    EXPECT_LT((found->P_S[static_cast<std::size_t>(i - 1)] - cut(object, i, T_E_S)).norm(), 1e-9) << "P" << i;
  }
  EXPECT_LT(found->fit_rms_mm, 1e-9);
}

TEST(EdgeObjectPose, RecoversTheSensorPoseFromExactIntersections) {
  const TwoEdgeObject object;
  Random rng(3);
  for (int trial = 0; trial < 200; ++trial) {
    const Pose T_E_S =
        Pose::translation(rng.uniform(3.5, 7.5), rng.uniform(-1.5, 1.5), rng.uniform(-4.0, -2.0)) *
        Pose::fromXyzEulerDeg(0, 0, 0, rng.uniform(-12, 12), rng.uniform(-10, 10), rng.uniform(-15, 15));
    const std::array<Eigen::Vector3d, 3> P = {cut(object, 1, T_E_S), cut(object, 2, T_E_S), cut(object, 3, T_E_S)};
    // The guess: the poses' centre, as the procedure has it.
    const Result<Pose> found = sensorPoseOnObject(P, object, kSpec.diode_angle_rad, Pose::translation(5.5, 0, -3));
    ASSERT_TRUE(found.ok()) << found.error().message();
    ASSERT_LT(found->distanceTo(T_E_S), 1e-9) << "trial " << trial;
    ASSERT_LT(found->angleTo(T_E_S), 1e-11) << "trial " << trial;
  }
}

TEST(EdgeObjectPose, Eq453HoldsWithSquaredDistancesNotDistances) {
  const TwoEdgeObject object;
  const Pose T_E_S = Pose::translation(5.5, 0.3, -3.0);
  const std::array<Eigen::Vector3d, 3> P = {cut(object, 1, T_E_S), cut(object, 2, T_E_S), cut(object, 3, T_E_S)};
  const std::array<Eigen::Vector3d, 3> n = {object.edge(1), object.edge(2), object.edge(3)};
  Eigen::Vector3d t;
  for (int i = 0; i < 3; ++i) {
    t(i) = T_E_S.transformPoint(P[static_cast<std::size_t>(i)]).norm();  // |^E P_i| = t_i
  }
  const int pairs[3][2] = {{0, 1}, {0, 2}, {1, 2}};
  for (const auto& ij : pairs) {
    const auto i = static_cast<std::size_t>(ij[0]);
    const auto j = static_cast<std::size_t>(ij[1]);
    const double lhs = t(ij[0]) * t(ij[0]) + t(ij[1]) * t(ij[1]) - 2.0 * t(ij[0]) * t(ij[1]) * n[i].dot(n[j]);
    const double d = (P[i] - P[j]).norm();
    EXPECT_NEAR(lhs - d * d, 0.0, 1e-9);      // the law of cosines
    EXPECT_GT(std::abs(lhs - d), 1.0);          // the printed d_ij is not the distance
  }
  const Result<Eigen::Vector3d> solved = solveEdgeDistances(P, n, t + Eigen::Vector3d(0.5, -0.4, 0.3));
  ASSERT_TRUE(solved.ok());
  EXPECT_LT((*solved - t).norm(), 1e-9);
}

TEST(EdgeObjectPose, SensorNoiseLeavesMicrometres) {
  // Ten noisy profiles of the Falldorf sensor (table 3.1: s_z noise 10 µm, 5 µm steps), their
  // intersections averaged, as the procedure does (4.3.4).
  const TwoEdgeObject object;
  const Pose T_E_S = Pose::translation(5.4, -0.3, -2.9) * Pose::fromXyzEulerDeg(0, 0, 0, 6, 3, -9);
  const ConvexSolid in_S = solidOf(object).transformed(T_E_S.inverse());
  Random rng(5);
  std::array<Eigen::Vector3d, 3> mean = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  for (int k = 0; k < 10; ++k) {
    std::vector<Eigen::Vector2d> profile;
    solidProfile(std::span<const ConvexSolid>(&in_S, 1), kSpec, 512, profile);
    for (Eigen::Vector2d& p : profile) {
      p.y() = kSpec.quantisation.sz_mm * std::round((p.y() + rng.symmetric(kSpec.noise.sz_mm)) / kSpec.quantisation.sz_mm);
    }
    const Result<ProfileIntersections> found = profileIntersections(profile, kSpec.diode_angle_rad, true);
    ASSERT_TRUE(found.ok());
    for (std::size_t i = 0; i < 3; ++i) mean[i] += 0.1 * found->P_S[i];
  }
  const Result<Pose> pose = sensorPoseOnObject(mean, object, kSpec.diode_angle_rad, Pose::translation(5.5, 0, -3));
  ASSERT_TRUE(pose.ok());
  EXPECT_LT(pose->distanceTo(T_E_S), 0.01);
  // The orientation is the weaker part (the thesis' range measurements found the same, 4.3.2): the
  // triangle is 7 mm across and P1 is extrapolated.
  EXPECT_LT(pose->angleTo(T_E_S), degToRad(0.15));
}

TEST(ProfileIntersections, AFlatProfileIsRefused) {
  std::vector<Eigen::Vector2d> flat;
  for (int k = 0; k < 200; ++k) flat.emplace_back(-7.0 + 14.0 * k / 199.0, 0.3);
  const Result<ProfileIntersections> found = profileIntersections(flat, kSpec.diode_angle_rad, true);
  ASSERT_FALSE(found.ok());
  EXPECT_FALSE(profileIntersections(std::vector<Eigen::Vector2d>(10, Eigen::Vector2d::Zero()), 0.5, true).ok());
}

}  // namespace
}  // namespace rlw

// seam_pose_in_sensor_test.cpp — from features to T_S_G, and the erratum to eq. 3.12
// (rlw/sensor/seam_pose_in_sensor.hpp).
#include <cmath>
#include <memory>

#include <gtest/gtest.h>

#include "rlw/core/random.hpp"
#include "rlw/core/units.hpp"
#include "rlw/seam/standard_seam.hpp"
#include "rlw/sensor/laser_line_sensor_model.hpp"
#include "rlw/sensor/seam_pose_in_sensor.hpp"

namespace rlw {
namespace {

const LaserLineSensorSpec kS5A = LaserLineSensorSpec::falldorfS5A();

TEST(SensorPose, TiltInvertsTheLineAngle) {
  const double alpha = kS5A.diode_angle_rad;
  for (double theta = -1.5; theta <= 1.5; theta += 0.01) {
    const double srx = std::atan(std::tan(alpha) * std::tan(theta));
    ASSERT_NEAR(surfaceTiltFromLineAngle(srx, alpha), theta, 1e-12);
  }
  EXPECT_NEAR(surfaceTiltFromLineAngle(0.5 * kPi, alpha), 0.5 * kPi, 1e-15);
}

TEST(SensorPose, ReproducesTheSeamFrameOfATiltedAlignedSeam) {
  for (const double theta_deg : {-50.0, -12.0, 0.0, 8.0, 33.0, 70.0}) {
    const double theta = degToRad(theta_deg);
    const Eigen::Vector3d normal(0.0, -std::sin(theta), std::cos(theta));
    Result<SeamModel> line =
        SeamModel::create({{Eigen::Vector3d(-100, 0, 0), normal}, {Eigen::Vector3d(100, 0, 0), normal}});
    ASSERT_TRUE(line.ok());
    const auto seam = std::make_shared<const SeamModel>(std::move(line).value());
    Result<LaserLineSensorModel> sensor = LaserLineSensorModel::create(kS5A, seam);
    ASSERT_TRUE(sensor.ok());
    const Pose T_S_G_true =
        Pose::translation(1.5 * std::tan(kS5A.diode_angle_rad), -3.0, 1.5) * Pose::rotX(theta);
    const Pose T_F_S = Pose::translation(10, 0, 0) * Pose::rotX(theta) * T_S_G_true.inverse();
    const SensorFeatures f = sensor->measureNominal(T_F_S);
    ASSERT_TRUE(f.onsheet);

    const Pose T_F_G = T_F_S * seamPoseInSensor(f, kS5A);
    const PlaneIntersection& hit = sensor->lastIntersection();
    EXPECT_LT((T_F_G.position() - hit.point_mm).norm(), 1e-9);
    EXPECT_TRUE(T_F_G.isApprox(seam->frame(hit.location), 1e-9, 1e-9)) << theta_deg;
    // Eq. 3.12 as printed, Trans · Rot_x(−s_rx), misses the tilt by θ + s_rx.
    const Pose printed = Pose::translation(f.sx_mm, f.sy_mm, f.sz_mm) * Pose::rotX(-f.srx_rad);
    EXPECT_NEAR((T_F_S * printed).angleTo(T_F_G), std::abs(theta + f.srx_rad), 1e-9);
  }
}

TEST(SensorPose, PutsTheSeamPointBackWhereTheDiodePlaneCutsTheSeam) {
  Result<SeamModel> curved = makeStandardSeam(StandardSeam::kCurvedSine, {});
  ASSERT_TRUE(curved.ok());
  const auto seam = std::make_shared<const SeamModel>(std::move(curved).value());
  Result<LaserLineSensorModel> sensor = LaserLineSensorModel::create(kS5A, seam);
  ASSERT_TRUE(sensor.ok());
  Random rng(31);
  int onsheet = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    // Sensors near the seam, turned by up to about 20° about each axis.
    const Pose T_F_G = seam->frame(seam->locationAtArcLength(rng.uniform(5.0, seam->length() - 5.0)));
    const Pose offset =
        Pose::fromXyzEuler(rng.uniform(-3, 3), rng.uniform(-6, 6), rng.uniform(-4, 4),
                           rng.uniform(-0.35, 0.35), rng.uniform(-0.35, 0.35), rng.uniform(-0.35, 0.35));
    const Pose T_F_S = T_F_G * offset;
    const SensorFeatures f = sensor->measureNominal(T_F_S);
    if (!f.onsheet) continue;
    ++onsheet;
    const PlaneIntersection& hit = sensor->lastIntersection();
    ASSERT_LT((T_F_S * seamPoseInSensor(f, kS5A)).distanceTo(Pose::translation(hit.point_mm)), 1e-9);
    // Eq. 3.11, to the intersection tolerance: |s_x cos α − s_z sin α| < 1e-9 mm.
    ASSERT_NEAR(f.sx_mm, f.sz_mm * std::tan(kS5A.diode_angle_rad), 1e-9 / std::cos(kS5A.diode_angle_rad));
    ASSERT_LT((seam->position(hit.location) - hit.point_mm).norm(), 1e-12);
  }
  EXPECT_GT(onsheet, 1000);
}

}  // namespace
}  // namespace rlw

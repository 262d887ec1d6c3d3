// emulated_camera_test.cpp — the emulated coaxial camera, the calibration scene and the tools'
// mounting (rlw/emulator/emulated_camera.hpp, calibration_scene.hpp, tool_mounting.hpp): the
// pinhole where the camera model puts it, the pilot's reflection as the mirror makes it, marks where
// the laser fired, profiles on the two-edge object, determinism.
#include <array>
#include <cmath>
#include <numeric>
#include <vector>

#include <gtest/gtest.h>

#include "rlw/calibration/pilot_orientation.hpp"
#include "rlw/calibration/spot_detection.hpp"
#include "rlw/emulator/emulated_calibration_cell.hpp"
#include "rlw/geometry/rotation.hpp"
#include "rlw/sensor/solid_profile.hpp"

namespace rlw {
namespace {

// Moves the tool T_N_T (as mounted) to T_B_T and waits until the arm rests.
void moveActual(EmulatedCalibrationCell& c, const Pose& T_N_T, const Pose& T_B_T) {
  IRobot& robot = c.cell().robot();
  if (!robot.status()->powered) {
    ASSERT_TRUE(robot.enablePower().ok());
  }
  const Status moved = robot.moveJ(T_B_T, Tool{"tool", T_N_T}, Frame{}, JointMotion{});
  ASSERT_TRUE(moved.ok()) << moved.error().message();
  for (int k = 0; k < 1000 && robot.status()->moving; ++k) ASSERT_TRUE(c.cell().sleepFor(20'000'000).ok());
  ASSERT_TRUE(c.cell().sleepFor(300'000'000).ok());
}

std::unique_ptr<EmulatedCalibrationCell> makeCell(const EmulatedCalibrationCellConfig& config = {}) {
  Result<std::unique_ptr<EmulatedCalibrationCell>> made = EmulatedCalibrationCell::create(config);
  EXPECT_TRUE(made.ok());
  return made.ok() ? std::move(*made) : nullptr;
}

TEST(EmulatedCamera, ThePinholeShowsWhereTheCameraModelPutsIt) {
  auto c = makeCell();
  const CalibrationTruth& truth = c->truth();
  const Pose T_N_P = truth.tools.T_N_P();
  const Pose T_B_R = c->config().scene.T_B_R_laser;
  double area_in_focus = 0.0;
  for (const double height : {0.0, 2.5}) {
    // The pilot frame 0.4 mm and −0.7 mm off the pinhole, turned 0.2 rad, tilted 3°, `height` above.
    const Pose T_B_P = T_B_R * Pose::translation(0.4, -0.7, height) * Pose::rotZ(0.2) * Pose::rotX(degToRad(3.0));
    moveActual(*c, T_N_P, T_B_P);
    const Result<Image> image = c->camera().capture();
    ASSERT_TRUE(image.ok());
    EXPECT_EQ(image->t_ns, c->cell().now());
    const Eigen::Vector3d pinhole_P = c->cell().actualToolPose(T_N_P).inverse().transformPoint(T_B_R.position());
    const Eigen::Vector2d expected = truth.camera.pixelOf(pinhole_P.head<2>());  // telecentric: x and y only
    const std::optional<Spot> spot = spotNearest(*image, 60, expected);
    ASSERT_TRUE(spot);
    EXPECT_LT((spot->centre_px - expected).norm(), 0.1) << "height " << height;
    if (height == 0.0) {
      area_in_focus = static_cast<double>(spot->area_px);
      // A disk of 0.1 mm radius, seen 3° obliquely: about π (0.1 · 59.7)² pixels.
      EXPECT_NEAR(area_in_focus, kPi * 0.1 * 0.1 * 59.8 * 59.6, 25.0);
    } else {
      EXPECT_GT(static_cast<double>(spot->area_px), area_in_focus);  // blurred
    }
  }
  const Result<CameraInfo> info = c->camera().info();
  ASSERT_TRUE(info.ok());
  EXPECT_EQ(info->width_px, 640);
  EXPECT_EQ(info->pixels_per_mm_x, 60.0);  // the data sheet's, not the truth
}

TEST(EmulatedCamera, ThePilotsReflectionIsTheMirrorImageOfItsFocus) {
  auto c = makeCell();
  const Pose T_N_P = c->truth().tools.T_N_P();
  const Pose T_B_M = c->config().scene.T_B_R_laser *
                     Pose::translation(c->config().scene.laser_object.mirror_centre_mm.x(),
                                       c->config().scene.laser_object.mirror_centre_mm.y(), 0.0);
  ASSERT_TRUE(c->cell().laser().setPilot(true).ok());
  std::vector<double> areas;
  for (const double h : {-1.0, 0.0, 1.0}) {
    // Over the mirror, tilted 0.7° about x, the pilot focus h above it.
    moveActual(*c, T_N_P, T_B_M * Pose::rotX(degToRad(0.7)) * Pose::translation(0.0, 0.0, h));
    const Result<Image> image = c->camera().capture();
    ASSERT_TRUE(image.ok());
    const std::vector<Spot> spots = findSpots(*image, 60);
    ASSERT_EQ(spots.size(), 1U);
    // The focus mirrored in the mirror's plane, in P.
    const Pose T_B_P = c->cell().actualToolPose(T_N_P);
    const Eigen::Vector3d focus_M = T_B_M.inverse().transformPoint(T_B_P.position());
    const Eigen::Vector3d image_B = T_B_M.transformPoint(Eigen::Vector3d(focus_M.x(), focus_M.y(), -focus_M.z()));
    const Eigen::Vector2d expected = c->truth().camera.pixelOf(T_B_P.inverse().transformPoint(image_B).head<2>());
    EXPECT_LT((spots[0].centre_px - expected).norm(), 0.1) << "h " << h;
    areas.push_back(static_cast<double>(spots[0].area_px));
  }
  EXPECT_LT(areas[1], areas[0]);  // smallest with the focus on the mirror
  EXPECT_LT(areas[1], areas[2]);
  ASSERT_TRUE(c->cell().laser().setPilot(false).ok());
  moveActual(*c, T_N_P, T_B_M * Pose::translation(0.0, 0.0, 0.0));
  EXPECT_TRUE(findSpots(*c->camera().capture(), 60).empty());  // no pilot, no reflection
}

TEST(EmulatedCamera, TheAnodisedPlateKeepsTheMarksOfTheLaser) {
  auto c = makeCell();
  const CalibrationTruth& truth = c->truth();
  const CalibrationSceneConfig& scene = c->config().scene;
  const Pose T_B_spot = scene.T_B_R_laser * Pose::translation(20.0, 1.0, 0.0);
  // The YAG focus 2 mm above the plate: a mark of the beam's radius 2 mm from its waist.
  moveActual(*c, truth.tools.T_N_L, T_B_spot * Pose::translation(0.0, 0.0, 2.0));
  ILaser& laser = c->cell().laser();
  ASSERT_TRUE(laser.selectStation(1).ok());
  ASSERT_TRUE(laser.setPower(500.0).ok());
  ASSERT_TRUE(laser.fire(true).ok());
  ASSERT_TRUE(c->cell().sleepFor(20'000'000).ok());
  ASSERT_TRUE(laser.fire(false).ok());
  moveActual(*c, truth.tools.T_N_P(), T_B_spot);
  const Result<Image> image = c->camera().capture();
  ASSERT_TRUE(image.ok());
  const std::vector<PlateMark> marks = c->scene().surfaces()[0].marks;
  ASSERT_EQ(marks.size(), 1U);
  const double radius = std::hypot(scene.yag_waist_radius_mm, 2.0 * scene.yag_half_angle_rad);
  EXPECT_NEAR(marks[0].radius_mm, radius, 1e-3);
  const std::optional<Spot> spot = spotNearest(*image, 60, truth.camera.pixelOf(Eigen::Vector2d::Zero()));
  ASSERT_TRUE(spot);
  // The thresholded area: the disk and the part of its soft edge above gray level 60, some 6 % more.
  const double disk_px = kPi * radius * radius * 59.8 * 59.6;
  EXPECT_GT(static_cast<double>(spot->area_px), disk_px);
  EXPECT_LT(static_cast<double>(spot->area_px), 1.1 * disk_px);
  EXPECT_LT((spot->centre_px - truth.camera.pixelOf(Eigen::Vector2d::Zero())).norm(), 1.0);
}

TEST(EmulatedCamera, ImagesAreSeededAndNoisy) {
  const auto capture = [](std::uint64_t seed) {
    EmulatedCalibrationCellConfig config;
    config.seed = seed;
    auto c = makeCell(config);
    return *c->camera().capture();
  };
  const Image a = capture(1);
  const Image b = capture(1);
  const Image d = capture(2);
  EXPECT_EQ(a.pixels, b.pixels);
  EXPECT_NE(a.pixels, d.pixels);
  // Over the black surface (the cell's start pose sees no object): level 12, σ = 2.
  const double mean = std::accumulate(a.pixels.begin(), a.pixels.end(), 0.0) / static_cast<double>(a.pixels.size());
  double var = 0.0;
  for (const std::uint8_t p : a.pixels) var += (p - mean) * (p - mean);
  EXPECT_NEAR(mean, 12.0, 0.1);
  EXPECT_NEAR(std::sqrt(var / static_cast<double>(a.pixels.size())), 2.0, 0.15);
}

TEST(EmulatedSensor, TheProfileFallsOnTheTwoEdgeObject) {
  EmulatedCalibrationCellConfig config;
  config.sensor_noise = false;
  auto c = makeCell(config);
  const Pose T_N_S = c->truth().tools.T_N_S;
  moveActual(*c, T_N_S, c->config().scene.T_B_E_sensor * Pose::translation(5.5, 0.3, -3.0) * Pose::rotZ(0.1));
  ISensor& sensor = c->cell().sensor();
  ASSERT_TRUE(sensor.start(SensorMode::kFreeRunning).ok());
  ASSERT_TRUE(c->cell().sleepFor(50'000'000).ok());
  ASSERT_TRUE(sensor.stop().ok());
  ASSERT_TRUE(c->cell().sleepFor(50'000'000).ok());
  std::array<SensorResult, 32> results;
  const Result<std::size_t> n = sensor.drainResults(results);
  ASSERT_TRUE(n.ok());
  ASSERT_GT(*n, 3U);
  // The last image: the solids' profile at the sensor's actual pose when it was taken.
  const std::span<const AcquisitionTruth> taken = c->cell().acquisitions();
  ASSERT_FALSE(taken.empty());
  ASSERT_EQ(taken.back().trigger_index, results[*n - 1].trigger_index);
  std::vector<ConvexSolid> in_S;
  const Pose T_S_B = taken.back().T_B_S_actual.inverse();
  for (const ConvexSolid& s : c->scene().solids()) in_S.push_back(s.transformed(T_S_B));
  std::vector<Eigen::Vector2d> expected;
  solidProfile(in_S, LaserLineSensorSpec::falldorfS5A(), 512, expected);
  ASSERT_GT(expected.size(), 400U);
  const std::vector<Eigen::Vector2d>& profile = results[*n - 1].profile_mm;
  ASSERT_EQ(profile.size(), expected.size());
  for (std::size_t i = 0; i < profile.size(); ++i) ASSERT_LT((profile[i] - expected[i]).norm(), 1e-9) << i;
}

TEST(ToolMounting, TheToolsDeviateByTheConfiguredAmounts) {
  ToolMountDeviations d;
  const MountedTools a = mountTools(referenceLaserTool(), referenceSensorTool(), d);
  EXPECT_NEAR(a.T_N_L.distanceTo(referenceLaserTool()), 1.5, 1e-9);
  EXPECT_NEAR(a.T_N_S.distanceTo(referenceSensorTool()), 1.5, 1e-9);
  EXPECT_NEAR(a.T_N_S.angleTo(referenceSensorTool()), degToRad(0.5), 1e-12);
  // The beam tilted by 0.5°, the laser's x the nominal's as nearly as the tilt allows (eq. 4.31–4.32).
  const Eigen::Matrix3d Rn = referenceLaserTool().rotationMatrix();
  const Eigen::Matrix3d Ra = a.T_N_L.rotationMatrix();
  EXPECT_NEAR(std::acos(Ra.col(2).dot(Rn.col(2))), degToRad(0.5), 1e-12);
  EXPECT_LT((Ra - frameWithAxis(Rn, Ra.col(2))).norm(), 1e-14);
  EXPECT_NEAR(Ra.col(1).dot(Rn.col(0)), 0.0, 1e-15);  // y_a ⊥ x_n: no turn about the beam
  EXPECT_NEAR((a.T_N_L.inverse() * a.T_N_P()).position().z(), -d.focal_offset_mm, 1e-12);
  const MountedTools b = mountTools(referenceLaserTool(), referenceSensorTool(), d);
  EXPECT_TRUE(a.T_N_L.isApprox(b.T_N_L) && a.T_N_S.isApprox(b.T_N_S));
  d.seed = 9;
  EXPECT_FALSE(mountTools(referenceLaserTool(), referenceSensorTool(), d).T_N_L.isApprox(a.T_N_L, 1e-3, 1e-6));
  d.laser_tilt_rad = degToRad(6.0);
  EXPECT_FALSE(d.validate().ok());
}

}  // namespace
}  // namespace rlw

// emulated_laser_test.cpp — the emulated laser: settings and their bounds, manual firing and the
// interlocks (refused, and stopped at once), the laser switched along a path by the equipment of
// its points, and the weld record of where the focal point really was.
#include "rlw/emulator/emulated_laser.hpp"

#include <gtest/gtest.h>

#include "cell_test_support.hpp"
#include "rlw/experiments/motion_experiment.hpp"
#include "rlw/kinematics/dgm.hpp"
#include "rlw/kinematics/igm.hpp"

namespace rlw::test {
namespace {

LaserStatus laserStatus(EmulatedCell& cell) {
  const Result<LaserStatus> s = cell.laser().status();
  EXPECT_TRUE(s.ok());
  return s.ok() ? *s : LaserStatus{};
}

TEST(Laser, StartsOffWithItsLimits) {
  auto cell = makeCell();
  const LaserStatus s = laserStatus(*cell);
  EXPECT_EQ(s.station, 0);
  EXPECT_TRUE(s.door_closed);
  EXPECT_FALSE(s.emergency_stop);
  EXPECT_FALSE(s.pilot_on);
  EXPECT_FALSE(s.firing);
  EXPECT_EQ(s.power_setpoint_w, 0.0);
  EXPECT_EQ(s.max_power_w, 4000.0);
  EXPECT_FALSE(s.last_error.has_value());
}

TEST(Laser, SettingsOutOfRangeAreRefusedAndChangeNothing) {
  auto cell = makeCell();
  for (const int station : {0, 5, -1}) {
    const Status s = cell->laser().selectStation(station);
    ASSERT_FALSE(s.ok());
    EXPECT_EQ(s.error().kind(), ErrorKind::kInvalidArgument);
  }
  for (const double watts : {-1.0, 4000.5, std::nan("")}) {
    const Status s = cell->laser().setPower(watts);
    ASSERT_FALSE(s.ok());
    EXPECT_EQ(s.error().kind(), ErrorKind::kInvalidArgument);
  }
  EXPECT_EQ(laserStatus(*cell).station, 0);
  EXPECT_EQ(laserStatus(*cell).power_setpoint_w, 0.0);
  ASSERT_TRUE(cell->laser().selectStation(4).ok());
  ASSERT_TRUE(cell->laser().setPower(4000.0).ok());
  ASSERT_TRUE(cell->laser().setPilot(true).ok());
  const LaserStatus s = laserStatus(*cell);
  EXPECT_EQ(s.station, 4);
  EXPECT_EQ(s.power_setpoint_w, 4000.0);
  EXPECT_TRUE(s.pilot_on);
}

TEST(Laser, FiringIsRefusedNamingTheOpenInterlock) {
  auto cell = makeCell();
  const auto refused = [&](std::string_view words) {
    const Status s = cell->laser().fire(true);
    ASSERT_FALSE(s.ok()) << words;
    EXPECT_EQ(s.error().kind(), ErrorKind::kRefused);
    EXPECT_NE(s.error().message().find(words), std::string_view::npos) << s.error().message();
    EXPECT_FALSE(laserStatus(*cell).firing);
  };
  refused("station");
  ASSERT_TRUE(cell->laser().selectStation(1).ok());
  cell->setDoorClosed(false);
  EXPECT_FALSE(laserStatus(*cell).door_closed);
  refused("door");
  cell->pressEmergencyStop();
  EXPECT_TRUE(laserStatus(*cell).emergency_stop);
  refused("door is open and the emergency stop");
  cell->setDoorClosed(true);
  refused("emergency stop");
  cell->releaseEmergencyStop();
  ASSERT_TRUE(cell->laser().fire(true).ok());
  ASSERT_TRUE(cell->sleepFor(40'000'000).ok());
  EXPECT_EQ(cell->weldRecord().size(), 10U);  // nothing was recorded while refused
}

TEST(Laser, ManualFiringRecordsTheActualFocalPointEveryCycle) {
  auto cell = makeCell();
  ASSERT_TRUE(cell->laser().selectStation(2).ok());
  ASSERT_TRUE(cell->laser().setPower(1500.0).ok());
  ASSERT_TRUE(cell->sleepUntil(20'000'000).ok());
  ASSERT_TRUE(cell->laser().fire(true).ok());
  EXPECT_TRUE(laserStatus(*cell).firing);
  const Status switching = cell->laser().selectStation(3);
  ASSERT_FALSE(switching.ok());
  EXPECT_EQ(switching.error().kind(), ErrorKind::kRefused);
  ASSERT_TRUE(cell->sleepFor(40'000'000).ok());
  ASSERT_TRUE(cell->laser().fire(false).ok());
  ASSERT_TRUE(cell->sleepFor(40'000'000).ok());
  const std::span<const WeldSample> record = cell->weldRecord();
  ASSERT_EQ(record.size(), 10U);
  const Pose T_B_L = cell->actualToolPose(referenceLaserTool());
  for (std::size_t i = 0; i < record.size(); ++i) {
    EXPECT_EQ(record[i].t_ns, 24'000'000 + static_cast<Nanoseconds>(i) * kCycleNs);
    EXPECT_EQ(record[i].power_w, 1500.0);
    EXPECT_EQ(record[i].station, 2);
    EXPECT_LT((record[i].focal_point_mm - T_B_L.position()).norm(), 1e-9);
    EXPECT_LT((record[i].beam_direction + T_B_L.transformVector(Eigen::Vector3d::UnitZ())).norm(), 1e-12);
  }
  EXPECT_FALSE(laserStatus(*cell).last_error.has_value());
  cell->clearWeldRecord();
  EXPECT_TRUE(cell->weldRecord().empty());
}

TEST(Laser, AnInterlockThatOpensStopsTheLightAtOnce) {
  for (const bool door : {true, false}) {
    auto cell = makeCell();
    ASSERT_TRUE(cell->laser().selectStation(1).ok());
    ASSERT_TRUE(cell->laser().fire(true).ok());
    ASSERT_TRUE(cell->sleepFor(20'000'000).ok());
    if (door) {
      cell->setDoorClosed(false);
    } else {
      cell->pressEmergencyStop();
    }
    // In the same call, before any further cycle.
    const LaserStatus s = laserStatus(*cell);
    EXPECT_FALSE(s.firing);
    ASSERT_TRUE(s.last_error.has_value());
    EXPECT_EQ(s.last_error->kind(), ErrorKind::kRefused);
    EXPECT_NE(s.last_error->message().find(door ? "door" : "emergency stop"), std::string_view::npos);
    ASSERT_TRUE(cell->sleepFor(20'000'000).ok());
    EXPECT_EQ(cell->weldRecord().size(), 5U);
    EXPECT_EQ(cell->weldRecord().back().t_ns, 20'000'000);
    // Closing it again does not switch the light back on.
    cell->setDoorClosed(true);
    cell->releaseEmergencyStop();
    ASSERT_TRUE(cell->sleepFor(20'000'000).ok());
    EXPECT_FALSE(laserStatus(*cell).firing);
    EXPECT_EQ(cell->weldRecord().size(), 5U);
  }
}

TEST(Laser, TheWeldRecordKeepsItsCapacityAndCountsTheRest) {
  EmulatedCellConfig config;
  config.weld_record_capacity = 3;
  auto cell = makeCell(config);
  ASSERT_TRUE(cell->laser().selectStation(1).ok());
  ASSERT_TRUE(cell->laser().fire(true).ok());
  ASSERT_TRUE(cell->sleepFor(20'000'000).ok());
  EXPECT_EQ(cell->weldRecord().size(), 3U);
  EXPECT_EQ(cell->weldSamplesDropped(), 2U);
}

// ---- path firing ----

// A weld along the line experiment's frame: on at x = 50 mm (1000 W), 2000 W from x = 100 mm, off
// at x = 150 mm, the robot going on to 200 mm. `during` runs every cycle with the tool's x in H.
struct Weld {
  std::vector<WeldSample> record;
  std::vector<JointSample> samples;
  Pose T_B_H;
};

template <typename During>
Weld weldLine(EmulatedCell& cell, During&& during) {
  const MotionExperiment line = MotionExperiment::make(MotionExperimentKind::kLine);
  MotionDescriptor motion;
  const auto at = [&](double x, bool on, double watts) {
    return PathPoint{Pose::translation(x, 0.0, 0.0), motion, Equipment{on, watts, on, false}};
  };
  EXPECT_TRUE(cell.robot().enablePower().ok());
  EXPECT_TRUE(cell.laser().selectStation(1).ok());
  const Pose T_B_N = line.frame.T_B_F * line.tool.T_N_T.inverse();
  const Result<JointVector> q0 = igm(RobotSpec::rx90(), T_B_N, Configuration{}, *cell.robot().here());
  EXPECT_TRUE(q0.ok());
  EXPECT_TRUE(cell.robot().moveJ(*q0, JointMotion{}).ok());
  waitForRest(cell);
  EXPECT_TRUE(cell.sleepFor(300'000'000).ok());
  (void)drainSamples(cell.robot());
  const std::vector<PathPoint> points = {at(50.0, true, 1000.0), at(100.0, true, 2000.0),
                                         at(150.0, false, 0.0), at(200.0, false, 0.0)};
  EXPECT_TRUE(cell.robot().startTrajectory(line.tool, line.frame, points).ok());
  Weld weld;
  weld.T_B_H = line.frame.T_B_F;
  while (statusOf(cell.robot()).moving) {
    EXPECT_TRUE(cell.sleepFor(kCycleNs).ok());
    const std::vector<JointSample> more = drainSamples(cell.robot());
    weld.samples.insert(weld.samples.end(), more.begin(), more.end());
    during((weld.T_B_H.inverse() * cell.actualToolPose(line.tool.T_N_T)).position().x());
  }
  EXPECT_EQ(statusOf(cell.robot()).last_stop, StopReason::kCompleted);
  const std::span<const WeldSample> record = cell.weldRecord();
  weld.record.assign(record.begin(), record.end());
  return weld;
}

double xInH(const Weld& w, const WeldSample& s) {
  return w.T_B_H.inverse().transformPoint(s.focal_point_mm).x();
}

TEST(LaserPath, TheEquipmentOfThePathPointsSwitchesTheLaser) {
  auto cell = makeCell();
  const Weld w = weldLine(*cell, [](double) {});
  ASSERT_GT(w.record.size(), 100U);
  // On from the point at 50 mm to the point at 150 mm (the actual focal point lags the setpoint
  // by the tracking error, below 0.3 mm), every cycle in between.
  EXPECT_NEAR(xInH(w, w.record.front()), 50.0, 0.5);
  EXPECT_NEAR(xInH(w, w.record.back()), 150.0, 0.5);
  for (std::size_t i = 1; i < w.record.size(); ++i) {
    EXPECT_EQ(w.record[i].t_ns - w.record[i - 1].t_ns, kCycleNs);
  }
  for (const WeldSample& s : w.record) {
    const double x = xInH(w, s);
    if (x < 99.5) {
      EXPECT_EQ(s.power_w, 1000.0) << x;
    } else if (x > 100.5) {
      EXPECT_EQ(s.power_w, 2000.0) << x;
    }
    EXPECT_EQ(s.station, 1);
    // The beam travels along −z of the tool: into the workpiece, against the product's normal.
    EXPECT_NEAR(s.beam_direction.dot(w.T_B_H.transformVector(Eigen::Vector3d::UnitZ())), -1.0, 1e-9);
  }
  EXPECT_FALSE(laserStatus(*cell).firing);
  EXPECT_FALSE(laserStatus(*cell).last_error.has_value());
}

TEST(LaserPath, TheRecordFollowsTheActualModelNotTheNominalOne) {
  EmulatedCellConfig config;
  config.actual_model = ActualModelKind::kEncoderOffsets;
  config.actual_model_seed = 7;
  auto actual = makeCell(config);
  auto nominal = makeCell();
  const Weld a = weldLine(*actual, [](double) {});
  const Weld n = weldLine(*nominal, [](double) {});
  ASSERT_EQ(a.record.size(), n.record.size());
  const RobotGeometry& g = RobotSpec::rx90().geometry;
  const Pose T_N_L = referenceLaserTool();
  double largest = 0.0;
  for (std::size_t i = 0; i < a.record.size(); ++i) {
    ASSERT_EQ(a.record[i].t_ns, n.record[i].t_ns);
    // The controller does not know the actual model: both cells move their joints alike.
    const auto sample = std::find_if(a.samples.begin(), a.samples.end(),
                                     [&](const JointSample& s) { return s.t_ns == a.record[i].t_ns; });
    ASSERT_NE(sample, a.samples.end());
    const Eigen::Vector3d p_actual = (actual->actualModel().dgm(sample->q_measured_rad) * T_N_L).position();
    const Eigen::Vector3d p_nominal = (dgm(g, sample->q_measured_rad) * T_N_L).position();
    EXPECT_LT((a.record[i].focal_point_mm - p_actual).norm(), 0.01);  // the encoders' noise
    EXPECT_LT((n.record[i].focal_point_mm - p_nominal).norm(), 0.01);
    // The difference of the two records is the model error at the focal point.
    const double model_error = (p_actual - p_nominal).norm();
    EXPECT_NEAR((a.record[i].focal_point_mm - n.record[i].focal_point_mm).norm(), model_error, 0.01);
    largest = std::max(largest, model_error);
  }
  EXPECT_GT(largest, 0.2);  // 0.06° encoder offsets: tenths of a millimetre at the focal point
}

TEST(LaserPath, AnInterlockStopsTheWeldAtOnceAndItStaysOffUntilThePathSwitchesAgain) {
  auto cell = makeCell();
  bool opened = false;
  Nanoseconds opened_at = 0;
  const Weld w = weldLine(*cell, [&](double x) {
    if (!opened && x > 80.0) {
      cell->setDoorClosed(false);
      opened = true;
      opened_at = cell->now();
      EXPECT_FALSE(laserStatus(*cell).firing);
      EXPECT_TRUE(statusOf(cell->robot()).moving);  // the robot carries on
      cell->setDoorClosed(true);                    // closed again at once: still no light on this path
    }
  });
  ASSERT_TRUE(opened);
  ASSERT_FALSE(w.record.empty());
  EXPECT_EQ(w.record.back().t_ns, opened_at);
  EXPECT_NEAR(xInH(w, w.record.back()), 80.0, 0.5);
  const LaserStatus s = laserStatus(*cell);
  ASSERT_TRUE(s.last_error.has_value());
  EXPECT_NE(s.last_error->message().find("door"), std::string_view::npos);
}

TEST(LaserPath, FireOffStopsAPathWeldAtOnceAndItStaysOffUntilThePathSwitchesAgain) {
  auto cell = makeCell();
  bool switched_off = false;
  Nanoseconds off_at = 0;
  const Weld w = weldLine(*cell, [&](double x) {
    if (!switched_off && x > 80.0) {
      ASSERT_TRUE(laserStatus(*cell).firing);
      ASSERT_TRUE(cell->laser().fire(false).ok());
      switched_off = true;
      off_at = cell->now();
      EXPECT_FALSE(laserStatus(*cell).firing);
      EXPECT_TRUE(statusOf(cell->robot()).moving);  // the robot carries on, without light
    }
  });
  ASSERT_TRUE(switched_off);
  ASSERT_FALSE(w.record.empty());
  EXPECT_EQ(w.record.back().t_ns, off_at);  // nothing after, though the point at 100 mm asks for 2000 W
  const LaserStatus s = laserStatus(*cell);
  ASSERT_TRUE(s.last_error.has_value());
  EXPECT_NE(s.last_error->message().find("switched off"), std::string_view::npos);
}

TEST(LaserPath, APathThatAsksForLightBehindAnOpenDoorGetsNone) {
  auto cell = makeCell();
  cell->setDoorClosed(false);
  const Weld w = weldLine(*cell, [](double) {});
  EXPECT_TRUE(w.record.empty());
  const LaserStatus s = laserStatus(*cell);
  ASSERT_TRUE(s.last_error.has_value());
  EXPECT_EQ(s.last_error->kind(), ErrorKind::kRefused);
  EXPECT_NE(s.last_error->message().find("door"), std::string_view::npos);
}

}  // namespace
}  // namespace rlw::test

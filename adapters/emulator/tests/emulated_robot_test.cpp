// emulated_robot_test.cpp — the emulated robot's motion: power and its refusals, disabling power
// and the emergency stop while moving, joint moves and their limits, here() (eq. 3.33), calls
// that fail change nothing, and no allocation in the controller cycle.
#include "rlw/emulator/emulated_robot.hpp"

#include <array>
#include <string>
#include <utility>

#include <gtest/gtest.h>

#include "allocation_counter.hpp"
#include "cell_test_support.hpp"
#include "rlw/experiments/motion_experiment.hpp"
#include "rlw/kinematics/dgm.hpp"

namespace rlw::test {
namespace {

const Tool kLaser{"laser", referenceLaserTool()};
const Frame kFrame{"H", Pose::translation(700.0, -350.0, -400.0)};

// Starts a long joint move and lets it run for `run_ns`.
void startLongMove(EmulatedCell& cell, Nanoseconds run_ns) {
  ASSERT_TRUE(cell.robot().enablePower().ok());
  JointMotion slow;
  slow.velocity_scale = 0.2;
  ASSERT_TRUE(cell.robot().moveJ(nearbyTarget(), slow).ok());
  ASSERT_TRUE(cell.sleepFor(run_ns).ok());
  ASSERT_TRUE(statusOf(cell.robot()).moving);
}

// How far the desired joints travel from now until the robot rests.
double travelToRest(EmulatedCell& cell) {
  const JointVector from = drainSamples(cell.robot()).back().q_desired_rad;
  std::vector<JointSample> samples;
  waitForRest(cell, &samples);
  return (samples.back().q_desired_rad - from).norm();
}

TEST(Power, MotionIsRefusedWithoutPowerAndTheRefusalChangesNothing) {
  auto cell = makeCell();
  const RobotStatus before = statusOf(cell->robot());
  const PathPoint point{Pose::translation(10.0, 0.0, 0.0), MotionDescriptor{}, Equipment{}};
  const Status refusals[] = {
      cell->robot().moveJ(nearbyTarget(), JointMotion{}),
      cell->robot().moveJ(Pose::identity(), kLaser, kFrame, JointMotion{}),
      cell->robot().moveL(Pose::identity(), kLaser, kFrame, MotionDescriptor{}),
      cell->robot().startTrajectory(kLaser, kFrame, std::span<const PathPoint>(&point, 1)),
  };
  for (const Status& s : refusals) {
    ASSERT_FALSE(s.ok());
    EXPECT_EQ(s.error().kind(), ErrorKind::kRefused);
    EXPECT_NE(s.error().message().find("power is off"), std::string_view::npos) << s.error().message();
  }
  const RobotStatus after = statusOf(cell->robot());
  EXPECT_FALSE(after.moving);
  EXPECT_EQ(after.last_stop, before.last_stop);
  EXPECT_EQ(after.buffer_room, before.buffer_room);
  ASSERT_TRUE(cell->sleepFor(100'000'000).ok());
  for (const JointSample& s : drainSamples(cell->robot())) {
    EXPECT_EQ(s.q_desired_rad, EmulatedCellConfig::defaults().q_initial_rad);
  }
}

TEST(Power, AJointMoveArrivesAndTheArmSettlesOnIt) {
  auto cell = makeCell();
  ASSERT_TRUE(cell->robot().enablePower().ok());
  EXPECT_TRUE(statusOf(cell->robot()).powered);
  ASSERT_TRUE(cell->robot().moveJ(nearbyTarget(), JointMotion{}).ok());
  EXPECT_TRUE(statusOf(cell->robot()).moving);
  const Status busy = cell->robot().moveJ(nearbyTarget(), JointMotion{});
  ASSERT_FALSE(busy.ok());
  EXPECT_EQ(busy.error().kind(), ErrorKind::kRefused);
  waitForRest(*cell);
  EXPECT_EQ(statusOf(cell->robot()).last_stop, StopReason::kCompleted);
  ASSERT_TRUE(cell->sleepFor(200'000'000).ok());
  const std::vector<JointSample> samples = drainSamples(cell->robot());
  EXPECT_EQ(samples.back().q_desired_rad, nearbyTarget());
  EXPECT_LE((samples.back().q_measured_rad - nearbyTarget()).cwiseAbs().maxCoeff(), 2e-6);
  EXPECT_LE(samples.back().qd_measured_rad_s.cwiseAbs().maxCoeff(), 2e-6 / 0.004);
}

TEST(Power, AJointTargetOutOfRangeIsRefusedWithJointLimit) {
  auto cell = makeCell();
  ASSERT_TRUE(cell->robot().enablePower().ok());
  JointVector target = nearbyTarget();
  target[2] = degToRad(150.0);  // joint 3 reaches ±142.5°
  const Status s = cell->robot().moveJ(target, JointMotion{});
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().kind(), ErrorKind::kJointLimit);
  EXPECT_FALSE(statusOf(cell->robot()).moving);
}

TEST(Power, DisablingPowerWhileMovingStopsOnTheEmergencyRampThenPowerDrops) {
  // Two identical cells, one stopped by stop(), one by disablePower(): the emergency ramp is the
  // steeper one (MotionControllerConfig::emergency_deceleration_scale).
  auto stopped = makeCell();
  auto unpowered = makeCell();
  startLongMove(*stopped, 400'000'000);
  startLongMove(*unpowered, 400'000'000);
  ASSERT_TRUE(stopped->robot().stop().ok());
  ASSERT_TRUE(unpowered->robot().disablePower().ok());
  const RobotStatus stopping = statusOf(unpowered->robot());
  EXPECT_TRUE(stopping.powered);  // until the arm rests
  EXPECT_TRUE(stopping.moving);
  const Status refused = unpowered->robot().enablePower();
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.error().kind(), ErrorKind::kRefused);
  const double normal_stop = travelToRest(*stopped);
  const double emergency_stop = travelToRest(*unpowered);
  EXPECT_LT(emergency_stop, 0.5 * normal_stop);
  EXPECT_EQ(statusOf(stopped->robot()).last_stop, StopReason::kStopRequested);
  EXPECT_TRUE(statusOf(stopped->robot()).powered);
  ASSERT_TRUE(unpowered->sleepFor(1'000'000'000).ok());
  const RobotStatus s = statusOf(unpowered->robot());
  EXPECT_EQ(s.last_stop, StopReason::kPowerLost);
  EXPECT_FALSE(s.powered);
  EXPECT_FALSE(s.moving);
  // Without power the brakes hold the arm where it settled.
  const std::vector<JointSample> held = drainSamples(unpowered->robot());
  EXPECT_LE((held.back().q_measured_rad - held.back().q_desired_rad).cwiseAbs().maxCoeff(), 2e-6);
  const Status move = unpowered->robot().moveJ(nearbyTarget(), JointMotion{});
  ASSERT_FALSE(move.ok());
  EXPECT_EQ(move.error().kind(), ErrorKind::kRefused);
  // Power comes back, and the robot finishes the move.
  ASSERT_TRUE(unpowered->robot().enablePower().ok());
  ASSERT_TRUE(unpowered->robot().moveJ(nearbyTarget(), JointMotion{}).ok());
  waitForRest(*unpowered);
  EXPECT_EQ(statusOf(unpowered->robot()).last_stop, StopReason::kCompleted);
}

TEST(Power, DisablingPowerAtRestDropsItAtOnce) {
  auto cell = makeCell();
  ASSERT_TRUE(cell->robot().enablePower().ok());
  ASSERT_TRUE(cell->robot().disablePower().ok());
  EXPECT_FALSE(statusOf(cell->robot()).powered);
  EXPECT_TRUE(cell->robot().disablePower().ok());  // twice is fine
}

TEST(EmergencyStop, StopsOnTheEmergencyRampDropsPowerAndRefusesPowerUntilReleased) {
  auto stopped = makeCell();
  auto cell = makeCell();
  startLongMove(*stopped, 400'000'000);
  startLongMove(*cell, 400'000'000);
  ASSERT_TRUE(stopped->robot().stop().ok());
  cell->pressEmergencyStop();
  RobotStatus s = statusOf(cell->robot());
  EXPECT_TRUE(s.emergency_stop);
  EXPECT_TRUE(s.moving);
  ASSERT_TRUE(cell->robot().stop().ok());  // a stop() now neither softens the ramp nor renames it
  EXPECT_LT(travelToRest(*cell), 0.5 * travelToRest(*stopped));
  ASSERT_TRUE(cell->sleepFor(1'000'000'000).ok());
  s = statusOf(cell->robot());
  EXPECT_EQ(s.last_stop, StopReason::kEmergencyStop);
  EXPECT_FALSE(s.powered);
  EXPECT_TRUE(s.emergency_stop);
  const Status power = cell->robot().enablePower();
  ASSERT_FALSE(power.ok());
  EXPECT_EQ(power.error().kind(), ErrorKind::kRefused);
  EXPECT_NE(power.error().message().find("emergency stop"), std::string_view::npos);
  const Status move = cell->robot().moveJ(nearbyTarget(), JointMotion{});
  ASSERT_FALSE(move.ok());
  EXPECT_NE(move.error().message().find("emergency stop"), std::string_view::npos);
  cell->releaseEmergencyStop();
  EXPECT_FALSE(statusOf(cell->robot()).emergency_stop);
  EXPECT_FALSE(statusOf(cell->robot()).powered);  // power stays off until enabled
  ASSERT_TRUE(cell->robot().enablePower().ok());
  ASSERT_TRUE(cell->robot().moveJ(nearbyTarget(), JointMotion{}).ok());
}

TEST(EmergencyStop, AtRestPowerDropsAtOnce) {
  auto cell = makeCell();
  ASSERT_TRUE(cell->robot().enablePower().ok());
  cell->pressEmergencyStop();
  const RobotStatus s = statusOf(cell->robot());
  EXPECT_FALSE(s.powered);
  EXPECT_TRUE(s.emergency_stop);
  EXPECT_EQ(s.last_stop, StopReason::kNone);  // no motion was stopped
}

TEST(Here, TheMeasuredJointsAndTheToolPoseOfEquation333) {
  auto cell = makeCell();
  ASSERT_TRUE(cell->robot().enablePower().ok());
  ASSERT_TRUE(cell->robot().moveJ(nearbyTarget(), JointMotion{}).ok());
  ASSERT_TRUE(cell->sleepFor(200'000'000).ok());
  const Result<JointVector> q = cell->robot().here();
  ASSERT_TRUE(q.ok());
  EXPECT_EQ(*q, drainSamples(cell->robot()).back().q_measured_rad);
  const Result<Pose> T_F_T = cell->robot().here(kLaser, kFrame);
  ASSERT_TRUE(T_F_T.ok());
  // T_B_F · T_F_T = T_B_N · T_N_T (eq. 3.31).
  EXPECT_TRUE(
      (kFrame.T_B_F * *T_F_T).isApprox(dgm(RobotSpec::rx90().geometry, *q) * kLaser.T_N_T, 1e-9, 1e-12));
}

TEST(Robot, CallsThatFailChangeNothing) {
  // The same run twice, once with refused calls sprinkled in: the streams are bit-identical.
  const auto run = [](bool with_refusals) {
    auto cell = makeCell();
    EXPECT_TRUE(cell->robot().enablePower().ok());
    const PathPoint none{};
    JointVector out_of_range = nearbyTarget();
    out_of_range[0] = degToRad(170.0);
    JointMotion bad;
    bad.velocity_scale = 2.0;
    TriggerSchedule bad_schedule;
    bad_schedule.rate_hz = -1.0;
    if (with_refusals) {
      EXPECT_FALSE(cell->robot().moveJ(out_of_range, JointMotion{}).ok());
      EXPECT_FALSE(cell->robot().moveJ(nearbyTarget(), bad).ok());
      EXPECT_FALSE(cell->robot().startTrajectory(kLaser, kFrame, std::span<const PathPoint>()).ok());
      EXPECT_FALSE(cell->robot().appendTrajectory(std::span<const PathPoint>(&none, 1)).ok());
      EXPECT_FALSE(cell->robot().setTriggerSchedule(bad_schedule).ok());
    }
    EXPECT_TRUE(cell->robot().moveJ(nearbyTarget(), JointMotion{}).ok());
    EXPECT_TRUE(cell->sleepFor(100'000'000).ok());
    if (with_refusals) {
      EXPECT_FALSE(cell->robot().moveJ(nearbyTarget(), JointMotion{}).ok());  // busy
    }
    waitForRest(*cell);
    return drainSamples(cell->robot());
  };
  expectSameStreams(run(false), run(true));
}

TEST(Robot, ATriggerRateOutsideItsRangeIsRefusedAndTheControllerRunsOn) {
  // Found by the protocol's fuzzer: a rate of 1e-114 Hz (positive and finite) made the period in
  // ns overflow and the controller's trigger loop never end. Refused now, with the range; the
  // schedule and the cycle as they were.
  auto cell = makeCell();
  for (const auto& [rate_hz, phase_ns] : {std::pair{1.2e-114, Nanoseconds{0}}, std::pair{0.009, Nanoseconds{0}},
                                          std::pair{10001.0, Nanoseconds{0}}, std::pair{200.0, Nanoseconds{-1}},
                                          std::pair{200.0, kMaxTriggerPhaseNs + 1}}) {
    TriggerSchedule schedule;
    schedule.enabled = true;
    schedule.rate_hz = rate_hz;
    schedule.phase_ns = phase_ns;
    const Status refused = cell->robot().setTriggerSchedule(schedule);
    ASSERT_FALSE(refused.ok()) << rate_hz << " Hz, " << phase_ns << " ns";
    EXPECT_EQ(refused.error().kind(), ErrorKind::kInvalidArgument);
    EXPECT_NE(std::string(refused.error().message()).find("out of range; allowed"), std::string::npos)
        << refused.error().message();
  }
  ASSERT_TRUE(cell->sleepFor(100'000'000).ok());
  std::array<TriggerEvent, 8> events;
  const Result<std::size_t> none = cell->robot().drainTriggerEvents(events);
  ASSERT_TRUE(none.ok());
  EXPECT_EQ(*none, 0U);
  // The range's ends are schedules.
  TriggerSchedule slowest;
  slowest.enabled = true;
  slowest.rate_hz = kMinTriggerRateHz;
  EXPECT_TRUE(cell->robot().setTriggerSchedule(slowest).ok());
  ASSERT_TRUE(cell->sleepFor(100'000'000).ok());
  const Result<std::size_t> first = cell->robot().drainTriggerEvents(events);
  ASSERT_TRUE(first.ok());
  EXPECT_EQ(*first, 1U);  // the first at once, the next 100 s later
}

TEST(Robot, TheControllerCycleDoesNotAllocateAlongATrajectory) {
  auto cell = makeCell();
  const MotionExperiment corner = MotionExperiment::make(MotionExperimentKind::kCorner);
  ASSERT_TRUE(cell->robot().enablePower().ok());
  ASSERT_TRUE(cell->robot().moveJ(corner.locations.front().T_F_T, corner.tool, corner.frame, JointMotion{}).ok());
  waitForRest(*cell);
  const std::span<const PathPoint> points(corner.locations.data() + 1, corner.locations.size() - 1);
  ASSERT_TRUE(cell->robot().startTrajectory(corner.tool, corner.frame, points).ok());
  std::array<JointSample, 8> samples;
  const AllocationCounter allocations;
  for (int i = 0; i < 500; ++i) {  // 2 s: accelerating, the corner, the rotation limit
    ASSERT_TRUE(cell->sleepFor(kCycleNs).ok());
    ASSERT_TRUE(cell->robot().drainJointSamples(samples).ok());
  }
  EXPECT_EQ(allocations.count(), 0U);
  EXPECT_TRUE(statusOf(cell->robot()).moving);
}

TEST(Robot, TheControllerCycleDoesNotAllocateInAJointMove) {
  auto cell = makeCell();
  ASSERT_TRUE(cell->robot().enablePower().ok());
  ASSERT_TRUE(cell->robot().moveJ(nearbyTarget(), JointMotion{}).ok());
  std::array<JointSample, 8> samples;
  const AllocationCounter allocations;
  for (int i = 0; i < 100; ++i) {
    ASSERT_TRUE(cell->sleepFor(kCycleNs).ok());
    ASSERT_TRUE(cell->robot().drainJointSamples(samples).ok());
  }
  EXPECT_EQ(allocations.count(), 0U);
  EXPECT_TRUE(statusOf(cell->robot()).moving);
}

}  // namespace
}  // namespace rlw::test

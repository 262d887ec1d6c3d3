// cell_test_support.hpp — helpers of the emulated cell's tests: making a cell, draining its
// streams, waiting for the robot to rest, comparing streams bit for bit, putting the sensor over
// the seam.
#pragma once

#include <memory>
#include <vector>

#include <gtest/gtest.h>

#include "rlw/emulator/emulated_cell.hpp"
#include "rlw/job/reference_tools.hpp"
#include "rlw/seam/standard_seam.hpp"
#include "test_cycle.hpp"

namespace rlw::test {

inline std::unique_ptr<EmulatedCell> makeCell(
    const EmulatedCellConfig& config = EmulatedCellConfig::defaults(), WallClock& wall = steadyWallClock()) {
  Result<std::unique_ptr<EmulatedCell>> cell = EmulatedCell::create(config, wall);
  EXPECT_TRUE(cell.ok()) << (cell.ok() ? "" : cell.error().describe());
  return cell.ok() ? std::move(*cell) : nullptr;
}

/// Every joint sample the robot holds, oldest first.
inline std::vector<JointSample> drainSamples(IRobot& robot) {
  std::vector<JointSample> all;
  std::vector<JointSample> batch(100);
  for (;;) {
    const Result<std::size_t> n = robot.drainJointSamples(batch);
    EXPECT_TRUE(n.ok());
    if (!n.ok() || *n == 0) return all;
    all.insert(all.end(), batch.begin(), batch.begin() + static_cast<std::ptrdiff_t>(*n));
  }
}

inline std::vector<TriggerEvent> drainTriggers(IRobot& robot) {
  std::vector<TriggerEvent> all;
  std::vector<TriggerEvent> batch(100);
  for (;;) {
    const Result<std::size_t> n = robot.drainTriggerEvents(batch);
    EXPECT_TRUE(n.ok());
    if (!n.ok() || *n == 0) return all;
    all.insert(all.end(), batch.begin(), batch.begin() + static_cast<std::ptrdiff_t>(*n));
  }
}

/// Every result the sensor holds, oldest first.
inline std::vector<SensorResult> drainResults(ISensor& sensor) {
  std::vector<SensorResult> all;
  std::vector<SensorResult> batch(100);
  for (;;) {
    const Result<std::size_t> n = sensor.drainResults(batch);
    EXPECT_TRUE(n.ok());
    if (!n.ok() || *n == 0) return all;
    for (std::size_t i = 0; i < *n; ++i) all.push_back(std::move(batch[i]));
  }
}

inline RobotStatus statusOf(IRobot& robot) {
  const Result<RobotStatus> s = robot.status();
  EXPECT_TRUE(s.ok());
  return s.ok() ? *s : RobotStatus{};
}

/// Sleeps cycle by cycle until the robot is at rest (at most `limit_ns`); appends the samples to
/// `samples` when given. Returns the controller time at which it rested.
inline Nanoseconds waitForRest(EmulatedCell& cell, std::vector<JointSample>* samples = nullptr,
                               Nanoseconds limit_ns = 60'000'000'000) {
  const Nanoseconds start = cell.now();
  while (statusOf(cell.robot()).moving && cell.now() - start < limit_ns) {
    EXPECT_TRUE(cell.sleepFor(kCycleNs).ok());
    if (samples != nullptr) {
      const std::vector<JointSample> more = drainSamples(cell.robot());
      samples->insert(samples->end(), more.begin(), more.end());
    }
  }
  EXPECT_FALSE(statusOf(cell.robot()).moving) << "still moving after " << nsToSeconds(limit_ns) << " s";
  return cell.now();
}

inline bool sameSamples(const JointSample& a, const JointSample& b) {
  return a.t_ns == b.t_ns && a.cycle == b.cycle && a.q_desired_rad == b.q_desired_rad &&
         a.qd_desired_rad_s == b.qd_desired_rad_s && a.q_measured_rad == b.q_measured_rad &&
         a.qd_measured_rad_s == b.qd_measured_rad_s;
}

/// Bit-for-bit equality of two streams.
inline void expectSameStreams(const std::vector<JointSample>& a, const std::vector<JointSample>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_TRUE(sameSamples(a[i], b[i])) << "samples differ at cycle " << a[i].cycle;
  }
}

/// The sensor tool of the default cell, and the frame H of the default line seam (x_H along it).
inline Tool sensorTool() { return {"sensor", referenceSensorTool()}; }
inline Frame seamFrame() { return {"H", kDefaultStandardSeamT_B_H}; }

/// Powers the arm and moves the sensor frame S onto the line seam, `x_mm` along it, aligned with
/// it (x_S along the seam, z_S along the normal), then waits until the arm has settled.
inline void moveSensorOverSeam(EmulatedCell& cell, double x_mm = 100.0, double y_mm = 0.0) {
  ASSERT_TRUE(cell.robot().enablePower().ok());
  ASSERT_TRUE(
      cell.robot().moveJ(Pose::translation(x_mm, y_mm, 0.0), sensorTool(), seamFrame(), JointMotion{}).ok());
  waitForRest(cell);
  ASSERT_TRUE(cell.sleepFor(500'000'000).ok());  // the servo and the elastic links settle
}

/// A joint target a few tens of degrees from the default start, well inside the limits.
inline JointVector nearbyTarget() {
  return EmulatedCellConfig::defaults().q_initial_rad +
         jointsFromDegrees((JointVector() << 20.0, -15.0, 10.0, 25.0, -20.0, 30.0).finished());
}

}  // namespace rlw::test

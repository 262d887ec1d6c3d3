// determinism_test.cpp — the emulated cell's promise (docs/conventions.md, "Time"): the same calls at the same
// simulated times with the same seed give the same numbers, bit for bit, at every time_scale.
#include <gtest/gtest.h>

#include "cell_test_support.hpp"
#include "fake_wall_clock.hpp"
#include "rlw/experiments/motion_experiment.hpp"

namespace rlw::test {
namespace {

std::vector<JointSample> lineRun(const EmulatedCellConfig& config) {
  auto cell = makeCell(config);
  Result<MotionRun> run =
      runMotionExperiment(cell->robot(), *cell, MotionExperiment::make(MotionExperimentKind::kLine));
  EXPECT_TRUE(run.ok()) << (run.ok() ? "" : run.error().describe());
  return run.ok() ? run->samples : std::vector<JointSample>{};
}

TEST(Determinism, TwoIdenticalRunsGiveBitIdenticalJointStreams) {
  const std::vector<JointSample> a = lineRun(EmulatedCellConfig::defaults());
  const std::vector<JointSample> b = lineRun(EmulatedCellConfig::defaults());
  ASSERT_GT(a.size(), 1000U);
  expectSameStreams(a, b);
}

TEST(Determinism, AnotherSeedChangesTheEncoderNoiseOnly) {
  EmulatedCellConfig other;
  other.seed = 2;
  const std::vector<JointSample> a = lineRun(EmulatedCellConfig::defaults());
  const std::vector<JointSample> b = lineRun(other);
  ASSERT_EQ(a.size(), b.size());
  std::size_t differ = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].q_desired_rad, b[i].q_desired_rad);
    EXPECT_LE((a[i].q_measured_rad - b[i].q_measured_rad).cwiseAbs().maxCoeff(), 4e-6);
    if (a[i].q_measured_rad != b[i].q_measured_rad) ++differ;
  }
  EXPECT_GT(differ, a.size() / 2);
}

// A fixed script of calls, each at a given simulated time; `at(t)` brings the cell to t.
template <typename At>
std::vector<JointSample> script(EmulatedCell& cell, At&& at) {
  at(8'000'000);
  EXPECT_TRUE(cell.robot().enablePower().ok());
  at(44'000'000);
  EXPECT_TRUE(cell.robot().moveJ(nearbyTarget(), JointMotion{}).ok());
  at(196'000'000);
  EXPECT_TRUE(cell.robot().stop().ok());
  at(400'000'000);
  cell.pressEmergencyStop();
  EXPECT_TRUE(cell.sleepUntil(1'000'000'000).ok());
  return drainSamples(cell.robot());
}

TEST(Determinism, TimeScaleZeroAndPositiveScalesGiveTheSameNumbers) {
  auto lockstep = makeCell();
  const std::vector<JointSample> reference =
      script(*lockstep, [&](Nanoseconds t) { ASSERT_TRUE(lockstep->sleepUntil(t).ok()); });
  for (const double scale : {1.0, 2.5}) {
    // The wall clock moves only when the script says: the calls land on known simulated times.
    FakeWallClock wall;
    EmulatedCellConfig config;
    config.time_scale = scale;
    auto paced = makeCell(config, wall);
    const Nanoseconds wall_start = wall.now();
    const std::vector<JointSample> samples = script(*paced, [&](Nanoseconds t) {
      // Half a cycle past t in simulated time, so that the catch-up lands exactly on t.
      const auto due_wall = static_cast<Nanoseconds>(static_cast<double>(t + 2'000'000) / scale);
      wall.advance(wall_start + due_wall - wall.now());
    });
    ASSERT_FALSE(wall.sleeps().empty());  // the last sleepUntil was paced against the wall clock
    expectSameStreams(reference, samples);
  }
}

TEST(Determinism, ARealTimeRunMatchesItsLockstepReplay) {
  // A tiny run at time_scale 1 on the real wall clock: when its calls take effect depends on the
  // host, so the replay at time_scale 0 makes them at the simulated time they took effect. No
  // wall-clock duration is asserted.
  EmulatedCellConfig config;
  config.time_scale = 1.0;
  auto real_time = makeCell(config);
  ASSERT_TRUE(real_time->robot().enablePower().ok());
  ASSERT_TRUE(real_time->robot().moveJ(nearbyTarget(), JointMotion{}).ok());
  constexpr Nanoseconds kEnd = 120'000'000;
  ASSERT_TRUE(real_time->sleepUntil(kEnd).ok());
  std::vector<JointSample> samples = drainSamples(real_time->robot());
  std::erase_if(samples, [](const JointSample& s) { return s.t_ns > kEnd; });
  // The move took effect in the cycle before the first sample that left the start.
  const JointVector q0 = EmulatedCellConfig::defaults().q_initial_rad;
  const auto first_moving = std::find_if(samples.begin(), samples.end(),
                                         [&](const JointSample& s) { return s.q_desired_rad != q0; });
  ASSERT_NE(first_moving, samples.end());
  const Nanoseconds t_move = first_moving->t_ns - kCycleNs;

  auto lockstep = makeCell();
  ASSERT_TRUE(lockstep->sleepUntil(t_move).ok());
  ASSERT_TRUE(lockstep->robot().enablePower().ok());
  ASSERT_TRUE(lockstep->robot().moveJ(nearbyTarget(), JointMotion{}).ok());
  ASSERT_TRUE(lockstep->sleepUntil(kEnd).ok());
  expectSameStreams(samples, drainSamples(lockstep->robot()));
}

}  // namespace
}  // namespace rlw::test

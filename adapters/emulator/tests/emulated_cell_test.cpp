// emulated_cell_test.cpp — the emulated cell without motion: configuration, controller time,
// catching up with the wall clock, the joint-sample stream (continuity, capacity, drop counting,
// no allocation), trigger timing, info and status.
#include "rlw/emulator/emulated_cell.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "allocation_counter.hpp"
#include "cell_test_support.hpp"
#include "fake_wall_clock.hpp"

namespace rlw::test {
namespace {

TEST(EmulatedCellConfig, DefaultsValidateAndBadValuesAreNamed) {
  EXPECT_TRUE(EmulatedCellConfig::defaults().validate().ok());
  EXPECT_EQ(EmulatedCellConfig::defaults().actual_model, ActualModelKind::kNominal);
  EXPECT_TRUE(EmulatedCellConfig::defaults().T_N_L.isApprox(referenceLaserTool()));
  const auto refused = [](const EmulatedCellConfig& c, std::string_view word) {
    const Status s = c.validate();
    ASSERT_FALSE(s.ok()) << word;
    EXPECT_EQ(s.error().kind(), ErrorKind::kInvalidArgument);
    EXPECT_NE(s.error().message().find(word), std::string_view::npos) << s.error().message();
    EXPECT_FALSE(EmulatedCell::create(c).ok());
  };
  EmulatedCellConfig c;
  c.time_scale = -1.0;
  refused(c, "time_scale");
  c = {};
  c.sample_capacity = 0;
  refused(c, "capacities");
  c = {};
  c.encoder_resolution_rad = 0.0;
  refused(c, "encoder");
  c = {};
  c.q_initial_rad[1] = degToRad(170.0);
  refused(c, "initial joints");
  c = {};
  c.joint_controller.damping = 0.0;
  refused(c, "damping");
  c = {};
  c.motion.cycle_ns = 0;
  refused(c, "cycle");
}

TEST(EmulatedCell, StartsAtRestWithoutPowerAtTimeZero) {
  auto cell = makeCell();
  ASSERT_NE(cell, nullptr);
  const RobotStatus s = statusOf(cell->robot());
  EXPECT_EQ(s.time_ns, 0);
  EXPECT_FALSE(s.powered);
  EXPECT_FALSE(s.emergency_stop);
  EXPECT_FALSE(s.moving);
  EXPECT_FALSE(s.decelerating_to_end);
  EXPECT_GT(s.buffer_room, 0U);
  EXPECT_LE(s.buffer_room, MotionControllerConfig{}.trajectory_capacity);
  EXPECT_EQ(s.samples_dropped, 0U);
  EXPECT_EQ(s.last_stop, StopReason::kNone);
  EXPECT_FALSE(s.last_error.has_value());
  const Result<RobotInfo> info = cell->robot().info();
  ASSERT_TRUE(info.ok());
  EXPECT_EQ(info->adapter_name, "emulator");
  EXPECT_FALSE(info->adapter_version.empty());
  EXPECT_EQ(info->spec.name, "rx90");
  EXPECT_EQ(info->cycle_time_ns, kCycleNs);
  EXPECT_EQ(info->trajectory_capacity, MotionControllerConfig{}.trajectory_capacity);
  const Result<JointVector> q = cell->robot().here();
  ASSERT_TRUE(q.ok());
  EXPECT_LE((*q - EmulatedCellConfig::defaults().q_initial_rad).cwiseAbs().maxCoeff(), 2e-6);
}

TEST(EmulatedCell, AtScaleZeroOnlySleepingAdvancesTime) {
  auto cell = makeCell();
  for (int i = 0; i < 10; ++i) {
    (void)cell->robot().status();
    (void)cell->robot().here();
  }
  EXPECT_EQ(cell->now(), 0);
  ASSERT_TRUE(cell->sleepUntil(10'000'000).ok());  // the first cycle boundary at or after 10 ms
  EXPECT_EQ(cell->now(), 12'000'000);
  ASSERT_TRUE(cell->sleepUntil(4'000'000).ok());  // in the past: at once
  EXPECT_EQ(cell->now(), 12'000'000);
  ASSERT_TRUE(cell->sleepFor(8'000'000).ok());
  EXPECT_EQ(cell->now(), 20'000'000);
  const Status far = cell->sleepUntil(cell->now() + 3'601'000'000'000);
  ASSERT_FALSE(far.ok());
  EXPECT_EQ(far.error().kind(), ErrorKind::kInvalidArgument);
  EXPECT_EQ(cell->now(), 20'000'000);
}

TEST(EmulatedCell, AtAPositiveScaleEveryCallCatchesUpWithTheWallClock) {
  FakeWallClock wall;
  EmulatedCellConfig config;
  config.time_scale = 2.0;
  auto cell = makeCell(config, wall);
  wall.advance(10'900'000);  // 21.8 ms of simulated time: five whole cycles
  EXPECT_EQ(statusOf(cell->robot()).time_ns, 20'000'000);
  wall.advance(2'000'000);  // 25.8 ms
  EXPECT_EQ(drainSamples(cell->robot()).back().t_ns, 24'000'000);
  wall.advance(2'000'000);
  cell->setDoorClosed(true);  // test hooks catch up too
  EXPECT_EQ(statusOf(cell->robot()).time_ns, 28'000'000);
  // sleepUntil paces every cycle against the wall clock: cycle k ends at wall time k·T/2.
  const Nanoseconds wall_start = 1'000'000'000;  // FakeWallClock's origin
  ASSERT_TRUE(cell->sleepUntil(40'000'000).ok());
  EXPECT_EQ(cell->now(), 40'000'000);
  ASSERT_EQ(wall.sleeps().size(), 3U);
  EXPECT_EQ(wall.sleeps()[0], wall_start + 16'000'000);
  EXPECT_EQ(wall.sleeps()[2], wall_start + 20'000'000);
}

TEST(JointStream, ASampleEveryCycleAtRestConsecutiveAndOnTime) {
  auto cell = makeCell();
  ASSERT_TRUE(cell->sleepUntil(100'000'000).ok());
  const std::vector<JointSample> samples = drainSamples(cell->robot());
  ASSERT_EQ(samples.size(), 26U);  // cycles 0 … 25
  const JointVector q0 = EmulatedCellConfig::defaults().q_initial_rad;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    EXPECT_EQ(samples[i].cycle, i);
    EXPECT_EQ(samples[i].t_ns, static_cast<Nanoseconds>(i) * kCycleNs);
    EXPECT_EQ(samples[i].q_desired_rad, q0);
    EXPECT_EQ(samples[i].qd_desired_rad_s, JointVector::Zero());
    // The encoders: within one step of the truth (quantised noise of ± one step).
    EXPECT_LE((samples[i].q_measured_rad - q0).cwiseAbs().maxCoeff(), 2e-6);
  }
  // The noise is there: not every measurement equals the truth.
  bool noisy = false;
  for (const JointSample& s : samples) noisy = noisy || s.q_measured_rad != samples[0].q_measured_rad;
  EXPECT_TRUE(noisy);
  EXPECT_TRUE(drainSamples(cell->robot()).empty());
  ASSERT_TRUE(cell->sleepFor(kCycleNs).ok());
  const std::vector<JointSample> next = drainSamples(cell->robot());
  ASSERT_EQ(next.size(), 1U);
  EXPECT_EQ(next[0].cycle, 26U);
}

TEST(JointStream, AFullStreamDropsTheOldestAndCountsThem) {
  EmulatedCellConfig config;
  config.sample_capacity = 10;
  auto cell = makeCell(config);
  ASSERT_TRUE(cell->sleepUntil(25 * kCycleNs).ok());  // 26 samples made, 10 kept
  EXPECT_EQ(statusOf(cell->robot()).samples_dropped, 16U);
  std::array<JointSample, 4> few;
  const Result<std::size_t> n = cell->robot().drainJointSamples(few);
  ASSERT_TRUE(n.ok());
  ASSERT_EQ(*n, 4U);
  EXPECT_EQ(few[0].cycle, 16U);  // the oldest kept
  EXPECT_EQ(few[3].cycle, 19U);
  const std::vector<JointSample> rest = drainSamples(cell->robot());
  ASSERT_EQ(rest.size(), 6U);
  EXPECT_EQ(rest.front().cycle, 20U);
  EXPECT_EQ(rest.back().cycle, 25U);
  // Drained in time, nothing more is lost.
  for (int i = 0; i < 30; ++i) {
    ASSERT_TRUE(cell->sleepFor(kCycleNs).ok());
    const std::vector<JointSample> one = drainSamples(cell->robot());
    ASSERT_EQ(one.size(), 1U);
    EXPECT_EQ(one[0].cycle, 26U + static_cast<std::uint64_t>(i));
  }
  EXPECT_EQ(statusOf(cell->robot()).samples_dropped, 16U);
}

TEST(JointStream, DrainingAndSteppingAtRestDoNotAllocate) {
  auto cell = makeCell();
  ASSERT_TRUE(cell->robot().enablePower().ok());
  std::array<JointSample, 16> samples;
  std::array<TriggerEvent, 16> triggers;
  TriggerSchedule schedule;
  schedule.enabled = true;
  ASSERT_TRUE(cell->robot().setTriggerSchedule(schedule).ok());
  const AllocationCounter allocations;
  for (int i = 0; i < 50; ++i) {
    ASSERT_TRUE(cell->sleepFor(kCycleNs).ok());
    ASSERT_TRUE(cell->robot().drainJointSamples(samples).ok());
    ASSERT_TRUE(cell->robot().drainTriggerEvents(triggers).ok());
    ASSERT_TRUE(cell->robot().status().ok());
  }
  EXPECT_EQ(allocations.count(), 0U);
}

TEST(Triggers, AtTheScheduledRateAndPhaseOnTheControllerClock) {
  auto cell = makeCell();
  EXPECT_TRUE(drainTriggers(cell->robot()).empty());  // disabled by default
  ASSERT_TRUE(cell->sleepUntil(8'000'000).ok());
  TriggerSchedule schedule;
  schedule.enabled = true;
  schedule.rate_hz = 200.0;
  schedule.phase_ns = 1'300'000;
  ASSERT_TRUE(cell->robot().setTriggerSchedule(schedule).ok());
  ASSERT_TRUE(cell->sleepUntil(60'000'000).ok());
  const std::vector<TriggerEvent> events = drainTriggers(cell->robot());
  // 9.3, 14.3, …, 59.3 ms: every one before the controller time now.
  ASSERT_EQ(events.size(), 11U);
  for (std::size_t i = 0; i < events.size(); ++i) {
    EXPECT_EQ(events[i].index, i);
    EXPECT_EQ(events[i].t_ns, 9'300'000 + static_cast<Nanoseconds>(i) * 5'000'000);
  }
  // A new schedule: the phase counts from now, the indices go on, the period need not divide
  // the cycle (300 Hz: 3.333… ms, rounded to the nanosecond without drift).
  schedule.rate_hz = 300.0;
  schedule.phase_ns = 0;
  ASSERT_TRUE(cell->robot().setTriggerSchedule(schedule).ok());
  ASSERT_TRUE(cell->sleepUntil(60'000'000 + 1'000'000'000).ok());
  const std::vector<TriggerEvent> more = drainTriggers(cell->robot());
  ASSERT_EQ(more.size(), 300U);
  EXPECT_EQ(more.front().index, 11U);
  EXPECT_EQ(more.front().t_ns, 60'000'000);
  EXPECT_EQ(more[1].t_ns, 60'000'000 + 3'333'333);
  EXPECT_EQ(more[2].t_ns, 60'000'000 + 6'666'667);
  EXPECT_EQ(more.back().t_ns, 60'000'000 + 996'666'667);
  // Disabled: no more triggers.
  schedule.enabled = false;
  ASSERT_TRUE(cell->robot().setTriggerSchedule(schedule).ok());
  ASSERT_TRUE(cell->sleepFor(100'000'000).ok());
  EXPECT_TRUE(drainTriggers(cell->robot()).empty());
}

TEST(Triggers, ABadScheduleIsRefusedAndChangesNothing) {
  auto cell = makeCell();
  TriggerSchedule good;
  good.enabled = true;
  ASSERT_TRUE(cell->robot().setTriggerSchedule(good).ok());
  for (const auto& [rate, phase] : {std::pair{0.0, Nanoseconds{0}}, std::pair{200.0, Nanoseconds{-1}},
                                    std::pair{20000.0, Nanoseconds{0}}}) {
    TriggerSchedule bad = good;
    bad.rate_hz = rate;
    bad.phase_ns = phase;
    const Status s = cell->robot().setTriggerSchedule(bad);
    ASSERT_FALSE(s.ok());
    EXPECT_EQ(s.error().kind(), ErrorKind::kInvalidArgument);
  }
  ASSERT_TRUE(cell->sleepUntil(48'000'000).ok());
  const std::vector<TriggerEvent> events = drainTriggers(cell->robot());
  ASSERT_EQ(events.size(), 10U);  // still 200 Hz from time 0: 0, 5, …, 45 ms
  EXPECT_EQ(events[9].t_ns, 45'000'000);
}

TEST(Triggers, AFullTriggerStreamKeepsTheNewest) {
  EmulatedCellConfig config;
  config.trigger_capacity = 5;
  auto cell = makeCell(config);
  TriggerSchedule schedule;
  schedule.enabled = true;
  ASSERT_TRUE(cell->robot().setTriggerSchedule(schedule).ok());
  ASSERT_TRUE(cell->sleepUntil(100'000'000).ok());  // 20 triggers, at 0 … 95 ms
  const std::vector<TriggerEvent> events = drainTriggers(cell->robot());
  ASSERT_EQ(events.size(), 5U);
  EXPECT_EQ(events.front().index, 15U);
  EXPECT_EQ(events.back().t_ns, 95'000'000);
}

}  // namespace
}  // namespace rlw::test

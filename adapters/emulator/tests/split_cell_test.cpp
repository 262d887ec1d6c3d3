// split_cell_test.cpp — the emulated cell split in two halves (docs/emulator.md, "A cell in two
// processes"): the robot's half sends its world and its triggers, the sensor PC's half follows
// them and gives the whole cell's results bit for bit, keeps the robot's time, refuses a world
// that is not its own or out of step without stepping, and neither half's cycle allocates.
#include <chrono>
#include <limits>

#include <gtest/gtest.h>

#include "allocation_counter.hpp"
#include "rlw/experiments/motion_experiment.hpp"
#include "sensor_test_support.hpp"

namespace rlw::test {
namespace {

// The world link of two halves in one process: the sensor PC's half follows at once.
class DirectWorldLink final : public IWorldLink {
 public:
  explicit DirectWorldLink(EmulatedCell& sensor_pc) : sensor_pc_(&sensor_pc) {}
  Status follow(const remote::WorldStep& step) override {
    ++steps;
    cycles += step.cycles.size();
    const Result<Nanoseconds> now = sensor_pc_->followWorld(step);
    return now.ok() ? Status{} : Status(now.error());
  }
  std::size_t steps = 0;
  std::size_t cycles = 0;

 private:
  EmulatedCell* sensor_pc_;
};

// The two halves of a cell made from `config` and their links.
struct SplitCell {
  explicit SplitCell(const EmulatedCellConfig& config) : robot(makeCell(config)), sensor_pc(makeCell(config)) {
    EXPECT_TRUE(sensor_pc->followWorldFrom(triggers).ok());
    robot->sendWorldThrough(triggers, world);
  }
  MemoryTriggerLink triggers;
  std::unique_ptr<EmulatedCell> robot;
  std::unique_ptr<EmulatedCell> sensor_pc;
  DirectWorldLink world{*sensor_pc};
};

void expectSameRun(const SensorRun& whole, const SensorRun& split) {
  ASSERT_EQ(whole.results.size(), split.results.size());
  ASSERT_EQ(whole.truth.size(), split.truth.size());
  for (std::size_t i = 0; i < whole.results.size(); ++i) {
    EXPECT_EQ(whole.results[i].trigger_index, split.results[i].trigger_index);
    EXPECT_EQ(whole.results[i].t_received_ns, split.results[i].t_received_ns);
    EXPECT_EQ(whole.results[i].skipped, split.results[i].skipped);
    EXPECT_EQ(whole.results[i].features.sy_mm, split.results[i].features.sy_mm);
    EXPECT_EQ(whole.results[i].features.sz_mm, split.results[i].features.sz_mm);
    EXPECT_EQ(whole.results[i].features.srx_rad, split.results[i].features.srx_rad);
  }
  for (std::size_t i = 0; i < whole.truth.size(); ++i) {
    EXPECT_EQ(whole.truth[i].t_acquisition_ns, split.truth[i].t_acquisition_ns);
    EXPECT_EQ(whole.truth[i].T_B_S_actual.position(), split.truth[i].T_B_S_actual.position());
  }
}

// The sensor PC's half takes its images at the pose the robot's half's world says, with the
// triggers that crossed the link: the whole cell's results, their times and their truth, bit for
// bit, triggered and free-running, while the robot's half's own sensor takes no image.
TEST(SplitCell, TheSensorPcsHalfGivesTheWholeCellsResultsBitForBit) {
  EmulatedCellConfig config;
  config.seed = 3;
  for (const double rate_hz : {200.0, 0.0}) {
    SCOPED_TRACE(rate_hz > 0.0 ? "triggered" : "free-running");
    const SensorMode mode = rate_hz > 0.0 ? SensorMode::kTriggered : SensorMode::kFreeRunning;
    auto whole = makeCell(config);
    moveSensorOverSeam(*whole);
    const SensorRun a = runSensor(*whole, rate_hz, 400'000'000, mode);

    SplitCell split(config);
    moveSensorOverSeam(*split.robot);
    const SensorRun b = runSensor(*split.robot, rate_hz, 400'000'000, mode, split.sensor_pc.get());
    ASSERT_GT(a.results.size(), 70U);
    expectSameRun(a, b);
    EXPECT_EQ(split.robot->sensor().counters().images, 0U);
    EXPECT_EQ(split.sensor_pc->now(), split.robot->now());
    const TriggerRouteCounters route = split.sensor_pc->triggerRouteCounters();
    EXPECT_EQ(route.sent, b.triggers.size());
    EXPECT_EQ(route.received, b.triggers.size());
    EXPECT_EQ(route.missing, 0U);
    // Lockstep: a world step at the end of every sleep, at most kWorldBatchCycles cycles in one.
    EXPECT_EQ(split.world.cycles, static_cast<std::size_t>(split.robot->now() / kCycleNs));
    EXPECT_GE(split.world.steps * EmulatedCell::kWorldBatchCycles, split.world.cycles);
    EXPECT_EQ(split.robot->worldLinkFailures(), 0U);
  }
}

// A datagram lost on the link: the sensor PC's half, holding the step's later datagrams already,
// counts it missing when the next cycle's comes first and gives every other trigger to its own
// cycle — the results of the whole cell with the same loss on its route, bit for bit; a datagram
// no cycle of the step sent (a time before 0, or after the step) is dropped and counted.
TEST(SplitCell, ALostDatagramIsMissingAndAForeignOneDroppedEveryOtherKeepsItsCycle) {
  EmulatedCellConfig config;
  config.seed = 5;
  auto whole = makeCell(config);
  MemoryTriggerLink whole_link(10);
  whole->routeTriggers(whole_link, whole_link);
  moveSensorOverSeam(*whole);
  const SensorRun a = runSensor(*whole, 200.0, 300'000'000);

  SplitCell split(config);
  split.triggers = MemoryTriggerLink(10);
  moveSensorOverSeam(*split.robot);
  split.triggers.send(TriggerEvent{900, -4'000'000});
  split.triggers.send(TriggerEvent{901, std::numeric_limits<Nanoseconds>::max()});
  const SensorRun b = runSensor(*split.robot, 200.0, 300'000'000, SensorMode::kTriggered, split.sensor_pc.get());
  ASSERT_GT(a.results.size(), 50U);
  expectSameRun(a, b);
  const TriggerRouteCounters route = split.sensor_pc->triggerRouteCounters();
  EXPECT_EQ(route.missing, 1U);
  EXPECT_EQ(whole->triggerRouteCounters().missing, 1U);
  EXPECT_EQ(route.foreign, 2U);
  EXPECT_EQ(split.triggers.dropped, 0U);
}

// Whenever the robot's half answers, the sensor PC's half has its time: a sleep ends with a world
// step, and a cycle that sends no trigger still reaches it.
TEST(SplitCell, TheSensorPcsHalfHasTheRobotsTimeWheneverTheRobotAnswers) {
  SplitCell split(EmulatedCellConfig::defaults());
  for (const Nanoseconds d : std::array<Nanoseconds, 5>{kCycleNs, 3 * kCycleNs, 33 * kCycleNs, 64 * kCycleNs, 1'000'000'000}) {
    ASSERT_TRUE(split.robot->sleepFor(d).ok());
    EXPECT_EQ(split.sensor_pc->now(), split.robot->now());
  }
}

// What the sensor PC's half refuses, each time with nothing stepped: a world when it is not one, a
// world of another cell, cycles that do not follow on from its time or are not one cycle long,
// more triggers than a cycle sends; its own sleep; following at a positive time_scale.
TEST(SplitCell, TheSensorPcsHalfRefusesAWorldNotItsOwnOrOutOfStep) {
  EmulatedCellConfig config;
  auto whole = makeCell(config);
  remote::WorldStep step;
  step.cell_key = whole->worldKey();
  step.cycles.resize(2);
  step.cycles[0].t0_ns = 0;
  step.cycles[0].t1_ns = kCycleNs;
  step.cycles[1].t0_ns = kCycleNs;
  step.cycles[1].t1_ns = 2 * kCycleNs;
  const Result<Nanoseconds> not_half = whole->followWorld(step);
  ASSERT_FALSE(not_half.ok());
  EXPECT_EQ(not_half.error().kind(), ErrorKind::kRefused);

  SplitCell split(config);
  const auto expectRefused = [&](const remote::WorldStep& s, ErrorKind kind, std::string_view words) {
    const Result<Nanoseconds> r = split.sensor_pc->followWorld(s);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().kind(), kind);
    EXPECT_NE(r.error().message().find(words), std::string::npos) << r.error().message();
    EXPECT_EQ(split.sensor_pc->now(), 0);
  };
  ASSERT_EQ(split.sensor_pc->followWorld(step).value(), 2 * kCycleNs);  // the same cell, in step
  for (remote::WorldStep::Cycle& c : step.cycles) {
    c.t0_ns += 2 * kCycleNs;
    c.t1_ns += 2 * kCycleNs;
  }
  EmulatedCellConfig other = config;
  other.seed = 2;
  remote::WorldStep foreign = step;
  foreign.cell_key = makeCell(other)->worldKey();
  ASSERT_NE(foreign.cell_key, step.cell_key);
  split.sensor_pc = makeCell(config);  // at time 0 again
  ASSERT_TRUE(split.sensor_pc->followWorldFrom(split.triggers).ok());
  remote::WorldStep later = step;  // starts at 2 cycles, the half is at 0
  expectRefused(later, ErrorKind::kInvalidArgument, "expects 0 to 4000000 ns");
  expectRefused(foreign, ErrorKind::kInvalidArgument, "another cell: the robot's half is rx90 seed 2,");
  remote::WorldStep gap = step;
  gap.cycles[0].t0_ns = 0;
  gap.cycles[0].t1_ns = kCycleNs;  // then cycle 1 starts at 3 cycles
  expectRefused(gap, ErrorKind::kInvalidArgument, "world cycle 1");
  remote::WorldStep longer = gap;
  longer.cycles.resize(1);
  longer.cycles[0].t1_ns = 2 * kCycleNs;
  expectRefused(longer, ErrorKind::kInvalidArgument, "one cycle of");
  remote::WorldStep burst = longer;
  burst.cycles[0].t1_ns = kCycleNs;
  burst.cycles[0].triggers_sent = 100;
  expectRefused(burst, ErrorKind::kInvalidArgument, "a cycle sends at most");

  remote::WorldStep elsewhere = burst;  // real time on another machine's steady clock
  elsewhere.cycles[0].triggers_sent = 0;
  elsewhere.time_scale = 1.0;
  elsewhere.wall_start_ns = steadyWallClock().now() + 3'600'000'000'000;
  expectRefused(elsewhere, ErrorKind::kInvalidArgument, "both halves run on one machine");

  const Status sleep = split.sensor_pc->sleepUntil(kCycleNs);
  ASSERT_FALSE(sleep.ok());
  EXPECT_EQ(sleep.error().kind(), ErrorKind::kRefused);
  EmulatedCellConfig realtime = config;
  realtime.time_scale = 1.0;
  const Status follow = makeCell(realtime)->followWorldFrom(split.triggers);
  ASSERT_FALSE(follow.ok());
  EXPECT_EQ(follow.error().kind(), ErrorKind::kRefused);
}

// A world step that announces triggers which never come holds the sensor PC's half up once, not per
// cycle: 32 cycles of one lost trigger each are all missing after one wait of kRouteWaitNs (a wait
// per cycle would be 6.4 s; the bound is half that, for a loaded machine).
TEST(SplitCell, TriggersThatNeverComeAreWaitedForOncePerStep) {
  SplitCell split(EmulatedCellConfig::defaults());
  remote::WorldStep step;
  step.cell_key = split.sensor_pc->worldKey();
  for (int i = 0; i < 32; ++i) {
    remote::WorldStep::Cycle& c = step.cycles.emplace_back();
    c.t0_ns = i * kCycleNs;
    c.t1_ns = (i + 1) * kCycleNs;
    c.triggers_sent = 1;
  }
  const auto start = std::chrono::steady_clock::now();
  ASSERT_TRUE(split.sensor_pc->followWorld(step).ok());
  const auto waited = std::chrono::steady_clock::now() - start;
  EXPECT_GE(waited, std::chrono::nanoseconds(EmulatedCell::kRouteWaitNs));
  EXPECT_LT(waited, std::chrono::nanoseconds(16 * EmulatedCell::kRouteWaitNs));
  const TriggerRouteCounters route = split.sensor_pc->triggerRouteCounters();
  EXPECT_EQ(route.sent, 32U);
  EXPECT_EQ(route.missing, 32U);
  EXPECT_EQ(split.sensor_pc->now(), 32 * kCycleNs);
}

// A sensor PC's half that is gone or refuses: every failed world step is counted with its error,
// and the robot's half goes on moving (a real controller does not stop for its sensor PC).
TEST(SplitCell, AWorldLinkThatFailsIsCountedAndTheRobotGoesOn) {
  class GoneLink final : public IWorldLink {
   public:
    Status follow(const remote::WorldStep& step) override {
      (void)step;
      return Error(ErrorKind::kDisconnected, "the sensor PC's half is gone");
    }
  } gone;
  MemoryTriggerLink triggers;
  auto robot = makeCell();
  robot->sendWorldThrough(triggers, gone);
  const MotionExperiment line = MotionExperiment::make(MotionExperimentKind::kLine);
  ASSERT_TRUE(robot->robot().enablePower().ok());
  ASSERT_TRUE(robot->robot().moveJ(line.locations.front().T_F_T, line.tool, line.frame, JointMotion{}).ok());
  ASSERT_TRUE(robot->sleepFor(200'000'000).ok());
  EXPECT_TRUE(statusOf(robot->robot()).moving);
  EXPECT_GE(robot->worldLinkFailures(), 2U);
  EXPECT_NE(robot->lastWorldLinkError().find("is gone"), std::string::npos);
}

// The cycles of both halves, triggers crossing the link and the world stepped, allocate nothing.
TEST(SplitCell, TheCyclesOfBothHalvesAllocateNothing) {
  SplitCell split(EmulatedCellConfig::defaults());
  EmulatedCell& cell = *split.robot;
  const MotionExperiment line = MotionExperiment::make(MotionExperimentKind::kLine);
  ASSERT_TRUE(cell.robot().enablePower().ok());
  ASSERT_TRUE(cell.robot().moveJ(line.locations.front().T_F_T, line.tool, line.frame, JointMotion{}).ok());
  waitForRest(cell);
  TriggerSchedule schedule;
  schedule.enabled = true;
  ASSERT_TRUE(cell.robot().setTriggerSchedule(schedule).ok());
  ASSERT_TRUE(split.sensor_pc->sensor().start(SensorMode::kTriggered).ok());
  const std::span<const PathPoint> points(line.locations.data() + 1, line.locations.size() - 1);
  ASSERT_TRUE(cell.robot().startTrajectory(line.tool, line.frame, points).ok());
  ASSERT_TRUE(cell.sleepFor(100'000'000).ok());
  std::array<SensorResult, 8> results;
  std::size_t received = 0;
  const AllocationCounter allocations;
  for (int i = 0; i < 125; ++i) {
    ASSERT_TRUE(cell.sleepFor(2 * kCycleNs).ok());
    const Result<std::size_t> n = split.sensor_pc->sensor().drainResults(results);
    ASSERT_TRUE(n.ok());
    received += *n;
  }
  EXPECT_EQ(allocations.count(), 0U);
  EXPECT_GE(received, 199U);
}

}  // namespace
}  // namespace rlw::test

// simulated_clock_test.cpp — SimulatedClock: validation, whole cycles, catching up with the scaled
// wall clock and pacing against it.
#include "rlw/emulator/simulated_clock.hpp"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "test_cycle.hpp"

#include "fake_wall_clock.hpp"

namespace rlw {
namespace {

using test::kCycleNs;

TEST(SimulatedClock, RefusesBadCyclesAndScales) {
  test::FakeWallClock wall;
  for (const double scale : {-1.0, std::numeric_limits<double>::infinity(), std::nan("")}) {
    const Result<SimulatedClock> c = SimulatedClock::create(kCycleNs, scale, wall);
    ASSERT_FALSE(c.ok()) << scale;
    EXPECT_EQ(c.error().kind(), ErrorKind::kInvalidArgument);
    EXPECT_NE(c.error().message().find("time_scale"), std::string_view::npos);
  }
  EXPECT_FALSE(SimulatedClock::create(0, 1.0, wall).ok());
  EXPECT_TRUE(SimulatedClock::create(kCycleNs, 0.0, wall).ok());
}

TEST(SimulatedClock, CountsWholeCycles) {
  test::FakeWallClock wall;
  Result<SimulatedClock> c = SimulatedClock::create(kCycleNs, 0.0, wall);
  ASSERT_TRUE(c.ok());
  EXPECT_EQ(c->now(), 0);
  for (int i = 0; i < 7; ++i) c->advance();
  EXPECT_EQ(c->cycle(), 7U);
  EXPECT_EQ(c->now(), 7 * kCycleNs);
}

TEST(SimulatedClock, AtScaleZeroTheWallClockDoesNotMatter) {
  test::FakeWallClock wall;
  Result<SimulatedClock> c = SimulatedClock::create(kCycleNs, 0.0, wall);
  ASSERT_TRUE(c.ok());
  wall.advance(3'600'000'000'000);
  EXPECT_EQ(c->cyclesBehind(), 0U);
  c->paceNextCycle();
  EXPECT_TRUE(wall.sleeps().empty());
}

TEST(SimulatedClock, FollowsTheScaledWallClockInWholeCycles) {
  test::FakeWallClock wall;
  Result<SimulatedClock> c = SimulatedClock::create(kCycleNs, 2.0, wall);
  ASSERT_TRUE(c.ok());
  EXPECT_EQ(c->cyclesBehind(), 0U);
  // 10.9 ms of wall time at scale 2 is 21.8 ms of simulated time: 5 whole cycles.
  wall.advance(10'900'000);
  EXPECT_EQ(c->cyclesBehind(), 5U);
  c->advance();
  c->advance();
  EXPECT_EQ(c->cyclesBehind(), 3U);
  for (int i = 0; i < 5; ++i) c->advance();  // ahead of the wall clock: not behind
  EXPECT_EQ(c->cyclesBehind(), 0U);
}

TEST(SimulatedClock, PacesTheNextCycleAgainstTheWallClock) {
  test::FakeWallClock wall;
  const Nanoseconds start = wall.now();
  Result<SimulatedClock> c = SimulatedClock::create(kCycleNs, 0.5, wall);
  ASSERT_TRUE(c.ok());
  c->advance();
  // The end of cycle 2 is 8 ms of simulated time: 16 ms of wall time at scale 0.5.
  c->paceNextCycle();
  ASSERT_EQ(wall.sleeps().size(), 1U);
  EXPECT_EQ(wall.sleeps()[0], start + 16'000'000);
  EXPECT_EQ(c->cyclesBehind(), 1U);  // the cycle now due
  c->advance();
  EXPECT_EQ(c->cyclesBehind(), 0U);
}

}  // namespace
}  // namespace rlw

// delay_estimation_test.cpp — ΔT from the sine experiment's two series, and how sure it is
// (rlw/sync/delay_estimation.hpp): the standard error against the spread over seeds, the refusals
// (signal below the noise, too few results, less sure than asked) and the bounds of the work.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "rlw/core/random.hpp"
#include "rlw/core/units.hpp"
#include "rlw/sync/delay_estimation.hpp"

namespace rlw {
namespace {

// A 1.5 Hz, 2 mm sine seen by the robot every 4 ms and by the sensor at 200 Hz triggers whose
// measurement happens `delay` after the trigger, with optional uniform noise and jitter.
struct Series {
  std::vector<TimedValue> robot;
  std::vector<TimedValue> sensor;
};

Series sine(Nanoseconds delay, double noise_mm, Nanoseconds jitter, std::uint64_t seed, double f = 1.5) {
  Random rng(seed);
  Series s;
  const auto y = [f](double t) { return 2.0 * std::sin(2.0 * kPi * f * t); };
  for (Nanoseconds t = 0; t <= 4'000'000'000; t += 4'000'000) s.robot.push_back({t, y(nsToSeconds(t))});
  for (Nanoseconds t = 3'000'000; t <= 3'900'000'000; t += 5'000'000) {
    const Nanoseconds actual = t + delay + static_cast<Nanoseconds>(rng.uniform(0.0, static_cast<double>(jitter)));
    s.sensor.push_back({t, y(nsToSeconds(actual)) + rng.symmetric(noise_mm)});
  }
  return s;
}

TEST(DelayEstimation, FindsAKnownDelay) {
  for (const Nanoseconds truth : {4'900'000LL, 7'300'000LL, 1'100'000LL}) {
    const Series s = sine(truth, 0.0, 0, 1);
    const Result<DelayEstimate> e = estimateDelay(s.robot, s.sensor);
    ASSERT_TRUE(e.ok()) << e.error().describe();
    EXPECT_NEAR(nsToMilliseconds(e->delay_ns), nsToMilliseconds(truth), 0.02) << truth;
    EXPECT_NEAR(nsToMilliseconds(e->grid_delay_ns), nsToMilliseconds(truth), 0.1 + 1e-9);
  }
}

TEST(DelayEstimation, StaysWithinATenthOfAMillisecondWithNoiseAndJitter) {
  // Table 3.1 noise (10 µm) and 0.6 ms of jitter: the estimate lands on the mean delay.
  const Series s = sine(4'600'000, 0.010, 600'000, 2);
  const Result<DelayEstimate> e = estimateDelay(s.robot, s.sensor);
  ASSERT_TRUE(e.ok());
  EXPECT_NEAR(nsToMilliseconds(e->delay_ns), 4.9, 0.1);
  // The MSE curve has the thesis' shape: a clear minimum.
  EXPECT_GT(e->mse.front().second, 10.0 * e->mse_min);
}

TEST(DelayEstimation, RefusesBadInputsAndAnEdgeMinimum) {
  const Series s = sine(4'900'000, 0.0, 0, 3);
  DelaySearch narrow;
  narrow.max_ns = 3'000'000;  // the truth lies beyond
  EXPECT_EQ(estimateDelay(s.robot, s.sensor, narrow).error().kind(), ErrorKind::kNotFound);
  EXPECT_EQ(estimateDelay(std::span<const TimedValue>(s.robot.data(), 2), s.sensor).error().kind(),
            ErrorKind::kInvalidArgument);
  DelaySearch bad;
  bad.step_ns = 0;
  EXPECT_EQ(estimateDelay(s.robot, s.sensor, bad).error().kind(), ErrorKind::kInvalidArgument);
}

TEST(DelayEstimation, SaysHowSureItIsAndTheStandardErrorMatchesTheSpread) {
  // Table 3.1 noise and 0.6 ms of jitter, 20 seeds: the standard error the estimate reports is the
  // spread of its error (measured: 0.0172 against 0.0189 ms), within what 20 values
  // can tell (their spread is itself uncertain by some 16 %).
  constexpr int kSeeds = 20;
  std::vector<double> errors_ms;
  double se_sum_ms = 0.0;
  for (std::uint64_t seed = 1; seed <= kSeeds; ++seed) {
    const Series s = sine(4'600'000, 0.010, 600'000, seed);
    const Result<DelayEstimate> e = estimateDelay(s.robot, s.sensor);
    ASSERT_TRUE(e.ok()) << e.error().describe();
    errors_ms.push_back(nsToMilliseconds(e->delay_ns) - 4.9);
    se_sum_ms += nsToMilliseconds(e->standard_error_ns);
    EXPECT_GT(e->depthToNoise(), 100.0);
    EXPECT_GT(e->mse_curvature_per_ms2, 0.0);
    EXPECT_EQ(e->values, 780U);
  }
  double mean = 0.0;
  for (const double x : errors_ms) mean += x / kSeeds;
  double var = 0.0;
  for (const double x : errors_ms) var += (x - mean) * (x - mean) / (kSeeds - 1);
  const double spread_ms = std::sqrt(var);
  const double se_ms = se_sum_ms / kSeeds;
  EXPECT_GT(se_ms, 0.65 * spread_ms) << "spread " << spread_ms << " ms, se " << se_ms;
  EXPECT_LT(se_ms, 1.5 * spread_ms) << "spread " << spread_ms << " ms, se " << se_ms;
  // Noiseless, the estimate is as sure as the interpolation lets it be.
  const Series exact = sine(4'900'000, 0.0, 0, 1);
  const Result<DelayEstimate> e = estimateDelay(exact.robot, exact.sensor);
  ASSERT_TRUE(e.ok());
  EXPECT_LT(e->standard_error_ns, 10'000);  // 10 µs
}

TEST(DelayEstimation, RefusesASignalBelowTheNoise) {
  // A 1 µm sine under 10 µm of noise: no minimum stands out; before, it returned a number.
  Series s = sine(4'900'000, 0.010, 0, 4);
  for (TimedValue& v : s.robot) v.value *= 0.0005;
  Random rng(5);
  for (TimedValue& v : s.sensor) v.value = 0.0005 * v.value + rng.symmetric(0.010);
  const Result<DelayEstimate> e = estimateDelay(s.robot, s.sensor);
  ASSERT_FALSE(e.ok());
  EXPECT_EQ(e.error().kind(), ErrorKind::kInconclusive);
  EXPECT_EQ(e.error().message().rfind("the signal is below the noise", 0), 0U) << e.error().message();
}

TEST(DelayEstimation, RefusesTooFewResults) {
  const Series s = sine(4'900'000, 0.0, 0, 6);
  std::vector<TimedValue> few;
  for (std::size_t i = 0; i < s.sensor.size(); i += 30) few.push_back(s.sensor[i]);  // 27 of 780
  const Result<DelayEstimate> e = estimateDelay(s.robot, few);
  ASSERT_FALSE(e.ok());
  EXPECT_EQ(e.error().kind(), ErrorKind::kInconclusive);
  EXPECT_EQ(e.error().message().rfind("too few results to estimate ΔT: 26 sensor values", 0), 0U)
      << e.error().message();
}

TEST(DelayEstimation, RefusesAnEstimateLessSureThanAsked) {
  const Series s = sine(4'600'000, 0.010, 600'000, 7);
  DelaySearch strict;
  strict.max_standard_error_ns = 1'000;  // 1 µs: no real estimate is that sure
  const Result<DelayEstimate> e = estimateDelay(s.robot, s.sensor, strict);
  ASSERT_FALSE(e.ok());
  EXPECT_EQ(e.error().kind(), ErrorKind::kInconclusive);
  EXPECT_EQ(e.error().message().rfind("ΔT is not determined: its standard error would be 0.0", 0), 0U)
      << e.error().message();
  DelaySearch deep;
  deep.min_depth_to_noise = 1e9;
  EXPECT_EQ(estimateDelay(s.robot, s.sensor, deep).error().kind(), ErrorKind::kInconclusive);
}

TEST(DelayEstimation, BoundsItsWork) {
  const Series s = sine(4'900'000, 0.0, 0, 8);
  DelaySearch fine;
  fine.max_ns = 1'000'000'000;
  fine.step_ns = 1;  // 10^9 values of ΔT
  EXPECT_EQ(fine.validate().error().kind(), ErrorKind::kInvalidArgument);
  DelaySearch dense;
  dense.resample_ns = 1;  // 4 s every nanosecond, times 101 values of ΔT
  const Result<DelayEstimate> e = estimateDelay(s.robot, s.sensor, dense);
  ASSERT_FALSE(e.ok());
  EXPECT_EQ(e.error().kind(), ErrorKind::kInvalidArgument);
  EXPECT_NE(e.error().message().find("comparisons allowed"), std::string_view::npos) << e.error().message();
}

TEST(InterpolateSeries, IsLinearBetweenSamplesAndFalseOutside) {
  const std::vector<TimedValue> v = {{0, 0.0}, {10, 1.0}, {20, 3.0}};
  double x = 0;
  ASSERT_TRUE(interpolateSeries(v, 15, x));
  EXPECT_DOUBLE_EQ(x, 2.0);
  ASSERT_TRUE(interpolateSeries(v, 0, x));
  EXPECT_DOUBLE_EQ(x, 0.0);
  EXPECT_FALSE(interpolateSeries(v, 21, x));
  EXPECT_FALSE(interpolateSeries(v, -1, x));
}

}  // namespace
}  // namespace rlw

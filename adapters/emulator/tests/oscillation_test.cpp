// oscillation_test.cpp — EmulatedRobot::oscillate and the sine experiment of thesis 6.5.2 on the
// emulated cell: refused without power, moves the sensor sinusoidally, finds ΔT = 4.9 ms at 1.5 Hz,
// and a delay at 8 Hz that differs by the links' elastic lag (figure 6.14; docs/emulator.md on its
// sign).
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cell_test_support.hpp"
#include "rlw/sync/sine_experiment.hpp"

namespace rlw::test {
namespace {

OscillationMove sine(double amplitude_mm, double frequency_hz, int periods) {
  OscillationMove move;
  move.axis = Eigen::Vector3d::UnitY();
  move.amplitude_mm = amplitude_mm;
  move.frequency_hz = frequency_hz;
  move.periods = periods;
  return move;
}

TEST(Oscillate, IsRefusedWithoutPowerAndChangesNothing) {
  auto cell = makeCell();
  const Status refused = cell->robot().oscillate(sensorTool(), Frame{}, sine(2.0, 1.5, 6));
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.error().kind(), ErrorKind::kRefused);
  EXPECT_NE(refused.error().message().find("arm power is off"), std::string_view::npos);
  ASSERT_TRUE(cell->sleepFor(100'000'000).ok());
  EXPECT_FALSE(statusOf(cell->robot()).moving);
  EXPECT_TRUE(cell->actualToolPose(referenceSensorTool())
                  .isApprox(cell->actualModel().dgm(cell->config().q_initial_rad) * referenceSensorTool(),
                            1e-9, 1e-12));
}

TEST(Oscillate, IsRefusedWithTheEmergencyStopEngaged) {
  auto cell = makeCell();
  moveSensorOverSeam(*cell);
  cell->pressEmergencyStop();
  const Status refused = cell->robot().oscillate(sensorTool(), Frame{}, sine(2.0, 1.5, 6));
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.error().kind(), ErrorKind::kRefused);
  EXPECT_NE(refused.error().message().find("emergency stop"), std::string_view::npos);
}

struct Fit {
  double amplitude = 0.0;
  double phase_rad = 0.0;
  double residual_max = 0.0;
};

// Least squares y ≈ a sin ωt + b cos ωt over samples (t_k, y_k).
Fit fitSine(const std::vector<double>& t, const std::vector<double>& y, double omega) {
  Eigen::Matrix2d normal = Eigen::Matrix2d::Zero();
  Eigen::Vector2d rhs = Eigen::Vector2d::Zero();
  for (std::size_t k = 0; k < t.size(); ++k) {
    const Eigen::Vector2d row(std::sin(omega * t[k]), std::cos(omega * t[k]));
    normal += row * row.transpose();
    rhs += row * y[k];
  }
  const Eigen::Vector2d ab = normal.ldlt().solve(rhs);
  Fit f{ab.norm(), std::atan2(ab.y(), ab.x()), 0.0};
  for (std::size_t k = 0; k < t.size(); ++k) {
    const double model = ab.x() * std::sin(omega * t[k]) + ab.y() * std::cos(omega * t[k]);
    f.residual_max = std::max(f.residual_max, std::abs(y[k] - model));
  }
  return f;
}

// The sensor moves along y_S as a sine of 2 mm (the servo's and the links' gain on top), the links
// a little behind and a little wider than the motors the encoders measure; then back at rest.
TEST(Oscillate, MovesTheSensorSinusoidallyAndBackToRest) {
  auto cell = makeCell();
  moveSensorOverSeam(*cell);
  const Pose T_S0_B = cell->actualToolPose(referenceSensorTool()).inverse();
  const OscillationMove move = sine(2.0, 1.5, 6);
  ASSERT_TRUE(cell->robot().oscillate(sensorTool(), Frame{}, move).ok());
  EXPECT_FALSE(cell->robot().oscillate(sensorTool(), Frame{}, move).ok()) << "refused while it runs";
  std::vector<double> t;
  std::vector<double> link_y;
  std::vector<double> motor_y;
  double off_axis = 0.0;
  while (statusOf(cell->robot()).moving) {
    ASSERT_TRUE(cell->sleepFor(kCycleNs).ok());
    const Eigen::Vector3d link =
        T_S0_B.transformPoint(cell->actualToolPose(referenceSensorTool()).position());
    const Result<Pose> measured = cell->robot().here(sensorTool(), Frame{});
    ASSERT_TRUE(measured.ok());
    t.push_back(nsToSeconds(cell->now()));
    link_y.push_back(link.y());
    motor_y.push_back(T_S0_B.transformPoint(measured->position()).y());
    off_axis = std::max(off_axis, std::hypot(link.x(), link.z()));
  }
  ASSERT_NEAR(static_cast<double>(t.size()) * 0.004, 4.0, 0.02);  // six periods of 1.5 Hz
  EXPECT_LT(off_axis, 0.02);                                      // along y_S only
  // The middle periods, at full amplitude (the first and last ramp it).
  const std::vector<double> tm(t.begin() + 170, t.begin() + 830);
  const Fit link =
      fitSine(tm, std::vector<double>(link_y.begin() + 170, link_y.begin() + 830), 2 * kPi * 1.5);
  const Fit motor =
      fitSine(tm, std::vector<double>(motor_y.begin() + 170, motor_y.begin() + 830), 2 * kPi * 1.5);
  EXPECT_NEAR(link.amplitude, 2.0, 0.06);
  EXPECT_LT(link.residual_max, 0.005);
  const JointElasticityConfig e;
  EXPECT_NEAR(link.amplitude / motor.amplitude, e.gain(1.5), 1e-3);
  EXPECT_NEAR((motor.phase_rad - link.phase_rad) / (2 * kPi * 1.5) * 1e3, e.phaseDelayMs(1.5), 0.005);
  ASSERT_TRUE(cell->sleepFor(500'000'000).ok());
  EXPECT_LT(T_S0_B.transformPoint(cell->actualToolPose(referenceSensorTool()).position()).norm(), 0.005);
}

struct SineOutcome {
  SineExperimentAnalysis analysis;
  EmulatedSensorCounters counters;
};

SineOutcome sineExperiment(const OscillationMove& move, bool ideal) {
  EmulatedCellConfig config;
  config.sensor.ideal = ideal;
  auto cell = makeCell(config);
  moveSensorOverSeam(*cell);
  SineExperimentSettings settings;
  settings.move = move;
  const Result<SineExperimentRecord> record =
      runSineExperiment(cell->robot(), cell->sensor(), *cell, sensorTool(), settings);
  EXPECT_TRUE(record.ok()) << (record.ok() ? "" : record.error().describe());
  if (!record.ok()) return {};
  const Result<SineExperimentAnalysis> analysis =
      analyseSineExperiment(*record, config.robot, sensorTool(), config.sensor.spec, settings);
  EXPECT_TRUE(analysis.ok()) << (analysis.ok() ? "" : analysis.error().describe());
  if (!analysis.ok()) return {};
  return {*analysis, cell->sensor().counters()};
}

// Three periods at 1e-10 Hz would take 3e10 s: once computed in nanoseconds it overflowed ("the sine
// motion of -9223372036.9 s"). It is refused before the robot or the sensor does anything.
TEST(SineExperiment, RefusesAMotionLongerThanItsBoundBeforeAnythingMoves) {
  auto cell = makeCell();
  moveSensorOverSeam(*cell);
  SineExperimentSettings settings;
  settings.move = sine(2.0, 1e-10, 3);
  const Result<SineExperimentRecord> record =
      runSineExperiment(cell->robot(), cell->sensor(), *cell, sensorTool(), settings);
  ASSERT_FALSE(record.ok());
  EXPECT_EQ(record.error().kind(), ErrorKind::kInvalidArgument);
  EXPECT_EQ(record.error().message(),
            "the sine experiment of 3 periods at 1e-10 Hz would take 3e+10 s; at most 600 s is allowed");
  EXPECT_FALSE(statusOf(cell->robot()).moving);
  // The longest allowed runs: 3 periods at 0.005 Hz are 600 s (not run here: the bound is the point).
  settings.move = sine(2.0, 3.0 / 600.0, 3);
  settings.trigger_rate_hz = 0.0;
  EXPECT_NE(runSineExperiment(cell->robot(), cell->sensor(), *cell, sensorTool(), settings)
                .error()
                .message()
                .find("triggers at 0 Hz"),
            std::string_view::npos);
}

// Thesis 6.5.2: at 1.5 Hz and 2 mm the delay found is the sensor's (4.9 ms) and the synchronised
// residual is tens of micrometres.
TEST(SineExperiment, FindsTheSensorsDelayOnTheEmulatedCell) {
  const SineOutcome o = sineExperiment(sine(2.0, 1.5, 8), false);
  const double delay_ms = static_cast<double>(o.analysis.delay.delay_ns) / 1e6;
  const EmulatedSensorTiming timing;
  EXPECT_NEAR(delay_ms, timing.meanDelayMs() + JointElasticityConfig{}.sineDelayShiftMs(1.5), 0.1);
  EXPECT_GT(o.analysis.placed, 900U);
  EXPECT_LT(o.analysis.residual_max_um, 60.0);
  EXPECT_EQ(o.counters.skipped, 0U);
  RecordProperty("delay_ms", std::to_string(delay_ms));
  RecordProperty("residual_max_um", std::to_string(o.analysis.residual_max_um));
  RecordProperty("residual_rms_um", std::to_string(o.analysis.residual_rms_um));
}

// Figure 6.14: at higher frequencies the delay found departs from the sensor's by the links' lag
// behind the motors (which the encoders measure). The tool lags the encoders, so the sensor sees
// the arm as it was a little earlier: the delay found is the sensor's delay MINUS that lag.
TEST(SineExperiment, TheDelayFoundShiftsWithFrequencyByTheElasticLag) {
  const SineOutcome low = sineExperiment(sine(2.0, 1.5, 8), true);
  const SineOutcome high = sineExperiment(sine(0.5, 8.0, 40), true);
  const double low_ms = static_cast<double>(low.analysis.delay.delay_ns) / 1e6;
  const double high_ms = static_cast<double>(high.analysis.delay.delay_ns) / 1e6;
  const JointElasticityConfig e;
  EXPECT_NEAR(high_ms - low_ms, e.sineDelayShiftMs(8.0) - e.sineDelayShiftMs(1.5), 0.08);
  EXPECT_LT(high_ms, low_ms);
  RecordProperty("delay_1_5Hz_ms", std::to_string(low_ms));
  RecordProperty("delay_8Hz_ms", std::to_string(high_ms));
}

// The sensor measures s_y: a sine along another axis is refused before anything starts.
TEST(SineExperiment, AMotionNotAlongTheSensorsYAxisIsRefusedAndStartsNothing) {
  auto cell = makeCell(EmulatedCellConfig{});
  moveSensorOverSeam(*cell);
  SineExperimentSettings settings;
  settings.move = sine(2.0, 1.5, 6);
  settings.move.axis = Eigen::Vector3d::UnitX();
  const Result<SineExperimentRecord> record =
      runSineExperiment(cell->robot(), cell->sensor(), *cell, sensorTool(), settings);
  ASSERT_FALSE(record.ok());
  EXPECT_EQ(record.error().kind(), ErrorKind::kInvalidArgument);
  EXPECT_NE(std::string(record.error().message()).find("not y"), std::string::npos) << record.error().describe();
  EXPECT_FALSE(cell->sensor().mode().has_value());
  EXPECT_FALSE(cell->robot().status()->moving);
}

// Free-running, the sensor takes every frame of its own clock however long it runs (its clock runs
// 100 ppm fast: the trigger frame limit must not creep up on its own frames).
TEST(FreeRunning, TwelveSecondsWithoutASkippedFrame) {
  auto cell = makeCell(EmulatedCellConfig{});
  ASSERT_TRUE(cell->sensor().start(SensorMode::kFreeRunning).ok());
  ASSERT_TRUE(cell->sleepFor(12'000'000'000).ok());
  const EmulatedSensorCounters c = cell->sensor().counters();
  EXPECT_EQ(c.skipped, 0U);
  EXPECT_NEAR(static_cast<double>(c.images), 12.0 * 200.0 * 1.0001, 2.0);
}

}  // namespace
}  // namespace rlw::test

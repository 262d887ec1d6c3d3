// emulated_sensor_test.cpp — EmulatedSensor: the timing of thesis 6.5.1 (ΔT 4.9 ms, jitter 0.6 ms),
// one result per trigger with its index, skipped triggers when triggered too fast, free-running,
// start and stop, determinism, the features of the laser-line model at the actual pose, and the
// triggers routed through a link (the same results in lockstep; a lost one missing).
#include "rlw/emulator/emulated_sensor.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <iterator>
#include <map>
#include <memory>
#include <optional>
#include <set>

#include <gtest/gtest.h>

#include "allocation_counter.hpp"
#include "cell_test_support.hpp"
#include "rlw/experiments/motion_experiment.hpp"
#include "rlw/sensor/laser_line_sensor_model.hpp"
#include "sensor_test_support.hpp"

namespace rlw::test {
namespace {

double ms(Nanoseconds t) { return static_cast<double>(t) / 1e6; }

TEST(Sensor, InfoNamesTheEmulatorAndItsSpec) {
  auto cell = makeCell();
  const Result<SensorInfo> info = cell->sensor().info();
  ASSERT_TRUE(info.ok());
  EXPECT_EQ(info->adapter_name, "emulator");
  EXPECT_FALSE(info->adapter_version.empty());
  EXPECT_EQ(info->spec.stand_off_mm, LaserLineSensorSpec::falldorfS5A().stand_off_mm);
  EXPECT_EQ(info->spec.frame_rate_hz, 200.0);
}

TEST(Sensor, DefaultTimingIsTheThesis) {
  const EmulatedSensorTiming timing;
  EXPECT_NEAR(timing.meanDelayMs(), 4.9, 1e-12);
  EXPECT_EQ(timing.meanDelayNs(), 4'900'000);
  EXPECT_NEAR(timing.jitterMs(), 0.6, 1e-12);
  EXPECT_NEAR(timing.minDelayMs(), 4.6, 1e-12);
  EXPECT_NEAR(timing.maxDelayMs(), 5.2, 1e-12);
}

// ≥ 2000 triggers at 200 Hz: t_S − t_T has the documented mean, range and spread, every trigger
// gives exactly one result with its index, none is skipped, and results arrive at cycle
// boundaries after the image has been processed.
TEST(Sensor, TriggeredTimingMatchesTheThesis) {
  auto cell = makeCell();
  const EmulatedSensorTiming timing = cell->config().sensor.timing;
  const SensorRun run = runSensor(*cell, 200.0, 10'500'000'000);
  ASSERT_GE(run.triggers.size(), 2000U);
  EXPECT_EQ(run.counters.triggers_received, run.triggers.size());
  EXPECT_EQ(run.counters.images, run.triggers.size());
  EXPECT_EQ(run.counters.skipped, 0U);
  ASSERT_EQ(run.truth.size(), run.triggers.size());

  double sum = 0.0;
  double lo = 1e9;
  double hi = -1e9;
  std::map<std::uint64_t, Nanoseconds> trigger_time;
  for (const TriggerEvent& t : run.triggers) trigger_time[t.index] = t.t_ns;
  for (const AcquisitionTruth& a : run.truth) {
    ASSERT_EQ(trigger_time.count(a.trigger_index), 1U);
    EXPECT_EQ(a.t_trigger_ns, trigger_time[a.trigger_index]);
    const double delay = ms(a.t_acquisition_ns - a.t_trigger_ns);
    sum += delay;
    lo = std::min(lo, delay);
    hi = std::max(hi, delay);
    EXPECT_EQ(a.t_acquisition_ns - a.t_start_ns, 1'750'000);
  }
  const double mean = sum / static_cast<double>(run.truth.size());
  EXPECT_NEAR(mean, timing.meanDelayMs(), 0.02);
  EXPECT_GE(lo, timing.minDelayMs() - 1e-6);
  EXPECT_LE(hi, timing.maxDelayMs() + 1e-6);
  // The extremes need all three spreads at their ends at once: over 2000 images the spread
  // seen falls short of jitterMs() by a few hundredths of a millisecond.
  EXPECT_GT(hi - lo, timing.jitterMs() - 0.1);
  EXPECT_LE(hi - lo, timing.jitterMs() + 1e-6);
  RecordProperty("delay_mean_ms", std::to_string(mean));
  RecordProperty("delay_min_ms", std::to_string(lo));
  RecordProperty("delay_max_ms", std::to_string(hi));

  // One result per trigger, with its index; at a cycle boundary after processing and latency.
  ASSERT_EQ(run.results.size(), run.triggers.size());
  const std::map<std::uint64_t, AcquisitionTruth> truth = truthByIndex(run);
  std::set<std::uint64_t> indices;
  for (const SensorResult& r : run.results) {
    EXPECT_FALSE(r.skipped);
    EXPECT_TRUE(indices.insert(r.trigger_index).second) << "index " << r.trigger_index << " twice";
    ASSERT_EQ(truth.count(r.trigger_index), 1U);
    const AcquisitionTruth& a = truth.at(r.trigger_index);
    EXPECT_EQ(r.t_received_ns % kCycleNs, 0);
    const double readout_end = ms(a.t_start_ns) + timing.acquisition_ms;
    EXPECT_GE(ms(r.t_received_ns), readout_end + timing.processing_min_ms + timing.result_latency_ms - 1e-6);
    // Processing waits at most for the previous image's (0.1 ms at 200 Hz), then the cycle.
    EXPECT_LE(ms(r.t_received_ns),
              readout_end + timing.processing_max_ms + 0.1 + timing.result_latency_ms + 4.0 + 1e-6);
  }
  for (const TriggerEvent& t : run.triggers) EXPECT_EQ(indices.count(t.index), 1U);
}

TEST(Sensor, TriggersFasterThanTheFrameRateAreSkipped) {
  auto cell = makeCell();
  const SensorRun run = runSensor(*cell, 250.0, 2'000'000'000);
  ASSERT_GE(run.triggers.size(), 500U);
  EXPECT_GT(run.counters.skipped, run.triggers.size() / 4);
  EXPECT_EQ(run.counters.images + run.counters.skipped, run.counters.triggers_received);
  // Never more than 200 images a second, on average.
  EXPECT_LE(static_cast<double>(run.counters.images), 200.0 * 2.0 + 2.0);
  ASSERT_EQ(run.results.size(), run.triggers.size());  // a skipped trigger still gets an answer
  std::map<std::uint64_t, Nanoseconds> trigger_time;
  for (const TriggerEvent& t : run.triggers) trigger_time[t.index] = t.t_ns;
  const std::map<std::uint64_t, AcquisitionTruth> truth = truthByIndex(run);
  std::size_t skipped = 0;
  for (const SensorResult& r : run.results) {
    ASSERT_EQ(trigger_time.count(r.trigger_index), 1U);
    if (!r.skipped) {
      EXPECT_EQ(truth.count(r.trigger_index), 1U);
      continue;
    }
    ++skipped;
    EXPECT_EQ(truth.count(r.trigger_index), 0U) << "a skipped trigger took no image";
    EXPECT_FALSE(r.features.onsheet);
    EXPECT_TRUE(std::isnan(r.features.sy_mm));
    // Sent at once: trigger path, the would-be start, the result packet, the next cycle.
    EXPECT_LE(r.t_received_ns - trigger_time[r.trigger_index],
              2'800'000 + 150'000 + 250'000 + 250'000 + 100'000 + kCycleNs);
  }
  EXPECT_EQ(skipped, run.counters.skipped);
  // Accepted images start at least 1/200 s − jitter apart, and never while one is read out.
  for (std::size_t i = 1; i < run.truth.size(); ++i) {
    EXPECT_GE(run.truth[i].t_start_ns - run.truth[i - 1].t_start_ns, 4'399'990);
  }
}

TEST(Sensor, FreeRunningNumbersItsOwnImagesAtItsOwnRate) {
  auto cell = makeCell();
  // Triggers run too: free-running ignores them.
  const SensorRun run = runSensor(*cell, 200.0, 2'000'000'000, SensorMode::kFreeRunning);
  EXPECT_EQ(run.counters.triggers_received, 0U);
  EXPECT_EQ(run.counters.skipped, 0U);
  ASSERT_GE(run.results.size(), 399U);
  ASSERT_LE(run.results.size(), 401U);
  for (std::size_t i = 0; i < run.results.size(); ++i) {
    EXPECT_EQ(run.results[i].trigger_index, i);
    EXPECT_FALSE(run.results[i].skipped);
  }
  ASSERT_EQ(run.truth.size(), run.results.size());
  // The frame clock runs on the sensor's clock: 200 Hz, 100 ppm fast.
  const double period_ns = 5e6 / (1.0 + 100e-6);
  for (std::size_t i = 1; i < run.truth.size(); ++i) {
    EXPECT_NEAR(static_cast<double>(run.truth[i].t_start_ns - run.truth[i - 1].t_start_ns), period_ns, 1.0);
    EXPECT_EQ(run.truth[i].t_trigger_ns, run.truth[i].t_start_ns);
  }
  const double rate = static_cast<double>(run.truth.size() - 1) /
                      nsToSeconds(run.truth.back().t_start_ns - run.truth.front().t_start_ns);
  EXPECT_NEAR(rate, 200.0 * (1.0 + 100e-6), 1e-6);
  // A second run starts counting again.
  const SensorRun again = runSensor(*cell, 0.0, 100'000'000, SensorMode::kFreeRunning);
  ASSERT_FALSE(again.results.empty());
  EXPECT_EQ(again.results.front().trigger_index, 0U);
}

TEST(Sensor, StartTwiceIsRefusedAndChangesNothing) {
  auto cell = makeCell();
  EXPECT_FALSE(cell->sensor().mode().has_value());
  ASSERT_TRUE(cell->sensor().start(SensorMode::kFreeRunning).ok());
  const Status again = cell->sensor().start(SensorMode::kTriggered);
  ASSERT_FALSE(again.ok());
  EXPECT_EQ(again.error().kind(), ErrorKind::kRefused);
  EXPECT_NE(again.error().message().find("already started in free-running mode"), std::string_view::npos);
  EXPECT_EQ(cell->sensor().mode(), SensorMode::kFreeRunning);
  ASSERT_TRUE(cell->sleepFor(100'000'000).ok());
  EXPECT_GT(cell->sensor().counters().images, 0U);
  ASSERT_TRUE(cell->sensor().stop().ok());
  ASSERT_TRUE(cell->sensor().stop().ok());  // stopping a stopped sensor is fine
  EXPECT_FALSE(cell->sensor().mode().has_value());
  EXPECT_TRUE(cell->sensor().start(SensorMode::kTriggered).ok());
}

// stop(): triggers seen afterwards are ignored; images begun before are finished and their
// results, like every packet in flight, still arrive and can be drained.
TEST(Sensor, AfterStopTheResultsInFlightStillArrive) {
  auto cell = makeCell();
  TriggerSchedule schedule;
  schedule.enabled = true;
  ASSERT_TRUE(cell->robot().setTriggerSchedule(schedule).ok());
  ASSERT_TRUE(cell->sensor().start(SensorMode::kTriggered).ok());
  ASSERT_TRUE(cell->sleepFor(1'000'000'000).ok());
  ASSERT_TRUE(cell->sensor().stop().ok());
  const Nanoseconds t_stop = cell->now();
  const EmulatedSensorCounters at_stop = cell->sensor().counters();
  std::vector<SensorResult> before = drainResults(cell->sensor());
  ASSERT_TRUE(cell->sleepFor(500'000'000).ok());  // triggers go on, the sensor does not listen
  const std::vector<SensorResult> after = drainResults(cell->sensor());
  const EmulatedSensorCounters later = cell->sensor().counters();
  EXPECT_EQ(later.triggers_received, at_stop.triggers_received);
  EXPECT_GE(later.images, at_stop.images);
  ASSERT_FALSE(after.empty()) << "the images begun before the stop arrive after it";
  EXPECT_LE(after.size(), 3U);
  const std::map<std::uint64_t, Nanoseconds> trigger_time = [&] {
    std::map<std::uint64_t, Nanoseconds> m;
    for (const TriggerEvent& t : drainTriggers(cell->robot())) m[t.index] = t.t_ns;
    return m;
  }();
  for (const SensorResult& r : after) {
    EXPECT_GT(r.t_received_ns, t_stop);
    ASSERT_EQ(trigger_time.count(r.trigger_index), 1U);
    EXPECT_LT(trigger_time.at(r.trigger_index), t_stop);
  }
  EXPECT_EQ(before.size() + after.size(), later.images);
}

TEST(Sensor, TheSameSeedGivesTheSameResultsAnotherSeedOtherNoise) {
  const auto run = [](std::uint64_t seed) {
    EmulatedCellConfig config;
    config.seed = seed;
    auto cell = makeCell(config);
    moveSensorOverSeam(*cell);
    return runSensor(*cell, 200.0, 500'000'000);
  };
  const SensorRun a = run(3);
  const SensorRun b = run(3);
  const SensorRun c = run(4);
  ASSERT_EQ(a.results.size(), b.results.size());
  ASSERT_GT(a.results.size(), 90U);
  for (std::size_t i = 0; i < a.results.size(); ++i) {
    EXPECT_EQ(a.results[i].trigger_index, b.results[i].trigger_index);
    EXPECT_EQ(a.results[i].t_received_ns, b.results[i].t_received_ns);
    ASSERT_TRUE(a.results[i].features.onsheet);
    EXPECT_EQ(a.results[i].features.sy_mm, b.results[i].features.sy_mm);
    EXPECT_EQ(a.results[i].features.sz_mm, b.results[i].features.sz_mm);
    EXPECT_EQ(a.results[i].features.srx_rad, b.results[i].features.srx_rad);
    EXPECT_EQ(a.truth[i].t_acquisition_ns, b.truth[i].t_acquisition_ns);
  }
  std::size_t differ = 0;
  std::size_t timing_differs = 0;
  for (std::size_t i = 0; i < std::min(a.results.size(), c.results.size()); ++i) {
    if (a.results[i].features.sy_mm != c.results[i].features.sy_mm) ++differ;
    if (a.truth[i].t_acquisition_ns - a.truth[i].t_trigger_ns !=
        c.truth[i].t_acquisition_ns - c.truth[i].t_trigger_ns) {
      ++timing_differs;
    }
  }
  EXPECT_GT(differ, a.results.size() / 2);
  EXPECT_GT(timing_differs, a.results.size() / 2);
}

// Routed through a link in lockstep, the triggers still take the cell's model of their way: every
// result, its time and its image are those of the cell without the route, bit for bit.
TEST(Sensor, TriggersRoutedThroughALinkGiveTheSameResultsInLockstep) {
  const auto run = [](MemoryTriggerLink* link, TriggerRouteCounters* counters) {
    EmulatedCellConfig config;
    config.seed = 3;
    auto cell = makeCell(config);
    if (link != nullptr) cell->routeTriggers(*link, *link);
    moveSensorOverSeam(*cell);
    SensorRun r = runSensor(*cell, 200.0, 500'000'000);
    if (counters != nullptr) *counters = cell->triggerRouteCounters();
    return r;
  };
  const SensorRun plain = run(nullptr, nullptr);
  MemoryTriggerLink link;
  TriggerRouteCounters counters;
  const SensorRun routed = run(&link, &counters);
  ASSERT_GT(plain.results.size(), 90U);
  ASSERT_EQ(plain.results.size(), routed.results.size());
  ASSERT_EQ(plain.truth.size(), routed.truth.size());
  for (std::size_t i = 0; i < plain.results.size(); ++i) {
    EXPECT_EQ(plain.results[i].trigger_index, routed.results[i].trigger_index);
    EXPECT_EQ(plain.results[i].t_received_ns, routed.results[i].t_received_ns);
    EXPECT_EQ(plain.results[i].features.sy_mm, routed.results[i].features.sy_mm);
    EXPECT_EQ(plain.truth[i].t_acquisition_ns, routed.truth[i].t_acquisition_ns);
  }
  EXPECT_EQ(counters.sent, plain.triggers.size());
  EXPECT_EQ(counters.received, plain.triggers.size());
  EXPECT_EQ(counters.missing, 0U);
  EXPECT_EQ(counters.latency.max_ns, 0);  // lockstep: the model's times, no readings timed
}

// A trigger the link loses is waited for (EmulatedCell::kRouteWaitNs), counted missing, and
// starts no image: no result carries its index, every other trigger's does.
TEST(Sensor, ATriggerLostOnTheLinkIsMissingAndStartsNoImage) {
  auto cell = makeCell();
  MemoryTriggerLink link(10);
  cell->routeTriggers(link, link);
  moveSensorOverSeam(*cell);
  const SensorRun run = runSensor(*cell, 200.0, 200'000'000);
  const TriggerRouteCounters counters = cell->triggerRouteCounters();
  ASSERT_GT(run.triggers.size(), 30U);
  EXPECT_EQ(counters.sent, run.triggers.size());
  EXPECT_EQ(counters.missing, 1U);
  std::set<std::uint64_t> indices;
  for (const SensorResult& r : run.results) indices.insert(r.trigger_index);
  EXPECT_EQ(indices.count(10), 0U);
  EXPECT_EQ(indices.size(), run.triggers.size() - 1);
  EXPECT_EQ(run.counters.triggers_received, run.triggers.size() - 1);
}

// Ideal mode: every result is the laser-line model at the pose the truth says the sensor had, and
// that pose is where the actual model puts the sensor tool on the links of the arm.
TEST(Sensor, IdealFeaturesAreTheModelAtTheActualPose) {
  EmulatedCellConfig config;
  config.sensor.ideal = true;
  config.actual_model = ActualModelKind::kEncoderOffsets;  // the truth is the actual pose, not the nominal
  auto cell = makeCell(config);
  moveSensorOverSeam(*cell, 40.0);
  ASSERT_TRUE(cell->sleepFor(1'500'000'000).ok());  // the links' swing after the move dies out
  // At rest the truth pose is the actual tool pose.
  const Pose at_rest = cell->actualToolPose(referenceSensorTool());
  MotionDescriptor motion;
  motion.linear_velocity_mm_s = 50.0;
  TriggerSchedule schedule;
  schedule.enabled = true;
  ASSERT_TRUE(cell->robot().setTriggerSchedule(schedule).ok());
  ASSERT_TRUE(cell->sensor().start(SensorMode::kTriggered).ok());
  ASSERT_TRUE(cell->sleepFor(100'000'000).ok());
  ASSERT_FALSE(cell->acquisitions().empty());
  EXPECT_TRUE(cell->acquisitions().back().T_B_S_actual.isApprox(at_rest, 1e-6, 1e-9))
      << cell->acquisitions().back().T_B_S_actual.distanceTo(at_rest) << " mm, "
      << cell->acquisitions().back().T_B_S_actual.angleTo(at_rest) << " rad";
  // Then along the seam: the actual poses at the cycle boundaries bracket every image's.
  ASSERT_TRUE(
      cell->robot().moveL(Pose::translation(120.0, 0.0, 0.0), sensorTool(), seamFrame(), motion).ok());
  std::map<Nanoseconds, Pose> boundary;
  while (statusOf(cell->robot()).moving) {
    boundary[cell->now()] = cell->actualToolPose(referenceSensorTool());
    ASSERT_TRUE(cell->sleepFor(kCycleNs).ok());
  }
  ASSERT_TRUE(cell->sleepFor(50'000'000).ok());
  const std::vector<SensorResult> results = drainResults(cell->sensor());
  const std::span<const AcquisitionTruth> truth = cell->acquisitions();
  ASSERT_GT(results.size(), 300U);

  std::map<std::uint64_t, AcquisitionTruth> by_index;
  for (const AcquisitionTruth& a : truth) by_index[a.trigger_index] = a;
  Result<LaserLineSensorModel> model = LaserLineSensorModel::create(
      config.sensor.spec, std::make_shared<const SeamModel>(cell->config().seams.front()));
  ASSERT_TRUE(model.ok());
  std::size_t bracketed = 0;
  for (const SensorResult& r : results) {
    ASSERT_EQ(by_index.count(r.trigger_index), 1U);
    const AcquisitionTruth& a = by_index.at(r.trigger_index);
    ASSERT_TRUE(r.features.onsheet);
    EXPECT_EQ(a.seam_index, 0);
    const SensorFeatures expected = model->measureNominal(a.T_B_S_actual);
    ASSERT_TRUE(expected.onsheet);
    EXPECT_NEAR(r.features.sx_mm, expected.sx_mm, 1e-9);
    EXPECT_NEAR(r.features.sy_mm, expected.sy_mm, 1e-9);
    EXPECT_NEAR(r.features.sz_mm, expected.sz_mm, 1e-9);
    EXPECT_NEAR(r.features.srx_rad, expected.srx_rad, 1e-9);
    // Between the two boundaries around t_S, near their linear interpolation (a straight line at
    // 50 mm/s: the Hermite and the line differ by far less than a micrometre).
    const auto after = boundary.lower_bound(a.t_acquisition_ns);
    if (after == boundary.begin() || after == boundary.end()) continue;
    const auto before = std::prev(after);
    const double u = static_cast<double>(a.t_acquisition_ns - before->first) /
                     static_cast<double>(after->first - before->first);
    const Eigen::Vector3d p = (1 - u) * before->second.position() + u * after->second.position();
    EXPECT_LT((a.T_B_S_actual.position() - p).norm(), 5e-3);
    ++bracketed;
  }
  EXPECT_GT(bracketed, 200U);
}

TEST(Sensor, NoiseStaysWithinTheSpec) {
  auto cell = makeCell();
  moveSensorOverSeam(*cell);
  const SensorRun run = runSensor(*cell, 200.0, 500'000'000);
  const std::map<std::uint64_t, AcquisitionTruth> truth = truthByIndex(run);
  const LaserLineSensorSpec spec = LaserLineSensorSpec::falldorfS5A();
  ASSERT_GT(run.results.size(), 90U);
  std::size_t noisy = 0;
  for (const SensorResult& r : run.results) {
    const SensorFeatures& ideal = truth.at(r.trigger_index).ideal_features;
    ASSERT_TRUE(r.features.onsheet);
    EXPECT_LE(std::abs(r.features.sy_mm - ideal.sy_mm),
              spec.noise.sy_mm + spec.quantisation.sy_mm / 2 + 1e-12);
    EXPECT_LE(std::abs(r.features.sz_mm - ideal.sz_mm),
              spec.noise.sz_mm + spec.quantisation.sz_mm / 2 + 1e-12);
    EXPECT_NEAR(std::remainder(r.features.sy_mm, spec.quantisation.sy_mm), 0.0, 1e-9);
    if (r.features.sy_mm != ideal.sy_mm) ++noisy;
  }
  EXPECT_GT(noisy, run.results.size() / 2);
}

TEST(Sensor, ReportsTheFirstSeamItIsOnsheetOn) {
  EmulatedCellConfig config;
  config.sensor.ideal = true;
  StandardSeamParameters far;
  far.T_B_H = Pose::translation(0.0, 0.0, 300.0) * kDefaultStandardSeamT_B_H;  // out of view
  StandardSeamParameters near;
  near.T_B_H = kDefaultStandardSeamT_B_H * Pose::translation(0.0, 1.0, 0.0);  // 1 mm beside the default
  config.seams = {*makeStandardSeam(StandardSeam::kLine, far), *makeStandardSeam(StandardSeam::kLine, near),
                  *makeStandardSeam(StandardSeam::kLine, StandardSeamParameters{})};
  auto cell = makeCell(config);
  moveSensorOverSeam(*cell);
  const SensorRun run = runSensor(*cell, 200.0, 200'000'000);
  ASSERT_FALSE(run.results.empty());
  for (const AcquisitionTruth& a : run.truth) EXPECT_EQ(a.seam_index, 1);
  for (const SensorResult& r : run.results) {
    ASSERT_TRUE(r.features.onsheet);
    EXPECT_NEAR(r.features.sy_mm, 1.0, 0.01);  // the seam 1 mm to +y of the sensor
  }
  // No seam: always off-sheet.
  config.seams.clear();
  auto empty = makeCell(config);
  const SensorRun none = runSensor(*empty, 200.0, 100'000'000);
  ASSERT_FALSE(none.results.empty());
  for (const SensorResult& r : none.results) EXPECT_FALSE(r.features.onsheet);
  for (const AcquisitionTruth& a : none.truth) EXPECT_EQ(a.seam_index, -1);
}

TEST(Sensor, SendsTheProfileWhenAsked) {
  EmulatedCellConfig config;
  config.sensor.send_profile = true;
  config.sensor.ideal = true;
  auto cell = makeCell(config);
  moveSensorOverSeam(*cell, 100.0, 0.5);
  const SensorRun run = runSensor(*cell, 200.0, 50'000'000);
  ASSERT_FALSE(run.results.empty());
  for (const SensorResult& r : run.results) {
    ASSERT_TRUE(r.features.onsheet);
    ASSERT_EQ(r.profile_mm.size(), 512U);  // the flat sheet is in view across the whole line
    EXPECT_NEAR(r.profile_mm.front().x(), -7.0, 1e-12);
    EXPECT_NEAR(r.profile_mm.back().x(), 7.0, 1e-12);
    // The sheet: flat, at the seam's height (the sensor is aligned with it to micro-radians).
    for (const Eigen::Vector2d& p : r.profile_mm) EXPECT_NEAR(p.y(), r.features.sz_mm, 1e-4);
    const auto at_seam =
        std::min_element(r.profile_mm.begin(), r.profile_mm.end(), [&](const auto& a, const auto& b) {
          return std::abs(a.x() - r.features.sy_mm) < std::abs(b.x() - r.features.sy_mm);
        });
    EXPECT_NEAR(at_seam->y(), r.features.sz_mm, 1e-6);
  }
  auto plain = makeCell();
  const SensorRun without = runSensor(*plain, 200.0, 50'000'000);
  for (const SensorResult& r : without.results) EXPECT_TRUE(r.profile_mm.empty());
}

void expectTheCycleAllocatesNothing(bool routed) {
  SCOPED_TRACE(routed ? "triggers routed through a link" : "triggers inside the cell");
  auto cell = makeCell();
  MemoryTriggerLink link;
  if (routed) cell->routeTriggers(link, link);
  const MotionExperiment line = MotionExperiment::make(MotionExperimentKind::kLine);
  ASSERT_TRUE(cell->robot().enablePower().ok());
  ASSERT_TRUE(cell->robot().moveJ(line.locations.front().T_F_T, line.tool, line.frame, JointMotion{}).ok());
  waitForRest(*cell);
  TriggerSchedule schedule;
  schedule.enabled = true;
  ASSERT_TRUE(cell->robot().setTriggerSchedule(schedule).ok());
  ASSERT_TRUE(cell->sensor().start(SensorMode::kTriggered).ok());
  const std::span<const PathPoint> points(line.locations.data() + 1, line.locations.size() - 1);
  ASSERT_TRUE(cell->robot().startTrajectory(line.tool, line.frame, points).ok());
  ASSERT_TRUE(cell->sleepFor(100'000'000).ok());
  std::array<JointSample, 8> samples;
  std::array<TriggerEvent, 8> triggers;
  std::array<SensorResult, 8> results;
  std::size_t received = 0;
  const AllocationCounter allocations;
  for (int i = 0; i < 250; ++i) {
    ASSERT_TRUE(cell->sleepFor(kCycleNs).ok());
    ASSERT_TRUE(cell->robot().drainJointSamples(samples).ok());
    ASSERT_TRUE(cell->robot().drainTriggerEvents(triggers).ok());
    const Result<std::size_t> n = cell->sensor().drainResults(results);
    ASSERT_TRUE(n.ok());
    received += *n;
  }
  EXPECT_EQ(allocations.count(), 0U);
  EXPECT_GE(received, 199U);
}

TEST(Sensor, TheCycleDoesNotAllocateWhileTheSensorRuns) {
  expectTheCycleAllocatesNothing(false);
  expectTheCycleAllocatesNothing(true);
}

}  // namespace
}  // namespace rlw::test

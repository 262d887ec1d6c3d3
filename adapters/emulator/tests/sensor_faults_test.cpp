// sensor_faults_test.cpp — the emulated sensor's network faults: lost, late and reordered result
// packets, a sensor PC that stops answering for a while, and the result ring's overflow (rlw/emulator/emulated_sensor_config.hpp).
#include <algorithm>
#include <map>
#include <set>

#include <gtest/gtest.h>

#include "cell_test_support.hpp"
#include "sensor_test_support.hpp"

namespace rlw::test {
namespace {

EmulatedCellConfig withFaults(double loss, double late, double reorder) {
  EmulatedCellConfig config;
  config.sensor.faults.loss_fraction = loss;
  config.sensor.faults.late_fraction = late;
  config.sensor.faults.reorder_fraction = reorder;
  return config;
}

TEST(SensorFaults, LossFractionLosesThatShareForGood) {
  auto cell = makeCell(withFaults(0.05, 0.0, 0.0));
  const SensorRun run = runSensor(*cell, 200.0, 10'000'000'000);
  const double n = static_cast<double>(run.triggers.size());
  ASSERT_GE(n, 2000.0);
  EXPECT_EQ(run.counters.images, run.triggers.size());
  const double lost = static_cast<double>(run.counters.lost);
  EXPECT_NEAR(lost / n, 0.05, 0.015);  // 3σ of a binomial of 2000 draws
  EXPECT_EQ(run.results.size() + run.counters.lost, run.triggers.size());
  // The missing indices are the lost ones, and none turns up later.
  std::set<std::uint64_t> received;
  for (const SensorResult& r : run.results) received.insert(r.trigger_index);
  EXPECT_EQ(received.size(), run.results.size());
  std::size_t missing = 0;
  for (const TriggerEvent& t : run.triggers) missing += received.count(t.index) == 0 ? 1U : 0U;
  EXPECT_EQ(missing, run.counters.lost);
  ASSERT_TRUE(cell->sleepFor(1'000'000'000).ok());
  EXPECT_TRUE(drainResults(cell->sensor()).empty());
}

TEST(SensorFaults, LateResultsArriveLateExtraLater) {
  EmulatedCellConfig config = withFaults(0.0, 0.1, 0.0);
  config.sensor.faults.late_extra_ms = 20.0;
  auto cell = makeCell(config);
  const SensorRun run = runSensor(*cell, 200.0, 4'000'000'000);
  ASSERT_EQ(run.results.size(), run.triggers.size());  // late, not lost
  const std::map<std::uint64_t, AcquisitionTruth> truth = truthByIndex(run);
  const EmulatedSensorTiming& t = config.sensor.timing;
  std::size_t late = 0;
  for (const SensorResult& r : run.results) {
    const AcquisitionTruth& a = truth.at(r.trigger_index);
    const double after_readout_ms =
        static_cast<double>(r.t_received_ns - a.t_start_ns) / 1e6 - t.acquisition_ms;
    const double on_time_max_ms = t.processing_max_ms + 0.1 + t.result_latency_ms + 4.0;
    if (after_readout_ms > on_time_max_ms) {
      ++late;
      EXPECT_GE(after_readout_ms, 20.0 + t.processing_min_ms + t.result_latency_ms - 1e-6);
      EXPECT_LE(after_readout_ms, 20.0 + on_time_max_ms + 1e-6);
    }
  }
  EXPECT_EQ(late, run.counters.late);
  EXPECT_NEAR(static_cast<double>(late) / static_cast<double>(run.results.size()), 0.1, 0.04);
  // Late results overtake nothing they should not: the stream is out of index order where they land.
  std::size_t descents = 0;
  for (std::size_t i = 1; i < run.results.size(); ++i) {
    descents += run.results[i].trigger_index < run.results[i - 1].trigger_index ? 1U : 0U;
  }
  EXPECT_GE(descents, late / 2);
}

TEST(SensorFaults, AReorderedResultArrivesRightAfterTheNextOne) {
  auto cell = makeCell(withFaults(0.0, 0.0, 0.1));
  const SensorRun run = runSensor(*cell, 200.0, 4'000'000'000);
  ASSERT_EQ(run.results.size(), run.triggers.size());
  ASSERT_GT(run.counters.reordered, 40U);
  std::size_t swaps = 0;
  for (std::size_t i = 1; i < run.results.size(); ++i) {
    const SensorResult& held = run.results[i];
    const SensorResult& next = run.results[i - 1];
    if (held.trigger_index > next.trigger_index) continue;
    ++swaps;
    EXPECT_EQ(next.trigger_index, held.trigger_index + 1) << "swapped with its successor";
    EXPECT_EQ(held.t_received_ns, next.t_received_ns) << "delivered together with it";
  }
  EXPECT_EQ(swaps, run.counters.reordered);
}

// The sensor PC stops answering from 1 s to 1.5 s: nothing arrives from it meanwhile; of the 100
// results it makes, about 30 % come 100 ms after it answers again — after newer ones — and the rest
// are lost, counted. The same seed withholds the same results.
TEST(SensorFaults, AnOutageWithholdsItsResultsSomeArriveLateAfterNewerOnesTheRestAreLost) {
  EmulatedCellConfig config;
  config.sensor.faults.outage_start_ms = 1000.0;
  config.sensor.faults.outage_ms = 500.0;
  config.sensor.faults.outage_late_fraction = 0.3;
  config.sensor.faults.outage_late_ms = 100.0;
  const auto once = [&] {
    auto cell = makeCell(config);
    return runSensor(*cell, 200.0, 3'000'000'000);
  };
  const SensorRun run = once();
  ASSERT_GE(run.triggers.size(), 590U);
  const std::map<std::uint64_t, AcquisitionTruth> truth = truthByIndex(run);
  const Nanoseconds outage_end = 1'500'000'000;
  std::set<std::uint64_t> received;
  std::size_t late = 0;
  std::uint64_t newest = 0;  // the highest index received so far
  for (const SensorResult& r : run.results) {
    received.insert(r.trigger_index);
    const Nanoseconds t_trigger = truth.at(r.trigger_index).t_trigger_ns;
    // Nothing from the sensor PC while it does not answer (after what it sent before, ~10 ms).
    EXPECT_FALSE(r.t_received_ns > 1'012'000'000 && r.t_received_ns < outage_end) << r.trigger_index;
    if (r.t_received_ns >= outage_end + 100'000'000 && t_trigger < outage_end) {
      ++late;  // made in the outage: at the first read of the socket 100 ms after it, behind newer ones
      EXPECT_LT(r.t_received_ns, outage_end + 104'200'000) << r.trigger_index;
      EXPECT_GE(t_trigger, 990'000'000) << r.trigger_index;
      EXPECT_LT(r.trigger_index, newest) << r.trigger_index;
    }
    newest = std::max(newest, r.trigger_index);
  }
  EXPECT_GE(run.counters.withheld, 95U);
  EXPECT_LE(run.counters.withheld, 105U);
  EXPECT_EQ(late, run.counters.late);
  EXPECT_NEAR(static_cast<double>(late) / static_cast<double>(run.counters.withheld), 0.3, 0.14);  // 3σ of 100 draws
  EXPECT_EQ(run.counters.lost, run.counters.withheld - late);
  EXPECT_EQ(run.results.size() + run.counters.lost, run.triggers.size());
  std::size_t missing = 0;
  for (const TriggerEvent& e : run.triggers) missing += received.count(e.index) == 0 ? 1U : 0U;
  EXPECT_EQ(missing, run.counters.lost);
  // Deterministic by seed.
  const SensorRun again = once();
  ASSERT_EQ(again.results.size(), run.results.size());
  for (std::size_t i = 0; i < run.results.size(); ++i) {
    EXPECT_EQ(again.results[i].trigger_index, run.results[i].trigger_index);
    EXPECT_EQ(again.results[i].t_received_ns, run.results[i].t_received_ns);
  }
  // Outages that would overlap their own late results are refused.
  EmulatedCellConfig overlapping = config;
  overlapping.sensor.faults.outage_period_ms = 550.0;
  const Status refused = overlapping.sensor.validate();
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.error().message().find("outage_period_ms 550"), std::string_view::npos) << refused.error().message();
}

TEST(SensorFaults, AFullRingDropsTheOldestAndCountsThem) {
  EmulatedCellConfig config;
  config.sensor.result_capacity = 10;
  auto cell = makeCell(config);
  TriggerSchedule schedule;
  schedule.enabled = true;
  ASSERT_TRUE(cell->robot().setTriggerSchedule(schedule).ok());
  ASSERT_TRUE(cell->sensor().start(SensorMode::kTriggered).ok());
  ASSERT_TRUE(cell->sleepFor(1'000'000'000).ok());
  const EmulatedSensorCounters c = cell->sensor().counters();
  const std::vector<SensorResult> kept = drainResults(cell->sensor());
  ASSERT_EQ(kept.size(), 10U);
  EXPECT_GT(c.overflowed, 150U);
  // The newest are kept: the ten delivered last, in order; every older one was dropped.
  const std::uint64_t last = kept.back().trigger_index;
  for (std::size_t i = 0; i < kept.size(); ++i) EXPECT_EQ(kept[i].trigger_index, last - 9 + i);
  EXPECT_EQ(c.overflowed + kept.size(), last + 1);
}

}  // namespace
}  // namespace rlw::test

// sensor_test_support.hpp — helpers of the emulated sensor's tests: a trigger link in memory, and a
// run of triggers (or of free-running images) with everything the host and the truth hooks saw.
#pragma once

#include <array>
#include <map>
#include <optional>
#include <vector>

#include <gtest/gtest.h>

#include "cell_test_support.hpp"

namespace rlw::test {

// A trigger link in memory (EmulatedCell::routeTriggers): what is sent can be read at once, in
// order, from a fixed ring (no allocation); the trigger with index `lose`, if any, is lost.
class MemoryTriggerLink final : public ITriggerOutput, public ITriggerInput {
 public:
  explicit MemoryTriggerLink(std::optional<std::uint64_t> lose = std::nullopt) : lose_(lose) {}
  void send(const TriggerEvent& trigger) noexcept override {
    if (lose_ && trigger.index == *lose_) return;
    if (size_ == ring_.size()) {
      ++dropped;  // as a socket whose buffer is full
      return;
    }
    ring_[(head_ + size_++) % ring_.size()] = trigger;
  }
  std::optional<TriggerEvent> receive() noexcept override {
    if (size_ == 0) return std::nullopt;
    const TriggerEvent t = ring_[head_];
    head_ = (head_ + 1) % ring_.size();
    --size_;
    return t;
  }
  std::size_t dropped = 0;

 private:
  std::optional<std::uint64_t> lose_;
  std::array<TriggerEvent, 128> ring_{};
  std::size_t head_ = 0;
  std::size_t size_ = 0;
};


struct SensorRun {
  std::vector<TriggerEvent> triggers;
  std::vector<SensorResult> results;
  std::vector<AcquisitionTruth> truth;
  EmulatedSensorCounters counters;
  Nanoseconds t_stop_ns = 0;  ///< when the triggers (and the sensor) were stopped
};

/// Starts the sensor in `mode` and the robot's triggers at `trigger_rate_hz` (none for 0), runs
/// `duration_ns` draining every 100 ms, stops both, and collects what arrives for another 50 ms.
/// `sensor_pc`: the sensor PC's half of a split cell whose robot's half is `robot` (the whole
/// cell when null).
inline SensorRun runSensor(EmulatedCell& robot, double trigger_rate_hz, Nanoseconds duration_ns,
                           SensorMode mode = SensorMode::kTriggered, EmulatedCell* sensor_pc = nullptr) {
  SensorRun run;
  EmulatedCell& cell = robot;
  EmulatedCell& sensor = sensor_pc != nullptr ? *sensor_pc : robot;
  sensor.clearAcquisitions();
  TriggerSchedule schedule;
  schedule.enabled = trigger_rate_hz > 0.0;
  if (schedule.enabled) schedule.rate_hz = trigger_rate_hz;
  EXPECT_TRUE(cell.robot().setTriggerSchedule(schedule).ok());
  EXPECT_TRUE(sensor.sensor().start(mode).ok());
  const auto drain = [&] {
    const std::vector<TriggerEvent> t = drainTriggers(cell.robot());
    run.triggers.insert(run.triggers.end(), t.begin(), t.end());
    std::vector<SensorResult> r = drainResults(sensor.sensor());
    for (SensorResult& x : r) run.results.push_back(std::move(x));
  };
  for (Nanoseconds t = 0; t < duration_ns; t += 100'000'000) {
    EXPECT_TRUE(cell.sleepFor(std::min<Nanoseconds>(100'000'000, duration_ns - t)).ok());
    drain();
  }
  EXPECT_TRUE(cell.robot().setTriggerSchedule(TriggerSchedule{}).ok());
  run.t_stop_ns = cell.now();
  EXPECT_TRUE(sensor.sensor().stop().ok());
  EXPECT_TRUE(cell.sleepFor(50'000'000).ok());
  drain();
  const std::span<const AcquisitionTruth> truth = sensor.acquisitions();
  run.truth.assign(truth.begin(), truth.end());
  run.counters = sensor.sensor().counters();
  return run;
}

/// The truth of each image by its trigger index (triggered runs: one image per index).
inline std::map<std::uint64_t, AcquisitionTruth> truthByIndex(const SensorRun& run) {
  std::map<std::uint64_t, AcquisitionTruth> by_index;
  for (const AcquisitionTruth& t : run.truth) by_index[t.trigger_index] = t;
  return by_index;
}

}  // namespace rlw::test

// sensor_pc_runtime_test.cpp — the sensor-PC runtime (adapters/falldorf) over a scripted image
// processing: one acquisition per trigger while started triggered, each result with its trigger's
// index (skipped ones too), triggers ignored and counted otherwise, free-running numbered by the
// image processing, results made before a stop still come, a full queue drops its oldest, start
// twice refused, no allocation on the trigger and poll path.
#include <gtest/gtest.h>

#include <vector>

#include "../../../sdk/tests/support/allocation_counter.hpp"
#include "rlw/falldorf/sensor_pc_runtime.hpp"

namespace rlw {
namespace {

// An image processing whose result for trigger i is ready 5 ms after it was received, onsheet with
// s_y = i mm; every third trigger finds the camera busy (skipped, ready at once).
class ScriptedInspector final : public IInspectorPort {
 public:
  ScriptedInspector() { ready.reserve(1024); }
  void trigger(std::uint64_t index, Nanoseconds t_trigger_ns, Nanoseconds t_received_ns) noexcept override {
    triggered.push_back({index, t_trigger_ns});
    InspectorResult r;
    r.image = index;
    r.skipped = index % 3 == 2;
    r.t_ready_ns = r.skipped ? t_received_ns : t_received_ns + 5'000'000;
    r.features.onsheet = !r.skipped;
    r.features.sy_mm = static_cast<double>(index);
    if (ready.size() < ready.capacity()) ready.push_back(std::move(r));
  }
  void startFreeRunning(Nanoseconds t_ns) noexcept override {
    free_running = true;
    for (std::uint64_t k = 0; k < 4; ++k) {
      InspectorResult r;
      r.image = k;
      r.t_ready_ns = t_ns + static_cast<Nanoseconds>(k + 1) * 5'000'000;
      r.features.onsheet = true;
      ready.push_back(std::move(r));
    }
  }
  void stopFreeRunning() noexcept override { free_running = false; }
  std::size_t takeResults(Nanoseconds t_ns, std::span<InspectorResult> out) noexcept override {
    std::size_t n = 0;
    std::size_t kept = 0;
    for (std::size_t i = 0; i < ready.size(); ++i) {  // in place: no allocation
      if (ready[i].t_ready_ns <= t_ns && n < out.size()) {
        out[n++] = std::move(ready[i]);
      } else {
        if (kept != i) ready[kept] = std::move(ready[i]);
        ++kept;
      }
    }
    ready.resize(kept);
    return n;
  }

  std::vector<TriggerEvent> triggered = [] {
    std::vector<TriggerEvent> v;
    v.reserve(1024);
    return v;
  }();
  std::vector<InspectorResult> ready;
  bool free_running = false;
};

std::unique_ptr<SensorPcRuntime> makeRuntime(IInspectorPort& port, std::size_t capacity = 64) {
  SensorPcConfig config;
  config.adapter_version = "test";
  config.result_capacity = capacity;
  Result<std::unique_ptr<SensorPcRuntime>> made = SensorPcRuntime::create(config, port);
  return made.ok() ? std::move(*made) : nullptr;
}

TEST(SensorPcRuntime, EachTriggerWhileStartedGivesOneResultWithItsIndex) {
  ScriptedInspector port;
  auto runtime = makeRuntime(port);
  ASSERT_NE(runtime, nullptr);
  runtime->receiveTrigger({0, 1'000'000}, 2'000'000);  // stopped: ignored
  ASSERT_TRUE(runtime->start(SensorMode::kTriggered).ok());
  for (std::uint64_t i = 1; i <= 6; ++i) {
    const Nanoseconds t = static_cast<Nanoseconds>(i) * 5'000'000;
    runtime->receiveTrigger({i, t}, t + 300'000);
  }
  EXPECT_EQ(runtime->counters().triggers_received, 6U);
  EXPECT_EQ(runtime->counters().triggers_ignored, 1U);
  ASSERT_EQ(port.triggered.size(), 6U);
  EXPECT_EQ(port.triggered[0].index, 1U);
  EXPECT_EQ(port.triggered[0].t_ns, 5'000'000);
  runtime->poll(12'000'000);  // ready by then: 1 (at 10.3 ms) and 2 (skipped, at once: 10.3 ms)
  std::vector<SensorResult> out(16);
  std::size_t n = *runtime->drainResults(out);
  ASSERT_EQ(n, 2U);
  EXPECT_EQ(out[0].trigger_index, 1U);
  EXPECT_DOUBLE_EQ(out[0].features.sy_mm, 1.0);
  EXPECT_TRUE(out[0].features.onsheet);
  EXPECT_EQ(out[0].t_received_ns, 10'300'000);  // when the sensor PC had it ready
  EXPECT_EQ(out[1].trigger_index, 2U);
  EXPECT_TRUE(out[1].skipped);
  EXPECT_FALSE(out[1].features.onsheet);
  // Stopped: later triggers are ignored, results already made still come.
  ASSERT_TRUE(runtime->stop().ok());
  runtime->receiveTrigger({7, 35'000'000}, 35'300'000);
  EXPECT_EQ(port.triggered.size(), 6U);
  EXPECT_EQ(runtime->counters().triggers_ignored, 2U);
  runtime->poll(60'000'000);
  n = *runtime->drainResults(out);
  ASSERT_EQ(n, 4U);
  EXPECT_EQ(out[0].trigger_index, 3U);
  EXPECT_EQ(out[2].trigger_index, 5U);
  EXPECT_TRUE(out[2].skipped);
  EXPECT_EQ(out[3].trigger_index, 6U);
  EXPECT_EQ(runtime->counters().results, 6U);
}

TEST(SensorPcRuntime, FreeRunningResultsAreNumberedByTheImageProcessingAndTriggersIgnored) {
  ScriptedInspector port;
  auto runtime = makeRuntime(port);
  ASSERT_NE(runtime, nullptr);
  runtime->poll(8'000'000);
  ASSERT_TRUE(runtime->start(SensorMode::kFreeRunning).ok());
  EXPECT_TRUE(port.free_running);
  const Status twice = runtime->start(SensorMode::kTriggered);
  ASSERT_FALSE(twice.ok());
  EXPECT_EQ(twice.error().kind(), ErrorKind::kRefused);
  EXPECT_NE(twice.error().message().find("already started in free-running mode"), std::string::npos);
  runtime->receiveTrigger({0, 9'000'000}, 9'500'000);
  EXPECT_TRUE(port.triggered.empty());
  EXPECT_EQ(runtime->counters().triggers_ignored, 1U);
  runtime->poll(30'000'000);
  std::vector<SensorResult> out(16);
  ASSERT_EQ(*runtime->drainResults(out), 4U);
  for (std::uint64_t k = 0; k < 4; ++k) EXPECT_EQ(out[k].trigger_index, k);
  EXPECT_EQ(out[0].t_received_ns, 13'000'000);  // started at the runtime's time, 8 ms
  ASSERT_TRUE(runtime->stop().ok());
  EXPECT_FALSE(port.free_running);
}

TEST(SensorPcRuntime, AFullQueueDropsItsOldestCounted) {
  ScriptedInspector port;
  auto runtime = makeRuntime(port, 4);
  ASSERT_NE(runtime, nullptr);
  ASSERT_TRUE(runtime->start(SensorMode::kTriggered).ok());
  for (std::uint64_t i = 0; i < 10; ++i) runtime->receiveTrigger({i * 3, 0}, 0);  // none skipped
  runtime->poll(10'000'000);
  EXPECT_EQ(runtime->counters().overflowed, 6U);
  std::vector<SensorResult> out(16);
  ASSERT_EQ(*runtime->drainResults(out), 4U);
  EXPECT_EQ(out[0].trigger_index, 18U);
  EXPECT_EQ(out[3].trigger_index, 27U);
}

TEST(SensorPcRuntime, TriggersAndPollsDoNotAllocate) {
  ScriptedInspector port;
  auto runtime = makeRuntime(port, 256);
  ASSERT_NE(runtime, nullptr);
  ASSERT_TRUE(runtime->start(SensorMode::kTriggered).ok());
  std::vector<SensorResult> out(256);
  const test::AllocationCounter allocations;
  for (int round = 0; round < 3; ++round) {
    for (std::uint64_t i = 0; i < 100; ++i) runtime->receiveTrigger({i * 3, 0}, round * 10'000'000);
    runtime->poll(round * 10'000'000 + 6'000'000);
    EXPECT_EQ(*runtime->drainResults(out), 100U);
  }
  EXPECT_EQ(allocations.count(), 0U);
}

TEST(SensorPcRuntime, AConfigOutOfRangeIsRefused) {
  ScriptedInspector port;
  SensorPcConfig config;
  config.result_capacity = 0;
  const Result<std::unique_ptr<SensorPcRuntime>> made = SensorPcRuntime::create(config, port);
  ASSERT_FALSE(made.ok());
  EXPECT_EQ(made.error().kind(), ErrorKind::kInvalidArgument);
  EXPECT_NE(made.error().message().find("result_capacity 0"), std::string::npos);
}

}  // namespace
}  // namespace rlw

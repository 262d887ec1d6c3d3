// sensor_pc_runtime.cpp — the sensor-PC runtime: triggers to acquisitions, results to the host's
// queue, the modes (rlw/falldorf/sensor_pc_runtime.hpp); and its config's validation.
#include "rlw/falldorf/sensor_pc_runtime.hpp"

#include <algorithm>
#include <utility>

namespace rlw {
namespace {

constexpr std::size_t kTakeBatch = 64;

const char* modeName(SensorMode mode) noexcept {
  return mode == SensorMode::kTriggered ? "triggered" : "free-running";
}

}  // namespace

Status SensorPcConfig::validate() const noexcept {
  if (Status s = spec.validate(); !s.ok()) return s;
  if (result_capacity == 0 || result_capacity > kMaxResultCapacity) {
    return Error::format(ErrorKind::kInvalidArgument, "result_capacity {} is out of range; allowed 1 to {}",
                         result_capacity, kMaxResultCapacity);
  }
  return {};
}

Result<std::unique_ptr<SensorPcRuntime>> SensorPcRuntime::create(const SensorPcConfig& config, IInspectorPort& port) {
  if (Status valid = config.validate(); !valid.ok()) return valid.error();
  return std::unique_ptr<SensorPcRuntime>(new SensorPcRuntime(config, port));
}

SensorPcRuntime::SensorPcRuntime(const SensorPcConfig& config, IInspectorPort& port)
    : config_(config), port_(&port), taken_(kTakeBatch), queue_(config.result_capacity) {}

void SensorPcRuntime::receiveTrigger(const TriggerEvent& trigger, Nanoseconds t_received_ns) noexcept {
  if (mode_ != SensorMode::kTriggered) {  // not listening: the datagram is dropped
    ++counters_.triggers_ignored;
    return;
  }
  ++counters_.triggers_received;
  port_->trigger(trigger.index, trigger.t_ns, t_received_ns);
}

void SensorPcRuntime::poll(Nanoseconds t_ns) noexcept {
  now_ns_ = t_ns;
  for (;;) {
    const std::size_t n = port_->takeResults(t_ns, taken_);
    for (std::size_t i = 0; i < n; ++i) enqueue(std::move(taken_[i]));
    if (n < taken_.size()) break;
  }
}

void SensorPcRuntime::enqueue(InspectorResult&& r) noexcept {
  ++counters_.results;
  if (size_ == queue_.size()) {
    head_ = (head_ + 1) % queue_.size();
    --size_;
    ++counters_.overflowed;
  }
  SensorResult& out = queue_[(head_ + size_) % queue_.size()];
  out.trigger_index = r.image;
  out.t_received_ns = r.t_ready_ns;
  out.features = r.features;
  out.skipped = r.skipped;
  out.profile_mm = std::move(r.profile_mm);
  r.profile_mm.clear();
  ++size_;
}

Result<SensorInfo> SensorPcRuntime::info() {
  SensorInfo info;
  info.adapter_name = config_.adapter_name;
  info.adapter_version = config_.adapter_version;
  info.spec = config_.spec;
  return info;
}

Status SensorPcRuntime::start(SensorMode mode) {
  if (mode_) {
    return Error::format(ErrorKind::kRefused, "the sensor is already started in {} mode; stop() it first",
                         modeName(*mode_));
  }
  mode_ = mode;
  if (mode == SensorMode::kFreeRunning) port_->startFreeRunning(now_ns_);
  return {};
}

Status SensorPcRuntime::stop() {
  if (mode_ == SensorMode::kFreeRunning) port_->stopFreeRunning();
  mode_.reset();
  return {};
}

Result<std::size_t> SensorPcRuntime::drainResults(std::span<SensorResult> out) {
  const std::size_t n = std::min(out.size(), size_);
  for (std::size_t i = 0; i < n; ++i) out[i] = std::move(queue_[(head_ + i) % queue_.size()]);
  head_ = (head_ + n) % queue_.size();
  size_ -= n;
  return n;
}

}  // namespace rlw

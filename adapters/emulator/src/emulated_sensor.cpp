// emulated_sensor.cpp — the emulated laser-line sensor: the trigger packets to the sensor PC and
// its polling, the sensor-PC runtime over the emulated image processing, the result packets and
// their faults (an outage of the sensor PC among them), the controller's reading of them
// (rlw/emulator/emulated_sensor.hpp; thesis 2.4.4, 3.5.2, 6.5.1).
#include "rlw/emulator/emulated_sensor.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "rlw/core/random.hpp"
#include "rlw/emulator/emulated_cell.hpp"
#include "rlw/emulator/emulated_inspector_port.hpp"
#include "rlw/falldorf/sensor_pc_runtime.hpp"
#include "sensor_streams.hpp"

namespace rlw {
namespace {

using emulator_detail::msToNs;
using emulator_detail::roomFor;
using emulator_detail::streamSeed;

// The sensor-PC runtime's queue: drained every cycle, so a cycle's results at the highest trigger
// rate (40) fit with room to spare; drained in batches of kSendBatch.
constexpr std::size_t kRuntimeQueue = 4096;
constexpr std::size_t kSendBatch = 64;

}  // namespace

// The sensor's queued packets; a named namespace, since Impl holds them (-Wsubobject-linkage).
namespace emulated_sensor_detail {

// A trigger packet on its way to the sensor, or arrived and waiting for the next poll.
struct Incoming {
  std::uint64_t index = 0;
  Nanoseconds t_trigger_ns = 0;
  Nanoseconds t_arrival_ns = 0;
  Nanoseconds t_notice_ns = 0;  ///< the poll tick that sees it
};

// A result packet on the network (t_ns its arrival).
struct Packet {
  Nanoseconds t_ns = 0;
  std::uint64_t seq = 0;
  SensorResult result;
};

bool earlier(const Packet& a, const Packet& b) noexcept {
  return a.t_ns < b.t_ns || (a.t_ns == b.t_ns && a.seq < b.seq);
}

// Keeps `queue` ordered by time, then sequence; no allocation within the reserve.
void insertOrdered(std::vector<Packet>& queue, Packet&& packet) {
  const auto at = std::upper_bound(queue.begin(), queue.end(), packet, earlier);
  queue.insert(at, std::move(packet));
}

}  // namespace emulated_sensor_detail

class EmulatedSensor::Impl {
  using Incoming = emulated_sensor_detail::Incoming;
  using Packet = emulated_sensor_detail::Packet;

 public:
  Impl(const EmulatedCellConfig& config, const ActualRobotModel& actual)
      : config_(config.sensor),
        timing_rng_(streamSeed(config.seed, emulator_detail::kTimingStream)),
        fault_rng_(streamSeed(config.seed, emulator_detail::kFaultStream)),
        outage_rng_(streamSeed(config.seed, emulator_detail::kOutageStream)),
        inspector_(config, actual, timing_rng_) {
    const EmulatedSensorTiming& t = config_.timing;
    const double clock_rate = 1.0 + t.clock_drift_ppm * 1e-6;  // sensor seconds per controller second
    poll_period_ns_ = 1e9 / t.poll_rate_hz / clock_rate;
    poll_phase_ns_ = timing_rng_.uniform(0.0, poll_period_ns_);
    fixed_ns_ = msToNs(t.fixed_latency_ms);
    result_latency_ns_ = msToNs(t.result_latency_ms);
    late_extra_ns_ = msToNs(config_.faults.late_extra_ms);
    reorder_hold_ns_ = msToNs(EmulatedSensorFaults::kReorderHoldMs);
    outage_start_ns_ = msToNs(config_.faults.outage_start_ms);
    outage_ns_ = msToNs(config_.faults.outage_ms);
    outage_period_ns_ = msToNs(config_.faults.outage_period_ms);
    outage_late_ns_ = msToNs(config_.faults.outage_late_ms);

    SensorPcConfig runtime_config;
    runtime_config.adapter_name = "emulator";
    runtime_config.adapter_version = RLW_EMULATOR_VERSION;
    runtime_config.spec = config_.spec;
    runtime_config.result_capacity = kRuntimeQueue;
    Result<std::unique_ptr<SensorPcRuntime>> runtime = SensorPcRuntime::create(runtime_config, inspector_);
    if (runtime.ok()) runtime_ = std::move(*runtime);  // the cell validated the spec

    const double cycle_ms = nsToSeconds(config.motion.cycle_ns) * 1e3;
    incoming_.reserve(roomFor(kMaxTriggerRateHz,
                              t.fixed_latency_ms + t.network_latency_max_ms + 1e3 / t.poll_rate_hz + cycle_ms));
    const EmulatedSensorFaults& f = config_.faults;
    network_.reserve(
        roomFor(kMaxTriggerRateHz, t.result_latency_ms + (f.late_fraction > 0.0 ? f.late_extra_ms : 0.0) +
                                       (f.reorder_fraction > 0.0 ? EmulatedSensorFaults::kReorderHoldMs : 0.0) +
                                       (f.outage_ms > 0.0 ? f.outage_ms + f.outage_late_ms : 0.0) + cycle_ms));
    sent_.resize(kSendBatch);
    results_.resize(config_.result_capacity);
  }

  SensorPcRuntime& runtime() noexcept { return *runtime_; }
  EmulatedInspectorPort& inspector() noexcept { return inspector_; }

  EmulatedSensorCounters counters() const noexcept {
    EmulatedSensorCounters c = counters_;
    c.triggers_received = runtime_->counters().triggers_received;
    c.images = inspector_.images();
    c.skipped = inspector_.skipped();
    return c;
  }

  void step(Nanoseconds t0, Nanoseconds t1, const LinkState& at_t0, const LinkState& at_t1,
            std::span<const TriggerEvent> triggers, std::span<const Nanoseconds> arrivals) noexcept {
    // 1. The trigger packets of this cycle leave for the sensor PC (or, on a real link followed on
    //    the wall clock, have reached its socket).
    const EmulatedSensorTiming& t = config_.timing;
    for (std::size_t i = 0; i < triggers.size(); ++i) {
      const TriggerEvent& e = triggers[i];
      Incoming in;
      in.index = e.index;
      in.t_trigger_ns = e.t_ns;
      in.t_arrival_ns =
          i < arrivals.size()
              ? std::max(arrivals[i], e.t_ns) + fixed_ns_
              : e.t_ns + fixed_ns_ + msToNs(timing_rng_.uniform(t.network_latency_min_ms, t.network_latency_max_ms));
      in.t_notice_ns = nextPoll(in.t_arrival_ns);
      const auto at =
          std::upper_bound(incoming_.begin(), incoming_.end(), in, [](const Incoming& a, const Incoming& b) {
            return a.t_notice_ns < b.t_notice_ns ||
                   (a.t_notice_ns == b.t_notice_ns && a.t_arrival_ns < b.t_arrival_ns);
          });
      incoming_.insert(at, in);
    }
    // 2. What the runtime received before t1 (its poll of the socket). A trigger not yet known was
    //    sent at t1 or later, so it is seen after t1: every decision here is final.
    std::size_t seen = 0;
    for (; seen < incoming_.size() && incoming_[seen].t_notice_ns < t1; ++seen) {
      const Incoming& in = incoming_[seen];
      runtime_->receiveTrigger(TriggerEvent{in.index, in.t_trigger_ns}, in.t_notice_ns);
    }
    incoming_.erase(incoming_.begin(), incoming_.begin() + static_cast<std::ptrdiff_t>(seen));
    // 3. The image processing's cycle: its own frames, the images half-way through by t1.
    inspector_.advance(t0, t1, at_t0, at_t1);
    // 4. The results ready by t1 leave the sensor PC, in the order they are sent, and meet the
    //    network's faults.
    runtime_->poll(t1);
    for (;;) {
      const Result<std::size_t> n = runtime_->drainResults(sent_);
      const std::size_t count = n.ok() ? *n : 0;
      for (std::size_t i = 0; i < count; ++i) send(std::move(sent_[i]));
      if (count < sent_.size()) break;
    }
    if (held_ && held_deadline_ns_ <= t1) {  // no successor came in time: it arrives alone
      Packet alone = std::move(*held_);
      held_.reset();
      alone.t_ns = held_deadline_ns_;
      alone.seq = next_seq_++;
      insertOrdered(network_, std::move(alone));
    }
    // 5. The controller reads its socket at the end of the cycle: every packet arrived by t1.
    std::size_t arrived = 0;
    for (; arrived < network_.size() && network_[arrived].t_ns <= t1; ++arrived) {
      receive(std::move(network_[arrived].result), t1);
    }
    network_.erase(network_.begin(), network_.begin() + static_cast<std::ptrdiff_t>(arrived));
  }

  std::size_t drain(std::span<SensorResult> out) noexcept {
    const std::size_t n = std::min(out.size(), results_size_);
    for (std::size_t i = 0; i < n; ++i) out[i] = std::move(results_[(results_head_ + i) % results_.size()]);
    results_head_ = (results_head_ + n) % results_.size();
    results_size_ -= n;
    return n;
  }

 private:
  // The first poll tick at or after `t_ns`, on the sensor's clock.
  Nanoseconds nextPoll(Nanoseconds t_ns) const noexcept {
    double k = std::ceil((static_cast<double>(t_ns) - poll_phase_ns_) / poll_period_ns_);
    Nanoseconds tick = std::llround(poll_phase_ns_ + k * poll_period_ns_);
    while (tick < t_ns) tick = std::llround(poll_phase_ns_ + (++k) * poll_period_ns_);
    return tick;
  }

  // A result leaves the sensor PC (its t_received_ns: when it was ready): lost, late, held back,
  // or on its way.
  void send(SensorResult&& result) noexcept {
    const EmulatedSensorFaults& f = config_.faults;
    // Three draws per packet whatever happens, so one fault's setting leaves the others' draws.
    const bool lost = fault_rng_.bernoulli(f.loss_fraction);
    const bool late = fault_rng_.bernoulli(f.late_fraction);
    const bool reorder = fault_rng_.bernoulli(f.reorder_fraction);
    if (lost) {
      ++counters_.lost;
      return;
    }
    if (const std::optional<Nanoseconds> end = outageEnd(result.t_received_ns)) {
      // The sensor PC does not answer: the result is lost, or sent once it answers again, late.
      ++counters_.withheld;
      if (!outage_rng_.bernoulli(f.outage_late_fraction)) {
        ++counters_.lost;
        return;
      }
      ++counters_.late;
      Packet packet;
      packet.t_ns = *end + outage_late_ns_ + result_latency_ns_;
      packet.result = std::move(result);
      packet.seq = next_seq_++;
      insertOrdered(network_, std::move(packet));
      return;
    }
    Packet packet;
    packet.t_ns = result.t_received_ns + result_latency_ns_;
    packet.result = std::move(result);
    if (late) {
      ++counters_.late;
      packet.t_ns += late_extra_ns_;
    }
    if (held_) {  // the held packet follows this one
      const Nanoseconds after_ns = packet.t_ns;
      packet.seq = next_seq_++;
      insertOrdered(network_, std::move(packet));
      Packet follower = std::move(*held_);
      held_.reset();
      follower.t_ns = std::min(held_deadline_ns_, std::max(follower.t_ns, after_ns));
      follower.seq = next_seq_++;
      insertOrdered(network_, std::move(follower));
      return;
    }
    if (reorder) {
      ++counters_.reordered;
      held_deadline_ns_ = packet.t_ns + reorder_hold_ns_;
      held_ = std::move(packet);
      return;
    }
    packet.seq = next_seq_++;
    insertOrdered(network_, std::move(packet));
  }

  // The end of the outage a result ready at `t_ns` falls in; nullopt when the sensor PC answers.
  std::optional<Nanoseconds> outageEnd(Nanoseconds t_ns) const noexcept {
    if (outage_ns_ <= 0 || t_ns < outage_start_ns_) return std::nullopt;
    Nanoseconds begin = outage_start_ns_;
    if (outage_period_ns_ > 0) begin += (t_ns - outage_start_ns_) / outage_period_ns_ * outage_period_ns_;
    if (t_ns >= begin + outage_ns_) return std::nullopt;
    return begin + outage_ns_;
  }

  void receive(SensorResult&& result, Nanoseconds t_cycle_ns) noexcept {
    result.t_received_ns = t_cycle_ns;
    if (results_size_ == results_.size()) {
      results_head_ = (results_head_ + 1) % results_.size();
      --results_size_;
      ++counters_.overflowed;
    }
    results_[(results_head_ + results_size_) % results_.size()] = std::move(result);
    ++results_size_;
  }

  EmulatedSensorConfig config_;
  Random timing_rng_;
  Random fault_rng_;
  Random outage_rng_;
  EmulatedInspectorPort inspector_;
  std::unique_ptr<SensorPcRuntime> runtime_;

  double poll_period_ns_ = 0.0;  ///< on the controller's clock
  double poll_phase_ns_ = 0.0;
  Nanoseconds fixed_ns_ = 0;
  Nanoseconds result_latency_ns_ = 0;
  Nanoseconds late_extra_ns_ = 0;
  Nanoseconds reorder_hold_ns_ = 0;
  Nanoseconds outage_start_ns_ = 0;
  Nanoseconds outage_ns_ = 0;
  Nanoseconds outage_period_ns_ = 0;
  Nanoseconds outage_late_ns_ = 0;

  std::vector<Incoming> incoming_;  ///< ordered by the poll that sees them
  std::vector<SensorResult> sent_;  ///< reused: the runtime's results of a cycle
  std::vector<Packet> network_;     ///< ordered by arrival
  std::optional<Packet> held_;      ///< a reordered packet waiting for its successor
  Nanoseconds held_deadline_ns_ = 0;
  std::uint64_t next_seq_ = 0;

  std::vector<SensorResult> results_;
  std::size_t results_head_ = 0;
  std::size_t results_size_ = 0;
  EmulatedSensorCounters counters_;
};

EmulatedSensor::EmulatedSensor(EmulatedCell& cell, const EmulatedCellConfig& config,
                               const ActualRobotModel& actual)
    : cell_(&cell), impl_(std::make_unique<Impl>(config, actual)) {}

EmulatedSensor::~EmulatedSensor() = default;

Result<SensorInfo> EmulatedSensor::info() {
  cell_->catchUp();
  return impl_->runtime().info();
}

Status EmulatedSensor::start(SensorMode mode) {
  cell_->catchUp();
  return impl_->runtime().start(mode);
}

Status EmulatedSensor::stop() {
  cell_->catchUp();
  return impl_->runtime().stop();
}

Result<std::size_t> EmulatedSensor::drainResults(std::span<SensorResult> out) {
  cell_->catchUp();
  return impl_->drain(out);
}

EmulatedSensorCounters EmulatedSensor::counters() const {
  cell_->catchUp();
  return impl_->counters();
}

std::optional<SensorMode> EmulatedSensor::mode() const {
  cell_->catchUp();
  return impl_->runtime().mode();
}

void EmulatedSensor::step(Nanoseconds t0_ns, Nanoseconds t1_ns, const LinkState& at_t0, const LinkState& at_t1,
                          std::span<const TriggerEvent> triggers, std::span<const Nanoseconds> arrivals) noexcept {
  impl_->step(t0_ns, t1_ns, at_t0, at_t1, triggers, arrivals);
}

std::span<const AcquisitionTruth> EmulatedSensor::acquisitions() noexcept { return impl_->inspector().acquisitions(); }

void EmulatedSensor::clearAcquisitions() noexcept { impl_->inspector().clearAcquisitions(); }

}  // namespace rlw

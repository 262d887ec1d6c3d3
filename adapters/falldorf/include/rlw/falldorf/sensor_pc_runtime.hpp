// rlw/falldorf/sensor_pc_runtime.hpp — SensorPcRuntime: the program the sensor PC runs for RLW, an
// ISensor over the sensor's image processing (thesis 2.4.4 Communicator, 2.4.5 SensorSocket,
// 6.5.1 triggering).
//
// Triggered: each trigger datagram received (receiveTrigger, from the UDP trigger of the robot
// controller) while started starts one acquisition (IInspectorPort::trigger); the result goes back
// with that trigger's index, skipped ones too. Triggers received while stopped or free-running are
// ignored and counted. Free-running: the image processing acquires at its own rate and numbers its
// results from 0. poll(t) takes the results ready by t into the queue the host drains
// (drainResults, oldest first; SensorResult::t_received_ns is when the sensor PC had the result
// ready — the host side sets its own on receipt). stop() takes effect at once: later triggers are
// ignored and free-running stops; images already started finish and their results still come.
// receiveTrigger and poll allocate nothing. Not thread-safe: the program serialises its trigger
// receiver, its poll and the host's calls.
#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "rlw/falldorf/i_inspector_port.hpp"
#include "rlw/falldorf/sensor_pc_config.hpp"
#include "rlw/interfaces/i_sensor.hpp"
#include "rlw/interfaces/trigger_event.hpp"

namespace rlw {

/// What the runtime has done since it was made.
struct SensorPcCounters {
  std::size_t triggers_received = 0;  ///< triggers that started an acquisition (started, triggered)
  std::size_t triggers_ignored = 0;   ///< triggers received while stopped or free-running
  std::size_t results = 0;            ///< results taken from the image processing
  std::size_t overflowed = 0;         ///< results dropped because the queue was full
};

class SensorPcRuntime final : public ISensor {
 public:
  /// kInvalidArgument when the config does not validate. `port` must outlive the runtime.
  static Result<std::unique_ptr<SensorPcRuntime>> create(const SensorPcConfig& config, IInspectorPort& port);

  // The sensor PC's side.
  /// A trigger received at `t_received_ns`.
  void receiveTrigger(const TriggerEvent& trigger, Nanoseconds t_received_ns) noexcept;
  /// Takes the results ready by `t_ns` from the image processing; the runtime's time is then t_ns.
  void poll(Nanoseconds t_ns) noexcept;
  const SensorPcCounters& counters() const noexcept { return counters_; }
  /// The mode started in; nullopt when stopped.
  const std::optional<SensorMode>& mode() const noexcept { return mode_; }

  // ISensor.
  Result<SensorInfo> info() override;
  /// kRefused when already started (in either mode); the mode takes effect at the runtime's time.
  Status start(SensorMode mode) override;
  /// Stopping a stopped sensor is not an error.
  Status stop() override;
  Result<std::size_t> drainResults(std::span<SensorResult> out) override;

 private:
  SensorPcRuntime(const SensorPcConfig& config, IInspectorPort& port);
  void enqueue(InspectorResult&& result) noexcept;

  SensorPcConfig config_;
  IInspectorPort* port_;
  std::optional<SensorMode> mode_;
  Nanoseconds now_ns_ = 0;
  std::vector<InspectorResult> taken_;  ///< reused by poll
  std::vector<SensorResult> queue_;     ///< a ring of result_capacity
  std::size_t head_ = 0;
  std::size_t size_ = 0;
  SensorPcCounters counters_;
};

}  // namespace rlw

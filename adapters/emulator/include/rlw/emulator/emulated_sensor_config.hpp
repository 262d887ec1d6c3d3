// rlw/emulator/emulated_sensor_config.hpp — EmulatedSensorConfig: what makes the emulated cell's
// laser-line seam sensor: its spec (thesis 2.2.3, table 2.2, table 3.1), its timing from trigger to
// result (thesis 6.5.1), the faults of its network (lost, late and reordered result packets, a sensor PC that stops
// answering for a while),
// the free-running rate, and the switches for noise and profiles.
//
// The timing of one triggered image, all on the controller's clock (docs/emulator.md, "The sensor"):
//   t_T                      the robot controller sends trigger i (TriggerEvent::t_ns)
//   + fixed_latency_ms       controller output and the encoder-timing offset the thesis lumps into ΔT
//   + U[network min, max]    the trigger packet on the network: it arrives at the sensor
//   + wait for the next poll the sensor checks for triggers at poll_rate_hz on its own clock
//                            (seeded phase, running clock_drift_ppm fast): U[0, 1/poll_rate) on average
//   + U[0, start_jitter_max] until the acquisition starts
//   + acquisition_ms / 2     = t_S: the seam is detected half-way through the image (6.5.1)
// so ΔT = t_S − t_T has the mean meanDelayMs() (4.9 ms by default) and the peak-to-peak spread
// jitterMs() (0.6 ms). meanDelayNs() is the "true delay" a synchronisation check compares an
// estimated ΔT with. After the acquisition (acquisition_ms) the image is processed
// (U[processing min, max], one image at a time), and the result packet takes result_latency_ms
// to the controller, which reads it at its next cycle boundary (SensorResult::t_received_ns).
#pragma once

#include <cstddef>

#include "rlw/core/result.hpp"
#include "rlw/core/units.hpp"
#include "rlw/sensor/laser_line_sensor_spec.hpp"

namespace rlw {

/// The delays from trigger to result, ms (thesis 6.5.1). Every range is uniform.
struct EmulatedSensorTiming {
  /// Controller output and the encoder-timing offset the thesis lumps into ΔT; [0, 100] ms.
  double fixed_latency_ms = 2.8;
  /// The trigger packet on the network, uniform in [min, max]; 0 ≤ min ≤ max ≤ 100 ms.
  double network_latency_min_ms = 0.05;
  double network_latency_max_ms = 0.15;
  /// The sensor checks for triggers at this rate on its own clock (seeded phase); [100, 1e6] Hz.
  double poll_rate_hz = 4000.0;
  /// The sensor's clock runs this much faster than the controller's (negative: slower), so that
  /// its poll ticks slide through a trigger grid instead of locking to it; [−1000, 1000] ppm.
  double clock_drift_ppm = 100.0;
  /// From the poll that saw the trigger to the start of the acquisition, uniform in [0, max];
  /// [0, 100] ms.
  double start_jitter_max_ms = 0.25;
  /// The image acquisition; the seam is detected half-way; (0, 100] ms.
  double acquisition_ms = 3.5;
  /// Image processing after the acquisition, uniform in [min, max], one image at a time;
  /// 0 ≤ min ≤ max ≤ 1000 ms.
  double processing_min_ms = 0.5;
  double processing_max_ms = 4.5;
  /// The result packet back to the controller; [0, 100] ms.
  double result_latency_ms = 0.1;
  /// At most this many acquisition starts per second: a start is allowed no earlier than
  /// 1/max_rate_hz after the previous one, less a tolerance of jitterMs() that lets a trigger
  /// stream at exactly max_rate_hz through whatever its jitter (a frame timer policed like a
  /// generic cell-rate algorithm: on average never faster than max_rate_hz); and never before the
  /// previous acquisition has ended. (0, 10000] Hz.
  double max_rate_hz = 200.0;

  /// fixed + mean network + 0.5 / poll rate + start jitter / 2 + acquisition / 2: the mean of
  /// t_S − t_T, ms (4.9 by default).
  double meanDelayMs() const noexcept;
  /// meanDelayMs() in ns, rounded: the true ΔT a synchronisation check compares an estimate with.
  Nanoseconds meanDelayNs() const noexcept;
  /// Sets fixed_latency_ms so that meanDelayMs() is `delay_ms`, the other parts kept (how a check
  /// asks a cell for another delay). kInvalidArgument, nothing changed, when the fixed latency
  /// would leave its range: the message gives the delays that can be made.
  Status setMeanDelayMs(double delay_ms) noexcept;
  /// The peak-to-peak spread of t_S − t_T: network range + 1 / poll rate + start jitter max, ms
  /// (0.6 by default).
  double jitterMs() const noexcept;
  /// The smallest and largest t_S − t_T, ms: fixed + network min + acquisition / 2, and that plus
  /// jitterMs() (to within the clock drift's share of one poll period).
  double minDelayMs() const noexcept;
  double maxDelayMs() const noexcept;

  /// kInvalidArgument naming the first field out of range and the range allowed.
  Status validate() const noexcept;
};

/// Faults of the result packets (each drawn per packet, skipped-trigger replies included).
struct EmulatedSensorFaults {
  /// A lost result is never delivered; [0, 1].
  double loss_fraction = 0.0;
  /// A late result arrives late_extra_ms later than it would have; [0, 1].
  double late_fraction = 0.0;
  /// [0, 10000] ms.
  double late_extra_ms = 20.0;
  /// A reordered result is held back until the next result has arrived and delivered after it
  /// (at most kReorderHoldMs: if no other result comes by then, it arrives alone); [0, 1].
  double reorder_fraction = 0.0;
  /// The sensor PC stops answering: from outage_start_ms (controller time) for outage_ms, and
  /// again every outage_period_ms after that (0: once), no result packet leaves it. Of the results
  /// it makes meanwhile, each is sent late with probability outage_late_fraction (drawn from a
  /// stream of its own, so the other faults' draws stay as they were) — outage_late_ms after the
  /// outage ends, and so after results made since — and is lost otherwise. outage_ms 0: none.
  /// outage_start_ms [0, 1e9], outage_ms [0, 600000], outage_period_ms 0 or more than outage_ms +
  /// outage_late_ms (up to 1e9), outage_late_fraction [0, 1], outage_late_ms [0, 10000].
  double outage_start_ms = 0.0;
  double outage_ms = 0.0;
  double outage_period_ms = 0.0;
  double outage_late_fraction = 0.0;
  double outage_late_ms = 100.0;

  static constexpr double kReorderHoldMs = 50.0;

  Status validate() const noexcept;
};

struct EmulatedSensorConfig {
  LaserLineSensorSpec spec = LaserLineSensorSpec::falldorfS5A();
  EmulatedSensorTiming timing;
  EmulatedSensorFaults faults;
  /// Free-running, the sensor acquires at this rate on its own clock; (0, timing.max_rate_hz], and
  /// its period no shorter than the acquisition.
  double free_running_rate_hz = 200.0;
  /// true: no noise and no quantisation on the features (nor on the profile).
  bool ideal = false;
  /// true: every onsheet result carries the laser-line profile (image_columns_px points across
  /// the scan line; allocates per result, so off by default).
  bool send_profile = false;
  /// Results the sensor's adapter keeps until drained; when full the oldest is dropped and
  /// counted (EmulatedSensorCounters::overflowed). [1, 1e7].
  std::size_t result_capacity = 2000;
  /// Acquisitions whose truth the cell keeps (EmulatedCell::acquisitions()); [1, 1e7].
  std::size_t truth_capacity = 20000;

  /// kInvalidArgument naming the first field out of range and the range allowed.
  Status validate() const noexcept;
};

}  // namespace rlw

// emulated_sensor_config.cpp — the emulated sensor's timing figures and the validation of its
// configuration (rlw/emulator/emulated_sensor_config.hpp).
#include "rlw/emulator/emulated_sensor_config.hpp"

#include <cmath>
#include <string_view>

namespace rlw {
namespace {

// ok when lo ≤ value ≤ hi (NaN fails); otherwise kInvalidArgument naming the field and the range.
Status inRange(std::string_view what, std::string_view field, double value, double lo, double hi,
               std::string_view unit) noexcept {
  if (value >= lo && value <= hi) return {};
  return Error::format(ErrorKind::kInvalidArgument, "{}: {} {} is outside [{}, {}]{}{}", what, field, value,
                       lo, hi, unit.empty() ? "" : " ", unit);
}

constexpr std::string_view kTiming = "sensor timing";
constexpr std::string_view kFaults = "sensor faults";
constexpr std::string_view kSensor = "sensor";

}  // namespace

double EmulatedSensorTiming::meanDelayMs() const noexcept {
  return fixed_latency_ms + 0.5 * (network_latency_min_ms + network_latency_max_ms) +
         0.5 * 1000.0 / poll_rate_hz + 0.5 * start_jitter_max_ms + 0.5 * acquisition_ms;
}

Nanoseconds EmulatedSensorTiming::meanDelayNs() const noexcept { return std::llround(meanDelayMs() * 1e6); }

Status EmulatedSensorTiming::setMeanDelayMs(double delay_ms) noexcept {
  EmulatedSensorTiming changed = *this;
  const double others_ms = meanDelayMs() - fixed_latency_ms;
  changed.fixed_latency_ms = delay_ms - others_ms;
  if (!changed.validate()) {
    return Error::format(ErrorKind::kInvalidArgument,
                         "the emulated sensor's mean delay is its fixed latency (0 to 100 ms) plus {:.3f} ms: a "
                         "delay of {} ms is out of its range",
                         others_ms, delay_ms);
  }
  *this = changed;
  return {};
}

double EmulatedSensorTiming::jitterMs() const noexcept {
  return (network_latency_max_ms - network_latency_min_ms) + 1000.0 / poll_rate_hz + start_jitter_max_ms;
}

double EmulatedSensorTiming::minDelayMs() const noexcept {
  return fixed_latency_ms + network_latency_min_ms + 0.5 * acquisition_ms;
}

double EmulatedSensorTiming::maxDelayMs() const noexcept { return minDelayMs() + jitterMs(); }

Status EmulatedSensorTiming::validate() const noexcept {
  if (Status s = inRange(kTiming, "fixed_latency_ms", fixed_latency_ms, 0.0, 100.0, "ms"); !s) return s;
  if (Status s = inRange(kTiming, "network_latency_min_ms", network_latency_min_ms, 0.0, 100.0, "ms"); !s)
    return s;
  if (Status s = inRange(kTiming, "network_latency_max_ms", network_latency_max_ms, network_latency_min_ms,
                         100.0, "ms (from network_latency_min_ms)");
      !s) {
    return s;
  }
  if (Status s = inRange(kTiming, "poll_rate_hz", poll_rate_hz, 100.0, 1e6, "Hz"); !s) return s;
  if (Status s = inRange(kTiming, "clock_drift_ppm", clock_drift_ppm, -1000.0, 1000.0, "ppm"); !s) return s;
  if (Status s = inRange(kTiming, "start_jitter_max_ms", start_jitter_max_ms, 0.0, 100.0, "ms"); !s) return s;
  if (!(acquisition_ms > 0.0 && acquisition_ms <= 100.0)) {
    return Error::format(ErrorKind::kInvalidArgument, "{}: acquisition_ms {} is outside (0, 100] ms", kTiming,
                         acquisition_ms);
  }
  if (Status s = inRange(kTiming, "processing_min_ms", processing_min_ms, 0.0, 1000.0, "ms"); !s) return s;
  if (Status s = inRange(kTiming, "processing_max_ms", processing_max_ms, processing_min_ms, 1000.0,
                         "ms (from processing_min_ms)");
      !s) {
    return s;
  }
  if (Status s = inRange(kTiming, "result_latency_ms", result_latency_ms, 0.0, 100.0, "ms"); !s) return s;
  if (!(max_rate_hz > 0.0 && max_rate_hz <= 10000.0)) {
    return Error::format(ErrorKind::kInvalidArgument, "{}: max_rate_hz {} is outside (0, 10000] Hz", kTiming,
                         max_rate_hz);
  }
  return {};
}

Status EmulatedSensorFaults::validate() const noexcept {
  if (Status s = inRange(kFaults, "loss_fraction", loss_fraction, 0.0, 1.0, ""); !s) return s;
  if (Status s = inRange(kFaults, "late_fraction", late_fraction, 0.0, 1.0, ""); !s) return s;
  if (Status s = inRange(kFaults, "late_extra_ms", late_extra_ms, 0.0, 10000.0, "ms"); !s) return s;
  if (Status s = inRange(kFaults, "reorder_fraction", reorder_fraction, 0.0, 1.0, ""); !s) return s;
  if (Status s = inRange(kFaults, "outage_start_ms", outage_start_ms, 0.0, 1e9, "ms"); !s) return s;
  if (Status s = inRange(kFaults, "outage_ms", outage_ms, 0.0, 600000.0, "ms"); !s) return s;
  if (Status s = inRange(kFaults, "outage_late_fraction", outage_late_fraction, 0.0, 1.0, ""); !s) return s;
  if (Status s = inRange(kFaults, "outage_late_ms", outage_late_ms, 0.0, 10000.0, "ms"); !s) return s;
  if (Status s = inRange(kFaults, "outage_period_ms", outage_period_ms, 0.0, 1e9, "ms"); !s) return s;
  if (outage_period_ms > 0.0 && outage_period_ms <= outage_ms + outage_late_ms) {
    return Error::format(ErrorKind::kInvalidArgument,
                         "{}: outage_period_ms {} must be 0 (one outage) or more than outage_ms + outage_late_ms "
                         "({} ms): an outage's late results come before the next outage",
                         kFaults, outage_period_ms, outage_ms + outage_late_ms);
  }
  return {};
}

Status EmulatedSensorConfig::validate() const noexcept {
  if (Status s = spec.validate(); !s) {
    return Error::format(ErrorKind::kInvalidArgument, "{}: spec: {}", kSensor, s.error().message());
  }
  if (Status s = timing.validate(); !s) return s;
  if (Status s = faults.validate(); !s) return s;
  if (!(free_running_rate_hz > 0.0 && free_running_rate_hz <= timing.max_rate_hz)) {
    return Error::format(ErrorKind::kInvalidArgument,
                         "{}: free_running_rate_hz {} is outside (0, {}] Hz (up to timing.max_rate_hz)",
                         kSensor, free_running_rate_hz, timing.max_rate_hz);
  }
  // The frame period on the controller's clock: the sensor's clock runs clock_drift_ppm fast.
  const double clock_rate = 1.0 + timing.clock_drift_ppm * 1e-6;
  if (1000.0 / free_running_rate_hz / clock_rate < timing.acquisition_ms) {
    return Error::format(
        ErrorKind::kInvalidArgument,
        "{}: free_running_rate_hz {} gives a period of {:.6g} ms on the controller's clock, shorter than the "
        "acquisition of {} ms; at most {:.6g} Hz is allowed",
        kSensor, free_running_rate_hz, 1000.0 / free_running_rate_hz / clock_rate, timing.acquisition_ms,
        1000.0 / timing.acquisition_ms / clock_rate);
  }
  if (result_capacity < 1 || result_capacity > 10'000'000) {
    return Error::format(ErrorKind::kInvalidArgument, "{}: result_capacity {} is outside [1, 10000000]",
                         kSensor, result_capacity);
  }
  if (truth_capacity < 1 || truth_capacity > 10'000'000) {
    return Error::format(ErrorKind::kInvalidArgument, "{}: truth_capacity {} is outside [1, 10000000]",
                         kSensor, truth_capacity);
  }
  return {};
}

}  // namespace rlw

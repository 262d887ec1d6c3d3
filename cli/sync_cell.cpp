// sync_cell.cpp — the emulated cell of the sync commands (sync_cell.hpp).
#include "sync_cell.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include <fmt/format.h>

#include "rlw/remote/udp_trigger_input.hpp"
#include "rlw/remote/udp_trigger_output.hpp"

namespace rlw::cli {
namespace {

// The two ends of --trigger-path udp.
struct TriggerLink {
  std::unique_ptr<remote::UdpTriggerOutput> output;
  std::unique_ptr<remote::UdpTriggerInput> input;
};

}  // namespace

SyncCellOptions syncCellOptions(const Arguments& args) {
  SyncCellOptions out;
  if (args.has("delay-ms")) out.delay_ms = args.number("delay-ms");
  if (args.has("jitter-ms")) out.jitter_ms = args.number("jitter-ms");
  if (args.spec("loss") != nullptr) out.loss_fraction = args.number("loss");
  out.seed = args.integer("seed");
  if (args.spec("trigger-path") != nullptr) out.trigger_udp = args.value("trigger-path").value_or("cell") == "udp";
  if (args.spec("time") != nullptr) out.realtime = args.value("time").value_or("lockstep") == "realtime";
  return out;
}

Status checkTriggerPath(std::string_view name) {
  if (name == "cell" || name == "udp") return {};
  return Error::format(ErrorKind::kInvalidArgument, "unknown trigger path '{}': give cell or udp", name);
}

Status checkSyncTime(std::string_view name) {
  if (name == "lockstep" || name == "realtime") return {};
  return Error::format(ErrorKind::kInvalidArgument, "unknown time mode '{}': give lockstep or realtime", name);
}

Result<EmulatedSensorTiming> syncTiming(const SyncCellOptions& options) {
  EmulatedSensorTiming timing;
  const double mean_ms = options.delay_ms.value_or(timing.meanDelayMs());
  if (options.jitter_ms) {
    const double scale = *options.jitter_ms / timing.jitterMs();
    timing.network_latency_min_ms *= scale;
    timing.network_latency_max_ms *= scale;
    timing.poll_rate_hz /= scale;
    timing.start_jitter_max_ms *= scale;
    // The sensor's clock drifts so that its polls slide through the trigger grid (a 200 Hz grid is
    // a whole number of poll periods): the drift scales with the poll period, so that over a run
    // the polls slide through as large a part of their period as at the default (up to the
    // emulator's 1000 ppm).
    timing.clock_drift_ppm = std::clamp(timing.clock_drift_ppm * scale, -1000.0, 1000.0);
  }
  timing.fixed_latency_ms += mean_ms - timing.meanDelayMs();
  if (timing.fixed_latency_ms < 0.0 && timing.fixed_latency_ms > -1e-9) timing.fixed_latency_ms = 0.0;  // rounding
  if (timing.fixed_latency_ms < 0.0) {
    return Error::format(
        ErrorKind::kInvalidArgument,
        "--delay-ms {:g} and --jitter-ms {:g} conflict: the fixed latency would be {:.3f} ms; with that "
        "jitter the delay must be at least {:.3f} ms (half the acquisition and the jitter sources' mean)",
        mean_ms, timing.jitterMs(), timing.fixed_latency_ms, mean_ms - timing.fixed_latency_ms);
  }
  if (const Status valid = timing.validate(); !valid) {
    return Error::format(ErrorKind::kInvalidArgument, "--delay-ms {:g}, --jitter-ms {:g}: {}", mean_ms,
                         options.jitter_ms.value_or(EmulatedSensorTiming{}.jitterMs()),
                         valid.error().message());
  }
  return timing;
}

Result<SyncCell> makeSyncCell(const SyncCellOptions& options) {
  const Result<EmulatedSensorTiming> timing = syncTiming(options);
  if (!timing.ok()) return timing.error();
  EmulatedCellConfig config = EmulatedCellConfig::defaults();
  config.seed = options.seed;
  config.sensor.timing = *timing;
  config.time_scale = options.realtime ? 1.0 : 0.0;
  const Result<EmulatedTestCell> made = EmulatedTestCell::create(config, {std::nullopt, options.loss_fraction});
  if (!made.ok()) return made.error();
  Result<conformance::CellUnderTest> under_test = conformance::emulatedCellUnderTest(*made);
  if (!under_test.ok()) return under_test.error();
  std::shared_ptr<TriggerLink> link;
  if (options.trigger_udp) {
    link = std::make_shared<TriggerLink>();
    Result<std::unique_ptr<remote::UdpTriggerInput>> input = remote::UdpTriggerInput::open("127.0.0.1", 0);
    if (!input.ok()) return input.error();
    link->input = std::move(*input);
    Result<std::unique_ptr<remote::UdpTriggerOutput>> output =
        remote::UdpTriggerOutput::open(fmt::format("127.0.0.1:{}", link->input->port()));
    if (!output.ok()) return output.error();
    link->output = std::move(*output);
    made->cell().routeTriggers(*link->output, *link->input);
  }
  return SyncCell{link, made->shared(), std::move(*under_test)};
}

int syncPeriods(double frequency_hz) {
  // Clamped before the conversion: no frequency, however absurd, overflows the int.
  return static_cast<int>(std::clamp(std::round(4.0 * frequency_hz), 3.0, 1000.0));
}

SineExperimentSettings syncExperimentSettings(double frequency_hz, double amplitude_mm, SensorMode mode) {
  SineExperimentSettings settings = conformance::syncSettings(mode);
  settings.move.frequency_hz = frequency_hz;
  settings.move.amplitude_mm = amplitude_mm;
  settings.move.periods = syncPeriods(frequency_hz);
  return settings;
}

double trueDelayMs(const SyncCell& cell, const conformance::SyncRun& run) {
  if (run.settings.sensor_mode == SensorMode::kTriggered) {
    return outputMs(cell.cell->config().sensor.timing.meanDelayNs());
  }
  // Free-running: the images of this run, by the index their results carry (the latest of each).
  std::unordered_map<std::uint64_t, Nanoseconds> images;
  for (const AcquisitionTruth& a : cell.cell->acquisitions()) images[a.trigger_index] = a.t_acquisition_ns;
  double sum_ms = 0.0;
  std::size_t n = 0;
  for (const SensorResult& r : run.record.results) {
    const auto it = images.find(r.trigger_index);
    if (!r.features.onsheet || it == images.end()) continue;
    sum_ms += nsToMilliseconds(it->second - r.t_received_ns);
    ++n;
  }
  return n == 0 ? std::nan("") : sum_ms / static_cast<double>(n);
}

}  // namespace rlw::cli

// sim_sync_command.cpp — `rlw sim sync`: the sine experiment of thesis 6.5.2 on the emulated cell
// (docs/sync.md): the delay ΔT found by the MSE minimum against the truth, and the residual of the
// seam synchronised with it (fig. 6.15).
#include <algorithm>
#include <cmath>
#include <string>

#include "command.hpp"
#include "json_writer.hpp"
#include "rlw/conformance/sync_run.hpp"
#include "sync_cell.hpp"
#include "trigger_link_output.hpp"

namespace rlw::cli {
namespace sim_sync_command {

constexpr std::string_view kWords = "sim sync";

constexpr OptionSpec kOptions[] = {
    kDelayOption,
    kJitterOption,
    OptionSpec::number("freq-hz", "the sine's frequency")
        .within(kSineFrequencyRange, "Hz", kSineFrequencyWhy)
        .byDefault("1.5"),
    OptionSpec::number("amplitude-mm", "the sine's amplitude along y_S")
        .within(Range::closed(0.001, 7.0), "mm",
                "from the encoders' resolution at the sensor (1 µrad at about 1 m) to half the 14 mm scan line")
        .byDefault("2"),
    kLossOption,
    OptionSpec::number("trigger-rate-hz", "the controller's trigger rate")
        .within(Range::closed(10.0, 200.0), "Hz",
                "at least 40 results in the sine's 4 s; at most the Falldorf sensor's 200 frames a second")
        .byDefault("200"),
    OptionSpec::seed("seed of the emulated cell"),
    OptionSpec::flag("free-running", "the sensor runs free; results are stamped with their arrival time"),
    kTriggerPathOption,
    kSyncTimeOption,
    OptionSpec::flag("json", "JSON output (the only form; accepted for scripts)"),
};

// The delay the images really had, t_S − t_T over the cell's images of the run: its mean, spread
// and peak-to-peak (ms), and what the triggers met on a routed link.
void writeRealised(JsonWriter& w, const SyncCell& cell, const SyncCellOptions& options) {
  w.key("time").value(options.realtime ? "realtime" : "lockstep");
  w.key("trigger_path").value(options.trigger_udp ? "udp" : "cell");
  writeRealisedDelay(w, cell.cell->acquisitions());
  if (options.trigger_udp) writeTriggerLink(w, cell.cell->triggerRouteCounters(), options.realtime);
}

int run(const Arguments& args, Io& io) {
  const SyncCellOptions options = syncCellOptions(args);
  Result<SyncCell> cell = makeSyncCell(options);
  if (!cell.ok()) {
    // The timing is refused when --delay-ms and --jitter-ms do not go together: the command line.
    return cell.error().kind() == ErrorKind::kInvalidArgument ? reportUsageError(io, kWords, cell.error())
                                                              : reportError(io, kWords, cell.error());
  }
  const SensorMode mode = args.has("free-running") ? SensorMode::kFreeRunning : SensorMode::kTriggered;
  SineExperimentSettings settings = syncExperimentSettings(args.number("freq-hz"), args.number("amplitude-mm"), mode);
  settings.trigger_rate_hz = args.number("trigger-rate-hz");
  const Result<conformance::SyncRun> sync = conformance::runSync(cell->under_test, settings);
  if (!sync.ok()) return reportError(io, kWords, sync.error());
  const SineExperimentAnalysis& a = sync->analysis;
  JsonWriter w;
  w.beginObject();
  w.key("true_delay_ms").value(trueDelayMs(*cell, *sync));
  w.key("estimated_delay_ms").value(outputMs(a.delay.delay_ns));
  w.key("delay_standard_error_ms").value(outputMs(a.delay.standard_error_ns));
  w.key("mse_depth_to_noise").value(a.delay.depthToNoise());
  w.key("residual_max_um").value(a.residual_max_um);
  w.key("residual_rms_um").value(a.residual_rms_um);
  w.key("results").value(static_cast<std::uint64_t>(a.results));
  w.key("dropped").value(static_cast<std::uint64_t>(a.dropped));
  if (options.trigger_udp || options.realtime) writeRealised(w, *cell, options);
  w.endObject();
  printLine(io, w.str());
  return kExitOk;
}

}  // namespace sim_sync_command

const Command kSimSyncCommand = {
    "sim sync",
    "the sine experiment of thesis 6.5.2 on the emulated cell: sync delay and residual",
    "rlw sim sync [--delay-ms D] [--jitter-ms J] [--freq-hz F] [--amplitude-mm A] [--loss FRACTION]\n"
    "             [--trigger-rate-hz R] [--seed N] [--free-running] [--trigger-path cell|udp]\n"
    "             [--time lockstep|realtime] [--json]",
    "Runs the synchronisation experiment of thesis 6.5.2 on the emulated RX90 cell (docs/sync.md):\n"
    "the sensor tool rests over the middle of the line seam, then oscillates along y_S, A sin(2 pi F t)\n"
    "for 4 s (at least 3 periods), while the controller triggers the sensor at 200 Hz (--trigger-rate-hz).\n"
    "The delay dT\n"
    "is the minimum of the MSE between the sensor's and the robot's displacement (eq. 6.28-6.29) on\n"
    "a 0.2 ms grid, refined by a parabola; the results are then synchronised with it (eq. 6.26-6.27,\n"
    "6.1), and the residual is the spread of the seam points across the seam (fig. 6.15). Prints\n"
    "  {\"true_delay_ms\":..,\"estimated_delay_ms\":..,\"delay_standard_error_ms\":..,\"mse_depth_to_noise\":..,\n"
    "   \"residual_max_um\":..,\"residual_rms_um\":..,\"results\":N,\"dropped\":N}\n"
    "delay_standard_error_ms is how sure the estimate is, from the noise at the MSE minimum and its\n"
    "curvature; mse_depth_to_noise how far the MSE rises over the search against its minimum. An\n"
    "estimate below the stated confidence (fewer than 32 results, a depth below 1, a standard error\n"
    "above 0.2 ms) is refused, exit 1, rather than printed (docs/sync.md).\n"
    "true_delay_ms is the emulated sensor's mean delay; results the sensor results received, dropped\n"
    "those not placed (off-sheet, skipped, unknown trigger). --delay-ms sets the mean delay through\n"
    "the fixed latency; --jitter-ms scales the network, poll and start jitter together to that\n"
    "peak-to-peak spread (and the sensor clock's drift with the poll period), keeping the mean.\n"
    "--free-running: the sensor acquires at its own 200 Hz and\n"
    "results carry their arrival time only; dT is then the (negative) offset from arrival to image,\n"
    "true_delay_ms its true mean, and the residual shows what running without triggers costs.\n"
    "--trigger-path udp: every trigger travels as a UDP datagram through a socket on 127.0.0.1 from the\n"
    "controller's cycle to the sensor PC (in lockstep the emulated network still times it: the same\n"
    "numbers). --time realtime: the cell follows the wall clock; with udp a trigger then reaches the\n"
    "sensor PC when its datagram is read (docs/sync.md, \"The trigger on a real socket\"). Either adds\n"
    "  \"time\",\"trigger_path\",\"images\",\"realised_delay_ms\",\"realised_delay_sd_ms\",\"realised_jitter_ms\"\n"
    "(t_S - t_T of the images, from the emulator's truth) and with udp \"trigger_link\":{\"sent\",\"received\",\n"
    "\"missing\"} (realtime: and {mean_ms,sd_ms,min_ms,max_ms} of the latency from t_T to the datagram's\n"
    "reading, of the cycle's lateness in sending it, and of the link from the cycle to the reading).\n"
    "Errors: a bad option exits 2; a sine the robot cannot follow, or an estimate not sure enough, exits\n"
    "1. At most 30 s of the cell's time (3 periods at 0.1 Hz): 0.7 s in the release build.",
    sim_sync_command::kOptions,
    sim_sync_command::run};

}  // namespace rlw::cli

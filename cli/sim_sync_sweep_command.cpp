// sim_sync_sweep_command.cpp — `rlw sim sync-sweep`: the delay ΔT found by the sine experiment of
// thesis 6.5.2 at frequencies from 0.1 to 10 Hz on the emulated cell, after thesis figure 6.14:
// flat from 1 to 4 Hz, shifted at high frequency by the links' elasticity, noisy at low frequency
// where a phase shift of a few milliseconds hardly shows (docs/sync.md). The emulator's passive
// links lag their encoders, so its delay falls at high frequency where the thesis' rose.
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "command.hpp"
#include "rlw/core/printable_text.hpp"
#include "json_writer.hpp"
#include "rlw/conformance/sync_run.hpp"
#include "rlw/io/svg_plot.hpp"
#include "sync_cell.hpp"

namespace rlw::cli {
namespace sim_sync_sweep_command {

constexpr std::string_view kWords = "sim sync-sweep";

constexpr double kAmplitudeMm = 2.0;
/// Where the arm cannot follow the amplitude (its joint acceleration limits), it is lowered by this
/// factor until it can, down to the smallest amplitude `rlw sim sync` accepts (the encoders'
/// resolution at the sensor): at most 35 tries, each refused at planning, before the motion.
constexpr double kLowering = 0.8;
constexpr double kMinAmplitudeMm = 0.001;

constexpr OptionSpec kOptions[] = {
    OptionSpec::numbers("frequencies-hz", "the frequencies, comma-separated: up to 16, each up to 30 s of the cell's time",
                        1, 16)
        .within(kSineFrequencyRange, "Hz", kSineFrequencyWhy)
        .byDefault("0.1,0.2,0.5,1,1.5,2,3,4,5,6,8,10"),
    kDelayOption,
    kJitterOption,
    kLossOption,
    OptionSpec::seed("seed of the emulated cell"),
    OptionSpec::outputFile("svg", "also plot the delay against the frequency (thesis fig. 6.14) to this SVG file"),
    OptionSpec::flag("json", "JSON output (the only form; accepted for scripts)"),
};

struct SweepPoint {
  double frequency_hz = 0.0;
  double amplitude_mm = 0.0;
  int periods = 0;
  std::optional<Error> error;  ///< the frequency failed: no figures
  double estimated_delay_ms = 0.0;
  double standard_error_ms = 0.0;
  double residual_max_um = 0.0;
  double residual_rms_um = 0.0;
};

Result<std::string> plotOf(const std::vector<SweepPoint>& points, double true_delay_ms,
                           const JointElasticityConfig& elasticity) {
  PlotSeries found{"estimated delay (ms)", {}, {}, true};
  for (const SweepPoint& p : points) {
    if (p.error) continue;
    found.x.push_back(p.frequency_hz);
    found.y.push_back(p.estimated_delay_ms);
  }
  PlotSeries truth{"true delay (ms)", {}, {}, false};
  PlotSeries model{"true delay - link lag (ms)", {}, {}, false};
  double lo = points.front().frequency_hz;
  double hi = lo;
  for (const SweepPoint& p : points) {
    lo = std::min(lo, p.frequency_hz);
    hi = std::max(hi, p.frequency_hz);
  }
  constexpr int kSteps = 60;
  for (int i = 0; i <= kSteps; ++i) {
    const double f = lo * std::pow(hi / lo, static_cast<double>(i) / kSteps);
    truth.x.push_back(f);
    truth.y.push_back(true_delay_ms);
    model.x.push_back(f);
    model.y.push_back(true_delay_ms + elasticity.sineDelayShiftMs(f));
  }
  PlotSpec plot;
  plot.title = "rlw sim sync-sweep: the delay found against the sine frequency (thesis fig. 6.14)";
  plot.x_label = "sine frequency (Hz)";
  plot.y_label = "delay (ms)";
  plot.series = {std::move(found), std::move(truth), std::move(model)};
  plot.log_x = true;
  return renderSvg(plot);
}

int run(const Arguments& args, Io& io) {
  const std::vector<double> sweep = args.numbers("frequencies-hz");
  const SyncCellOptions options = syncCellOptions(args);
  Result<SyncCell> cell = makeSyncCell(options);
  if (!cell.ok()) {
    // The timing is refused when --delay-ms and --jitter-ms do not go together: the command line.
    return cell.error().kind() == ErrorKind::kInvalidArgument ? reportUsageError(io, kWords, cell.error())
                                                              : reportError(io, kWords, cell.error());
  }
  const double true_delay_ms = outputMs(cell->cell->config().sensor.timing.meanDelayNs());
  const JointElasticityConfig elasticity = cell->cell->config().elasticity;
  std::vector<SweepPoint> points;
  std::size_t failed = 0;
  for (std::size_t i = 0; i < sweep.size(); ++i) {
    const double f = sweep[i];
    SweepPoint point;
    point.frequency_hz = f;
    point.amplitude_mm = kAmplitudeMm;
    point.periods = syncPeriods(f);
    io.err << fmt::format("rlw {}: {} of {}: {:g} Hz, {} periods ...", kWords, i + 1, sweep.size(), f, point.periods)
           << std::flush;
    Result<conformance::SyncRun> sync = Error(ErrorKind::kInternal, "not run");
    for (;;) {
      sync = conformance::runSync(cell->under_test,
                                  syncExperimentSettings(f, point.amplitude_mm, SensorMode::kTriggered));
      if (sync.ok() || sync.error().kind() != ErrorKind::kJointLimit ||
          point.amplitude_mm * kLowering < kMinAmplitudeMm) {
        break;
      }
      point.amplitude_mm *= kLowering;
    }
    if (sync.ok()) {
      const SineExperimentAnalysis& a = sync->analysis;
      point.estimated_delay_ms = outputMs(a.delay.delay_ns);
      point.standard_error_ms = outputMs(a.delay.standard_error_ns);
      point.residual_max_um = a.residual_max_um;
      point.residual_rms_um = a.residual_rms_um;
      io.err << fmt::format(" {:.3g} mm: delay {:.3f} ms\n", point.amplitude_mm, point.estimated_delay_ms);
    } else {
      // This frequency failed; the others stand, and the run says so in its exit code.
      point.error = sync.error();
      ++failed;
      io.err << fmt::format(" {:.3g} mm: failed: {}\n", point.amplitude_mm, printableText(sync.error().describe()));
    }
    points.push_back(std::move(point));
  }
  if (args.has("svg") && failed < points.size()) {
    const Result<std::string> svg = plotOf(points, true_delay_ms, elasticity);
    if (!svg.ok()) return reportError(io, kWords, svg.error());
    if (const Status written = writeOutputFile(args, "svg", *svg); !written) {
      return reportError(io, kWords, written.error());
    }
  }
  JsonWriter w;
  w.beginObject();
  w.key("true_delay_ms").value(true_delay_ms);
  w.key("seed").value(options.seed);
  w.key("points").beginArray();
  for (const SweepPoint& p : points) {
    w.beginObject();
    w.key("frequency_hz").value(p.frequency_hz);
    w.key("amplitude_mm").value(p.amplitude_mm);
    w.key("periods").value(p.periods);
    if (p.error) {
      w.key("error").beginObject();
      w.key("kind").value(toString(p.error->kind()));
      w.key("message").value(p.error->message());
      w.endObject();
    } else {
      w.key("estimated_delay_ms").value(p.estimated_delay_ms);
      w.key("delay_standard_error_ms").value(p.standard_error_ms);
      w.key("link_shift_ms").value(elasticity.sineDelayShiftMs(p.frequency_hz));
      w.key("residual_max_um").value(p.residual_max_um);
      w.key("residual_rms_um").value(p.residual_rms_um);
    }
    w.endObject();
  }
  w.endArray();
  w.endObject();
  printLine(io, w.str());
  if (failed > 0) {
    return reportError(io, kWords,
                       Error::format(ErrorKind::kInconclusive,
                                     "{} of the {} frequencies failed (their points carry the error); the others "
                                     "are printed{}",
                                     failed, points.size(), args.has("svg") && failed < points.size() ? " and plotted" : ""));
  }
  return kExitOk;
}

}  // namespace sim_sync_sweep_command

const Command kSimSyncSweepCommand = {
    "sim sync-sweep",
    "the sync delay found at 0.1 to 10 Hz on the emulated cell (thesis fig. 6.14)",
    "rlw sim sync-sweep [--frequencies-hz F1,F2,...] [--delay-ms D] [--jitter-ms J] [--loss FRACTION]\n"
    "                   [--seed N] [--svg FILE] [--json]",
    "Runs the sine experiment of `rlw sim sync` (2 mm along y_S, 4 s or at least 3 periods) at each\n"
    "frequency, one after the other on one emulated RX90 cell with the timing and loss of `rlw sim sync`\n"
    "(--delay-ms, --jitter-ms, --loss; the defaults otherwise); where the arm\n"
    "cannot follow 2 mm (its joint acceleration limits, from about 10 Hz) the amplitude is lowered by\n"
    "20 % until it can (down to 1 µm, the smallest --amplitude-mm of `rlw sim sync`). Prints\n"
    "  {\"true_delay_ms\":..,\"seed\":N,\"points\":[{\"frequency_hz\":..,\"amplitude_mm\":..,\"periods\":..,\n"
    "   \"estimated_delay_ms\":..,\"delay_standard_error_ms\":..,\"link_shift_ms\":..,\"residual_max_um\":..,\n"
    "   \"residual_rms_um\":..},..]}\n"
    "A frequency that fails (the arm cannot follow even 1 µm; the estimate is not sure enough) has\n"
    "{\"frequency_hz\",\"amplitude_mm\",\"periods\",\"error\":{\"kind\",\"message\"}} instead of figures; the\n"
    "others are kept, printed and plotted, and the exit code is 1.\n"
    "link_shift_ms is what the emulator's elastic links predict for the delay found: the encoders\n"
    "measure the motors, the sensor rides on the links, which lag them, so the delay found is the\n"
    "true delay minus that lag (docs/emulator.md, \"Joint elasticity\"): flat from 1 to 4 Hz, falling\n"
    "above (thesis fig. 6.14 shows it rising), noisy at low frequency. Progress, one line per\n"
    "frequency, goes to standard error. --svg writes the delays against the frequency (log scale)\n"
    "with the true delay and the true delay plus the link shift. docs/sync.md. Each frequency takes\n"
    "up to 30 s of the cell's time (0.1 Hz: 0.3 s in the release build, 16 of them 4.3 s); the default\n"
    "sweep 0.7 s (about 4 s under the sanitizers).",
    sim_sync_sweep_command::kOptions,
    sim_sync_sweep_command::run};

}  // namespace rlw::cli

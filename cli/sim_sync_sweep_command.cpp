// sim_sync_sweep_command.cpp — `rlw sim sync-sweep`: the delay ΔT found by the sine experiment of
// thesis 6.5.2 at frequencies from 0.1 to 10 Hz on the emulated cell, after thesis figure 6.14:
// flat from 1 to 4 Hz, shifted at high frequency by the links' elasticity, noisy at low frequency
// where a phase shift of a few milliseconds hardly shows (docs/sync.md). The emulator's passive
// links lag their encoders, so its delay falls at high frequency where the thesis' rose.
#include <cmath>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "command.hpp"
#include "json_writer.hpp"
#include "rlw/conformance/sync_run.hpp"
#include "svg_plot.hpp"
#include "sync_cell.hpp"

namespace rlw::cli {
namespace sim_sync_sweep_command {

constexpr std::string_view kWords = "sim sync-sweep";

constexpr double kDefaultFrequenciesHz[] = {0.1, 0.2, 0.5, 1.0, 1.5, 2.0, 3.0, 4.0, 5.0, 6.0, 8.0, 10.0};
constexpr double kAmplitudeMm = 2.0;
/// Where the arm cannot follow the amplitude (its joint acceleration limits), it is lowered by this
/// factor until it can, at most kMaxLowerings times.
constexpr double kLowering = 0.8;
constexpr int kMaxLowerings = 10;

constexpr OptionSpec kOptions[] = {
    {"frequencies-hz", true,
     "the frequencies, comma-separated, each in (0, 50] Hz (default 0.1,0.2,0.5,1,1.5,2,3,4,5,6,8,10)"},
    {"seed", true, "seed of the emulated cell (default 1)"},
    {"svg", true, "also plot the delay against the frequency (thesis fig. 6.14) to this SVG file"},
    {"json", false, "JSON output (the only form; accepted for scripts)"},
};

struct SweepPoint {
  double frequency_hz = 0.0;
  double amplitude_mm = 0.0;
  int periods = 0;
  double estimated_delay_ms = 0.0;
  double residual_max_um = 0.0;
  double residual_rms_um = 0.0;
};

Result<std::vector<double>> frequencies(const Arguments& args) {
  const auto text = args.value("frequencies-hz");
  if (!text) return std::vector<double>(std::begin(kDefaultFrequenciesHz), std::end(kDefaultFrequenciesHz));
  std::vector<double> out;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = text->find(',', start);
    const std::string item =
        text->substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    const Result<std::vector<double>> v = parseNumberList(item, 1, "--frequencies-hz");
    if (!v.ok()) return v.error();
    if (!((*v)[0] > 0.0 && (*v)[0] <= 50.0)) {
      return Error::format(ErrorKind::kInvalidArgument, "--frequencies-hz: {} is outside (0, 50] Hz",
                           (*v)[0]);
    }
    out.push_back((*v)[0]);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

Status writePlot(const std::string& path, const std::vector<SweepPoint>& points, double true_delay_ms,
                 const JointElasticityConfig& elasticity) {
  PlotSeries found{"estimated delay (ms)", {}, {}, true};
  for (const SweepPoint& p : points) {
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
  return writeSvg(path, plot);
}

int run(const Arguments& args, Io& io) {
  const Result<std::vector<double>> sweep = frequencies(args);
  if (!sweep.ok()) return reportError(io, kWords, sweep.error(), true);
  const Result<SyncCellOptions> options = syncCellOptions(args);
  if (!options.ok()) return reportError(io, kWords, options.error(), true);
  Result<SyncCell> cell = makeSyncCell(*options);
  if (!cell.ok()) return reportError(io, kWords, cell.error());
  const double true_delay_ms = outputMs(cell->cell->config().sensor.timing.meanDelayNs());
  const JointElasticityConfig elasticity = cell->cell->config().elasticity;
  std::vector<SweepPoint> points;
  for (std::size_t i = 0; i < sweep->size(); ++i) {
    const double f = (*sweep)[i];
    double amplitude_mm = kAmplitudeMm;
    io.err << fmt::format("rlw {}: {} of {}: {:g} Hz, {} periods ...", kWords, i + 1, sweep->size(), f,
                          syncPeriods(f))
           << std::flush;
    Result<conformance::SyncRun> sync = Error(ErrorKind::kInternal, "not run");
    for (int lowered = 0;; ++lowered) {
      sync = conformance::runSync(cell->under_test,
                                  syncExperimentSettings(f, amplitude_mm, SensorMode::kTriggered));
      if (sync.ok() || sync.error().kind() != ErrorKind::kJointLimit || lowered == kMaxLowerings) break;
      amplitude_mm *= kLowering;
    }
    if (!sync.ok()) {
      io.err << '\n';
      return reportError(io, kWords, sync.error());
    }
    const SineExperimentAnalysis& a = sync->analysis;
    points.push_back({f, amplitude_mm, sync->settings.move.periods, outputMs(a.delay.delay_ns),
                      a.residual_max_um, a.residual_rms_um});
    io.err << fmt::format(" {:.3g} mm: delay {:.3f} ms\n", amplitude_mm, points.back().estimated_delay_ms);
  }
  if (const auto svg = args.value("svg")) {
    if (const Status written = writePlot(*svg, points, true_delay_ms, elasticity); !written) {
      return reportError(io, kWords, written.error());
    }
  }
  JsonWriter w;
  w.beginObject();
  w.key("true_delay_ms").value(true_delay_ms);
  w.key("seed").value(options->seed);
  w.key("points").beginArray();
  for (const SweepPoint& p : points) {
    w.beginObject();
    w.key("frequency_hz").value(p.frequency_hz);
    w.key("amplitude_mm").value(p.amplitude_mm);
    w.key("periods").value(p.periods);
    w.key("estimated_delay_ms").value(p.estimated_delay_ms);
    w.key("link_shift_ms").value(elasticity.sineDelayShiftMs(p.frequency_hz));
    w.key("residual_max_um").value(p.residual_max_um);
    w.key("residual_rms_um").value(p.residual_rms_um);
    w.endObject();
  }
  w.endArray();
  w.endObject();
  io.out << w.str() << '\n';
  return kExitOk;
}

}  // namespace sim_sync_sweep_command

const Command kSimSyncSweepCommand = {
    "sim sync-sweep",
    "the sync delay found at 0.1 to 10 Hz on the emulated cell (thesis fig. 6.14)",
    "rlw sim sync-sweep [--frequencies-hz F1,F2,...] [--seed N] [--svg FILE] [--json]",
    "Runs the sine experiment of `rlw sim sync` (2 mm along y_S, 4 s or at least 3 periods) at each\n"
    "frequency, one after the other on one emulated RX90 cell with the default timing; where the arm\n"
    "cannot follow 2 mm (its joint acceleration limits, from about 10 Hz) the amplitude is lowered by\n"
    "20 % until it can. Prints\n"
    "  "
    "{\"true_delay_ms\":..,\"seed\":N,\"points\":[{\"frequency_hz\":..,\"amplitude_mm\":..,\"periods\":..,\n"
    "   \"estimated_delay_ms\":..,\"link_shift_ms\":..,\"residual_max_um\":..,\"residual_rms_um\":..},..]}\n"
    "link_shift_ms is what the emulator's elastic links predict for the delay found: the encoders\n"
    "measure the motors, the sensor rides on the links, which lag them, so the delay found is the\n"
    "true delay minus that lag (docs/emulator.md, \"Joint elasticity\"): flat from 1 to 4 Hz, falling\n"
    "above (thesis fig. 6.14 shows it rising), noisy at low frequency. Progress, one line per\n"
    "frequency, goes to standard error. --svg writes the delays against the frequency (log scale)\n"
    "with the true delay and the true delay plus the link shift. docs/sync.md.",
    sim_sync_sweep_command::kOptions,
    sim_sync_sweep_command::run};

}  // namespace rlw::cli

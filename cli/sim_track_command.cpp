// sim_track_command.cpp — `rlw sim track`: real-time teaching then welding, or real-time tracking,
// of a standard seam on the emulated cell (thesis 6.6.6; rlw/emulator/tracking_experiment.hpp),
// scored by the weld record against the true seam; optionally the weld record as CSV and the errors
// along the seam as SVG (docs/tracking.md).
#include <iterator>
#include <string>

#include <fmt/format.h>

#include "command.hpp"
#include "json_writer.hpp"
#include "tracking_output.hpp"
#include "weld_output.hpp"
#include "rlw/emulator/tracking_experiment.hpp"
#include "rlw/io/svg_plot.hpp"
#include "rlw/sync/synchroniser.hpp"

namespace rlw::cli {
namespace sim_track_command {

constexpr std::string_view kWords = "sim track";

constexpr OptionSpec kOptions[] = {
    OptionSpec::text("seam", "line, corner or curved-sine (thesis 6.6.6)", checkWith<trackingSeamFromName>).mandatory(),
    OptionSpec::text("mode", "realtime-teach (teach along the nominal, then weld) or realtime-track",
                     checkWith<trackingModeFromName>)
        .mandatory(),
    OptionSpec::text("robot-errors", "none, encoder-offsets, arm-lengths or link-angles", checkWith<robotErrorsFromName>)
        .byDefault("none"),
    OptionSpec::flag("compensate", "the controller's first-order IGM correction with an identified model (thesis 7.2)"),
    OptionSpec::seed("seed of the emulated cell and of its actual robot model"),
    OptionSpec::outputFile("csv", "also write the weld record, one row per 4 ms the laser fired, to this file"),
    OptionSpec::outputFile("svg", "also plot the lateral and focal error along the seam to this SVG file"),
    OptionSpec::flag("json", "JSON output (the only form; accepted for scripts)"),
};

std::string csvOf(const WeldScore& score) {
  std::string out =
      "t_s,seam_at_mm,seam_x_mm,seam_y_mm,seam_z_mm,focal_x_mm,focal_y_mm,focal_z_mm,lateral_mm,focal_mm,on_seam\n";
  const Nanoseconds t0 = score.along.empty() ? 0 : score.along.front().t_ns;
  for (const WeldScoreSample& s : score.along) {
    fmt::format_to(std::back_inserter(out), "{},{},{},{},{},{},{},{},{},{},{}\n", nsToSeconds(s.t_ns - t0),
                   s.seam_at_mm, s.seam_point_mm.x(), s.seam_point_mm.y(), s.seam_point_mm.z(), s.focal_point_mm.x(),
                   s.focal_point_mm.y(), s.focal_point_mm.z(), s.lateral_mm, s.focal_mm, s.on_seam ? 1 : 0);
  }
  return out;
}

Result<std::string> plotOf(const TrackingExperiment& e, const WeldScore& score) {
  PlotSeries lateral{"lateral error (mm)", {}, {}, false};
  PlotSeries focal{"focal error (mm)", {}, {}, false};
  for (const WeldScoreSample& s : score.along) {
    if (!s.on_seam) continue;
    lateral.x.push_back(s.seam_at_mm);
    lateral.y.push_back(s.lateral_mm);
    focal.x.push_back(s.seam_at_mm);
    focal.y.push_back(s.focal_mm);
  }
  PlotSpec plot;
  plot.title = fmt::format("rlw sim track --seam {} --mode {}{}{}: the weld against the true seam", toString(e.seam),
                           toString(e.mode),
                           e.robot_errors == ActualModelKind::kNominal ? "" : fmt::format(" --robot-errors {}", toString(e.robot_errors)),
                           e.compensate ? " --compensate" : "");
  plot.x_label = "along the seam (mm)";
  plot.y_label = "error (mm)";
  plot.series = {std::move(lateral), std::move(focal)};
  return renderSvg(plot);
}

int run(const Arguments& args, Io& io) {
  TrackingExperiment e = TrackingExperiment::make(*trackingSeamFromName(*args.value("seam")),  // checked
                                                  *trackingModeFromName(*args.value("mode")));
  e.robot_errors = *robotErrorsFromName(*args.value("robot-errors"));
  e.compensate = args.has("compensate");
  e.seed = args.integer("seed");

  const Result<TrackingExperimentResult> r =
      runTrackingExperiment(e, nullptr, [&io](std::string_view line) { io.err << "rlw sim track: " << line << '\n'; });
  if (!r.ok()) return reportError(io, kWords, r.error());
  if (const Status scored = requireScored(r->score); !scored) return reportError(io, kWords, scored.error());
  // Both outputs are made before either is written: a plot that cannot be drawn writes nothing.
  Result<std::string> svg = std::string();
  if (args.has("svg")) {
    svg = plotOf(e, r->score);
    if (!svg.ok()) return reportError(io, kWords, svg.error());
  }
  if (args.has("csv")) {
    if (const Status s = writeOutputFile(args, "csv", csvOf(r->score)); !s) return reportError(io, kWords, s.error());
  }
  if (args.has("svg")) {
    if (const Status s = writeOutputFile(args, "svg", *svg); !s) return reportError(io, kWords, s.error());
  }
  JsonWriter w;
  w.beginObject();
  writeTrackingFields(w, e, *r);
  w.endObject();
  if (!printLine(io, w.str())) return kExitFailed;
  // As `rlw sim weld`: a run that failed midway, or stopped short of the seam's end, exits 1.
  if (const Status completed = weldCompleted(*r); !completed) return reportError(io, kWords, completed.error());
  return kExitOk;
}

}  // namespace sim_track_command

const Command kSimTrackCommand = {
    "sim track",
    "real-time teaching or tracking of a standard seam (thesis 6.6.6) on the emulated cell, scored by the weld",
    "rlw sim track --seam line|corner|curved-sine --mode realtime-teach|realtime-track\n"
    "              [--robot-errors none|encoder-offsets|arm-lengths|link-angles] [--compensate] [--seed N]\n"
    "              [--csv FILE] [--svg FILE] [--json]",
    "Runs the real-time experiments of thesis 6.6.6 on the emulated RX90 (docs/tracking.md). The\n"
    "product lies 1 mm to the side, 0.5 mm low and turned 0.3 deg from its nominal place; the nominal\n"
    "trajectory is the seam at the nominal place. realtime-teach: the sensor tool follows the nominal\n"
    "trajectory while the seam is measured and filtered, then the laser welds the taught path;\n"
    "realtime-track: the sensor measures 55 mm ahead of the laser, the orientation is corrected to keep\n"
    "it on the nominal trajectory, and the laser welds what was measured at once. Table 6.1/6.2: the\n"
    "line at 100 mm/s adding a location every 10 mm, the corner at 30 and the curved sine at 50 mm/s\n"
    "every 3 mm. --compensate: the controller corrects its IGM with the actual model less 10 % of its\n"
    "errors (thesis 7.2). Scored by where the laser really fired (the weld record) against the true\n"
    "seam. Progress on standard error; prints {\"completed\":..,\"points\":N,\"lateral_error_mm\":{\"max\":..,\n"
    "\"rms\":..,\"p95\":..},\"focal_error_mm\":{..},\"duration_s\":..,\"length_welded_mm\":..,\n"
    "\"seam_length_mm\":..,\"results\":..,\"dropped\":{reason:N,..},\"accepted\":..,...}: duration_s the\n"
    "simulated process time from the sensor pass to the end of the weld, points the path points\n"
    "appended. --csv writes t_s,seam_at_mm,seam_x_mm..seam_z_mm,focal_x_mm..focal_z_mm,lateral_mm,\n"
    "focal_mm,on_seam per 4 ms the laser fired (in B); --svg plots lateral_mm and focal_mm against\n"
    "seam_at_mm. A run that fails midway prints its figures with \"error\" and exits 1; so does one that\n"
    "stops short of the seam's end without an error (\"completed\":false: the tracker's safety rules\n"
    "stopped the robot at the end of its buffer), as in rlw sim weld.",
    sim_track_command::kOptions,
    sim_track_command::run};

}  // namespace rlw::cli

// sim_weld_command.cpp — `rlw sim weld`: the emulated weld end to end (README's main job): the
// tools calibrated on the robot with errors (thesis 4.2, 4.4), then the seam tracked or taught in
// real time and welded (6.6), scored against the true seam (rlw/emulator/weld_experiment.hpp;
// docs/tracking.md, "The emulated weld").
#include <string>

#include <fmt/format.h>

#include "command.hpp"
#include "json_writer.hpp"
#include "tracking_output.hpp"
#include "weld_output.hpp"
#include "rlw/calibration/sensorward_laser_frame.hpp"
#include "rlw/emulator/weld_experiment.hpp"

namespace rlw::cli {
namespace sim_weld_command {

constexpr std::string_view kWords = "sim weld";

/// calibrated (true) or nominal (false).
Result<bool> toolsFromName(std::string_view name) {
  if (name == "calibrated") return true;
  if (name == "nominal") return false;
  return Error::format(ErrorKind::kNotFound, "unknown tools '{}'; allowed: calibrated, nominal", name);
}

constexpr OptionSpec kOptions[] = {
    OptionSpec::text("seam", "line, corner or curved-sine (thesis 6.6.6)", checkWith<trackingSeamFromName>)
        .byDefault("curved-sine"),
    OptionSpec::text("mode", "realtime-track, or realtime-teach (teach along the nominal, then weld)",
                     checkWith<trackingModeFromName>)
        .byDefault("realtime-track"),
    OptionSpec::text("robot-errors", "none, encoder-offsets, arm-lengths or link-angles", checkWith<robotErrorsFromName>)
        .byDefault("encoder-offsets"),
    OptionSpec::text("tools", "calibrated (calibrate first) or nominal (weld with the nominal tools)",
                     checkWith<toolsFromName>)
        .byDefault("calibrated"),
    OptionSpec::flag("compensate", "the controller's first-order IGM correction with an identified model (thesis 7.2)"),
    OptionSpec::seed("seed of the emulated cells and of the robot's actual model"),
    OptionSpec::flag("json", "JSON output (the only form; accepted for scripts)"),
};

void writeToolError(JsonWriter& w, std::string_view key, const Pose& used, const Pose& truth) {
  w.key(key).beginObject();
  w.key("position_error_mm").value(used.distanceTo(truth));
  w.key("rotation_error_deg").value(radToDeg(used.angleTo(truth)));
  w.endObject();
}

int run(const Arguments& args, Io& io) {
  WeldExperiment e;
  e.tracking = TrackingExperiment::make(*trackingSeamFromName(*args.value("seam")),  // checked
                                        *trackingModeFromName(*args.value("mode")));
  e.tracking.robot_errors = *robotErrorsFromName(*args.value("robot-errors"));
  e.tracking.compensate = args.has("compensate");
  e.tracking.seed = args.integer("seed");
  e.calibrate = *toolsFromName(*args.value("tools"));

  const Result<WeldExperimentResult> r =
      runWeldExperiment(e, [&io](std::string_view line) { io.err << "rlw sim weld: " << line << '\n'; });
  if (!r.ok()) return reportError(io, kWords, r.error());
  if (const Status scored = requireScored(r->weld.score); !scored) return reportError(io, kWords, scored.error());
  JsonWriter w;
  w.beginObject();
  w.key("tools").value(e.calibrate ? "calibrated" : "nominal");
  if (r->calibration) {
    const CalibrationRun& c = *r->calibration;
    w.key("calibration").beginObject();
    w.key("simulated_s").value(c.simulated_s);
    w.key("images").value(c.images);
    w.key("T_L_S").beginObject();
    w.key("position_error_mm").value(c.result.estimate.distanceTo(c.truth));
    w.key("sensorward_position_error_mm")
        .value(inSensorwardLaserFrame(c.result.estimate).distanceTo(inSensorwardLaserFrame(c.truth)));
    w.endObject();
    w.endObject();
  }
  writeToolError(w, "laser_tool", r->T_N_L_used, r->mounted.T_N_L);
  writeToolError(w, "sensor_tool", r->T_N_S_used, r->mounted.T_N_S);
  w.key("weld").beginObject();
  writeTrackingFields(w, e.tracking, r->weld);
  w.endObject();
  w.endObject();
  if (!printLine(io, w.str())) return kExitFailed;
  if (const Status completed = weldCompleted(r->weld); !completed) return reportError(io, kWords, completed.error());
  return kExitOk;
}

}  // namespace sim_weld_command

const Command kSimWeldCommand = {
    "sim weld",
    "the emulated weld end to end: calibrate the tools, track or teach the seam in real time, weld, score",
    "rlw sim weld [--seam line|corner|curved-sine] [--mode realtime-track|realtime-teach]\n"
    "             [--robot-errors none|encoder-offsets|arm-lengths|link-angles] [--tools calibrated|nominal]\n"
    "             [--compensate] [--seed N] [--json]",
    "The emulated RX90 with the welding head's tools mounted off their nominal (0.5 deg, 1.5 mm) and,\n"
    "by default, encoder offsets in its geometry: the laser tool is calibrated on it (thesis 4.2),\n"
    "then the laser-sensor transform (4.4); the host welds with T_N_L as found and\n"
    "T_N_S = T_N_L * T_L_S. Then the product's seam, 1 mm to the side, 0.5 mm low and turned 0.3 deg\n"
    "from its nominal place, is tracked (or taught) in real time and welded (6.6.6, the parameters of\n"
    "`rlw sim track`), and scored by where the laser really fired against the true seam. --tools\n"
    "nominal skips the calibration. Progress on standard error; prints {\"tools\":..,\"calibration\":\n"
    "{\"simulated_s\":..,\"images\":N,\"T_L_S\":{\"position_error_mm\":..,\"sensorward_position_error_mm\":..}},\n"
    "\"laser_tool\":{\"position_error_mm\":..,\"rotation_error_deg\":..},\"sensor_tool\":{..},\"weld\":{the fields\n"
    "of rlw sim track}} (tool errors against the mounting's truth). A weld that fails or stops midway\n"
    "(\"completed\":false) prints its figures and exits 1.",
    sim_weld_command::kOptions,
    sim_weld_command::run};

}  // namespace rlw::cli

// sim_teach_command.cpp — `rlw sim teach`: point-to-point teaching and re-teaching of a standard
// seam on the emulated cell (thesis 5.6; rlw/emulator/teaching_experiment.hpp), scored by the
// actual laser focal point at every re-taught location against the true seam (docs/tracking.md).
#include <string>

#include <fmt/format.h>

#include "command.hpp"
#include "json_writer.hpp"
#include "weld_output.hpp"
#include "rlw/emulator/teaching_experiment.hpp"

namespace rlw::cli {
namespace sim_teach_command {

constexpr std::string_view kWords = "sim teach";

/// The seams of the thesis' teaching simulations (5.4): corner, sine, curved.
Result<StandardSeam> teachingSeamFromName(std::string_view name) {
  const Result<StandardSeam> seam = standardSeamFromName(name);
  if (seam.ok() && (*seam == StandardSeam::kCorner || *seam == StandardSeam::kSine || *seam == StandardSeam::kCurved)) {
    return seam;
  }
  return Error::format(ErrorKind::kNotFound, "unknown seam '{}' for teaching; allowed: corner, sine, curved", name);
}

constexpr OptionSpec kOptions[] = {
    OptionSpec::text("seam", "corner, sine or curved (thesis 5.4)", checkWith<teachingSeamFromName>).mandatory(),
    OptionSpec::text("algorithm", "tractrix or polyfit (thesis 5.3, table 5.2's parameters)",
                     checkWith<teachingAlgorithmFromName>)
        .mandatory(),
    OptionSpec::text("robot-errors", "none, encoder-offsets, arm-lengths or link-angles (thesis 5.6.3)",
                     checkWith<robotErrorsFromName>)
        .byDefault("none"),
    OptionSpec::text("tool-error", "none, sensor-position (0.2 mm) or sensor-orientation (5 deg) (thesis 5.6.2)",
                     checkWith<sensorToolErrorFromName>)
        .byDefault("none"),
    OptionSpec::seed("seed of the emulated cell and of its actual robot model"),
    OptionSpec::flag("json", "JSON output (the only form; accepted for scripts)"),
};

int run(const Arguments& args, Io& io) {
  TeachingExperiment e;
  e.seam = *teachingSeamFromName(*args.value("seam"));  // checked by the option layer
  e.algorithm = *teachingAlgorithmFromName(*args.value("algorithm"));
  e.robot_errors = *robotErrorsFromName(*args.value("robot-errors"));
  e.tool_error = *sensorToolErrorFromName(*args.value("tool-error"));
  e.seed = args.integer("seed");

  const Result<TeachingExperimentResult> r =
      runTeachingExperiment(e, [&io](std::string_view line) { io.err << "rlw sim teach: " << line << '\n'; });
  JsonWriter w;
  w.beginObject();
  if (!r.ok()) {  // the seam left the field of view, or a move failed: the robot is at rest
    w.key("completed").value(false);
    writeError(w, r.error());
    w.endObject();
    if (!printLine(io, w.str())) return kExitFailed;
    return reportError(io, kWords, r.error());
  }
  if (const Status scored = requireScored(r->score); !scored) return reportError(io, kWords, scored.error());
  w.key("completed").value(true);
  w.key("seam").value(toString(e.seam));
  w.key("algorithm").value(toString(e.algorithm));
  w.key("robot_errors").value(robotErrorsName(e.robot_errors));
  w.key("tool_error").value(toString(e.tool_error));
  w.key("points").value(static_cast<std::uint64_t>(r->taught.buffers.size()));
  w.key("taught_length_mm").value(r->taught.length_mm);
  w.key("wrist_unwindings").value(static_cast<std::uint64_t>(r->taught.wrist_unwindings));
  writeErrorStatistics(w, "lateral_error_mm", r->score.lateral);
  writeErrorStatistics(w, "focal_error_mm", r->score.focal);
  w.key("duration_s").value(r->duration_s);
  w.key("seed").value(e.seed);
  w.endObject();
  printLine(io, w.str());
  return kExitOk;
}

}  // namespace sim_teach_command

const Command kSimTeachCommand = {
    "sim teach",
    "point-to-point teaching and re-teaching of a standard seam (thesis 5.6) on the emulated cell",
    "rlw sim teach --seam corner|sine|curved --algorithm tractrix|polyfit\n"
    "              [--robot-errors none|encoder-offsets|arm-lengths|link-angles]\n"
    "              [--tool-error none|sensor-position|sensor-orientation] [--seed N] [--json]",
    "Teaches the seam point to point on the emulated RX90 with the sensor tool (thesis 5.2.1: measure\n"
    "at rest, predict the next sensor location with the algorithm, move there), starting 1 mm along\n"
    "the seam and teaching its length less 2 mm; then re-teaches it with the laser tool (5.2.2: each\n"
    "taught location in turn, at rest) and scores the actual focal point there against the true seam\n"
    "(the emulator's truth, docs/tracking.md). --robot-errors gives the arm an actual geometric model\n"
    "(5.6.3), --tool-error mounts the sensor off its nominal tool (5.6.2). Progress on standard\n"
    "error; prints\n"
    "  {\"completed\":true,\"points\":N,\"taught_length_mm\":..,\"wrist_unwindings\":N,\"lateral_error_mm\":{\"max\":..,\"rms\":..,\n"
    "   \"p95\":..},\"focal_error_mm\":{..},\"duration_s\":..,...}\n"
    "duration_s the simulated process time of teaching and re-teaching. When the seam leaves the\n"
    "sensor's field of view teaching ends with the robot at rest: {\"completed\":false,\"error\":..}\n"
    "and exit 1.",
    sim_teach_command::kOptions,
    sim_teach_command::run};

}  // namespace rlw::cli

// sim_motion_command.cpp — `rlw sim motion`: the line and corner experiments of thesis 6.4.4 on the
// emulated robot (the SDK's rlw/experiments: MotionExperiment, MotionFigures), with a summary of the desired
// motion and the tracking error, and optionally every cycle as CSV.
#include <iterator>
#include <vector>
#include <string>

#include <fmt/format.h>

#include "command.hpp"
#include "json_writer.hpp"
#include "rlw/core/units.hpp"
#include "rlw/emulator/emulated_cell.hpp"
#include "rlw/experiments/motion_experiment.hpp"
#include "rlw/experiments/motion_figures.hpp"
#include "rlw/io/svg_plot.hpp"

namespace rlw::cli {
namespace sim_motion_command {

constexpr std::string_view kWords = "sim motion";

constexpr OptionSpec kOptions[] = {
    OptionSpec::text("scenario", "line or corner (thesis 6.4.4, figures 6.5 and 6.7)",
                     checkWith<motionExperimentFromName>)
        .mandatory(),
    OptionSpec::outputFile("csv", "also write one row per 4 ms cycle to this file"),
    OptionSpec::seed("seed of the emulated cell: the encoders' noise"),
    OptionSpec::outputFile("svg", "also plot the desired linear and rotational tool speed over time to this SVG file"),
};

constexpr std::string_view kCsvHeader =
    "t_s,q1_deg,q2_deg,q3_deg,q4_deg,q5_deg,q6_deg,qd1_degps,qd2_degps,qd3_degps,qd4_degps,qd5_degps,qd6_"
    "degps,"
    "x_mm,y_mm,z_mm,rx_deg,ry_deg,rz_deg,v_mmps,w_degps,qm1_deg,qm2_deg,qm3_deg,qm4_deg,qm5_deg,qm6_deg";

std::string csvOf(const MotionExperiment& experiment, const MotionRun& run) {
  std::string out(kCsvHeader);
  out += '\n';
  const Nanoseconds t0 = run.samples.front().t_ns;
  const std::vector<SpeedsOverCycle> speeds =
      desiredToolSpeeds(run.info.spec.geometry, experiment.tool, experiment.frame, run.samples, run.info.cycle_time_ns);
  for (std::size_t k = 0; k < run.samples.size(); ++k) {
    const JointSample& s = run.samples[k];
    const ToolMotion m = toolMotion(run.info.spec.geometry, experiment.tool, experiment.frame, s);
    const JointVector q = jointsToDegrees(s.q_desired_rad);
    const JointVector qd = jointsToDegrees(s.qd_desired_rad_s);
    const JointVector qm = jointsToDegrees(s.q_measured_rad);
    const Eigen::Vector3d& p = m.T_F_T.position();
    const EulerXyz e = m.T_F_T.eulerXyz();
    fmt::format_to(std::back_inserter(out),
                   "{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n",
                   nsToSeconds(s.t_ns - t0), q[0], q[1], q[2], q[3], q[4], q[5], qd[0], qd[1], qd[2], qd[3], qd[4],
                   qd[5], p.x(), p.y(), p.z(), radToDeg(e.rx), radToDeg(e.ry), radToDeg(e.rz),
                   speeds[k].linear_mm_s, radToDeg(speeds[k].angular_rad_s), qm[0], qm[1], qm[2],
                   qm[3], qm[4], qm[5]);
  }
  return out;
}

// The desired linear and rotational tool speed against time (thesis fig. 6.6 and 6.8).
Result<std::string> speedPlotOf(const MotionExperiment& experiment, const MotionRun& run) {
  PlotSeries v{"linear speed (mm/s)", {}, {}, false};
  PlotSeries w{"rotational speed (deg/s)", {}, {}, false};
  const Nanoseconds t0 = run.samples.front().t_ns;
  const std::vector<SpeedsOverCycle> speeds =
      desiredToolSpeeds(run.info.spec.geometry, experiment.tool, experiment.frame, run.samples, run.info.cycle_time_ns);
  for (std::size_t k = 0; k < run.samples.size(); ++k) {
    const double t = nsToSeconds(run.samples[k].t_ns - t0);
    v.x.push_back(t);
    v.y.push_back(speeds[k].linear_mm_s);
    w.x.push_back(t);
    w.y.push_back(radToDeg(speeds[k].angular_rad_s));
  }
  PlotSpec plot;
  plot.title = fmt::format("rlw sim motion --scenario {}: desired tool speeds", toString(experiment.kind));
  plot.x_label = "time (s)";
  plot.y_label = "speed";
  plot.series = {std::move(v), std::move(w)};
  return renderSvg(plot);
}

int run(const Arguments& args, Io& io) {
  const Result<MotionExperimentKind> kind = motionExperimentFromName(*args.value("scenario"));
  if (!kind.ok()) return reportError(io, kWords, kind.error());
  const std::uint64_t seed = args.integer("seed");

  EmulatedCellConfig config = EmulatedCellConfig::defaults();
  config.seed = seed;
  Result<std::unique_ptr<EmulatedCell>> cell = EmulatedCell::create(config);
  if (!cell.ok()) return reportError(io, kWords, cell.error());
  const MotionExperiment experiment = MotionExperiment::make(*kind);
  const Result<MotionRun> run = runMotionExperiment((*cell)->robot(), **cell, experiment);
  if (!run.ok()) return reportError(io, kWords, run.error());
  if (run->samples.size() < 2) {
    return reportError(io, kWords,
                       Error::format(ErrorKind::kInconclusive, "the {} experiment recorded {} samples; nothing to report",
                                     toString(*kind), run->samples.size()));
  }
  if (args.has("csv")) {
    if (const Status written = writeOutputFile(args, "csv", csvOf(experiment, *run)); !written) {
      return reportError(io, kWords, written.error());
    }
  }
  if (args.has("svg")) {
    const Result<std::string> svg = speedPlotOf(experiment, *run);
    if (!svg.ok()) return reportError(io, kWords, svg.error());
    if (const Status written = writeOutputFile(args, "svg", *svg); !written) {
      return reportError(io, kWords, written.error());
    }
  }

  const MotionFigures f =
      motionFigures(run->info.spec.geometry, experiment.tool, experiment.frame, run->samples, run->info.cycle_time_ns);
  JsonWriter w;
  w.beginObject();
  w.key("scenario").value(toString(*kind));
  w.key("duration_s").value(f.duration_s);
  w.key("peak_linear_speed_mm_s").value(f.peak_linear_speed_mm_s);
  w.key("peak_angular_speed_deg_s").value(radToDeg(f.peak_angular_speed_rad_s));
  w.key("peak_linear_acceleration_mm_s2").value(f.peak_linear_acceleration_mm_s2);
  w.key("peak_angular_acceleration_deg_s2").value(radToDeg(f.peak_angular_acceleration_rad_s2));
  w.key("max_tracking_error_mm").value(f.max_tracking_error_mm);
  w.key("max_tracking_error_constant_velocity_mm").value(f.max_tracking_error_constant_velocity_mm);
  w.key("max_tracking_error_constant_rotation_mm").value(f.max_tracking_error_constant_rotation_mm);
  w.key("cycles").value(static_cast<std::uint64_t>(run->samples.size() - 1));
  w.key("seed").value(seed);
  w.endObject();
  printLine(io, w.str());
  return kExitOk;
}

}  // namespace sim_motion_command

const Command kSimMotionCommand = {
    "sim motion",
    "the line and corner experiments of thesis 6.4.4 on the emulated robot",
    "rlw sim motion --scenario line|corner [--csv FILE] [--svg FILE] [--seed N]",
    "Runs a setpoint-generator experiment of thesis 6.4.4 on the emulated RX90 carrying the laser\n"
    "tool (docs/emulator.md): moves to the first location, waits there at rest, then follows\n"
    "  line    locations at 0, 50, 150, 200, 300 mm; 50, 100, 25, 100 mm/s; 1 m/s^2\n"
    "  corner  7 locations, a 90 deg corner of radius 50 mm turning the tool 90 deg about z;\n"
    "          100 mm/s, 60 deg/s, 1 m/s^2, 600 deg/s^2\n"
    "and prints, over the samples from the start at rest to the end at rest (one per 4 ms cycle):\n"
    "  duration_s                         time from the start to the end\n"
    "  peak_linear_speed_mm_s             max |p_k - p_k-1| / 4 ms: the desired speed of the tool\n"
    "                                     origin over a cycle, from the desired tool poses\n"
    "  peak_angular_speed_deg_s           max angle(R_k-1, R_k) / 4 ms: the same for the rotation\n"
    "  peak_linear_acceleration_mm_s2     max |v_k - v_k-1| / 4 ms: the rate of change of that speed\n"
    "  peak_angular_acceleration_deg_s2   the same for the rotational speed\n"
    "  max_tracking_error_mm              max |p_N(q_d) - p_N(q_m)|: flange origin of the desired vs\n"
    "                                     the measured joints (nominal DGM)\n"
    "  max_tracking_error_constant_velocity_mm  the same where both speeds have been constant\n"
    "                                     (within 10 mm/s^2 and 6 deg/s^2) for 48 ms and the tool\n"
    "                                     does not turn (below 1 deg/s): the straights\n"
    "  max_tracking_error_constant_rotation_mm  the same where the tool turns at a steady rate\n"
    "  cycles, seed                       the number of cycles after the start; the seed\n"
    "as {\"scenario\":..,\"duration_s\":..,...}. --csv writes the header\n"
    "  t_s,q1_deg..q6_deg,qd1_degps..qd6_degps,x_mm,y_mm,z_mm,rx_deg,ry_deg,rz_deg,v_mmps,w_degps,\n"
    "  qm1_deg..qm6_deg\n"
    "and one row per cycle: time since the start, desired joints and joint speeds, the desired tool\n"
    "pose in the experiment's frame (X-Y-Z Euler), desired tool speeds over the cycle that ends at\n"
    "the row (nan in the first row, which has no cycle before it), measured joints.\n"
    "--svg plots v_mmps and w_degps against t_s (docs/motion.md shows the corner's).",
    sim_motion_command::kOptions,
    sim_motion_command::run};

}  // namespace rlw::cli

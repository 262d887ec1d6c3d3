// demo_command.cpp — `rlw demo`: the main job until the emulated cell exists. An RX90 carries the
// thesis' sensor tool along the nominal corner seam; its controller uses the nominal model, while
// an "actual" model with encoder offsets places the sensor, so the laser-line sensor measures how
// far the real sensor strays from the seam (thesis 3.5, 5.6.3).
#include <algorithm>
#include <cmath>
#include <vector>

#include "batch.hpp"
#include "json_writer.hpp"
#include "rlw/core/units.hpp"
#include "rlw/job/reference_tools.hpp"
#include "rlw/kinematics/actual_robot_model.hpp"
#include "rlw/kinematics/igm.hpp"
#include "rlw/sensor/laser_line_sensor_model.hpp"
#include "rlw/seam/standard_seam.hpp"
#include "seam_source.hpp"

namespace rlw::cli {
namespace demo_command {

constexpr OptionSpec kOptions[] = {
    kSeamNameOption.byDefault("corner"),
    OptionSpec::text("actual-model", "the robot's errors: nominal, encoder-offsets, arm-lengths or link-angles",
                     checkWith<actualModelKindFromName>)
        .byDefault("encoder-offsets"),
    OptionSpec::seed("seed of the actual model and of the sensor noise"),
    OptionSpec::number("step-mm", "distance between measurements along the seam")
        .within(Range::closed(0.01, 10.0), "mm",
                "finer than the sensor's 12.5 µm resolution measures nothing new; coarser leaves the corner's "
                "31 mm arc fewer than 4 measurements")
        .byDefault("1"),
    OptionSpec::flag("trace", "also print every measurement, one JSON object per line, before the summary"),
};

struct Stat {
  double min = std::numeric_limits<double>::infinity();
  double max = -std::numeric_limits<double>::infinity();
  double sum = 0;
  double sum2 = 0;
  std::uint64_t n = 0;
  void add(double v) {
    min = std::min(min, v);
    max = std::max(max, v);
    sum += v;
    sum2 += v * v;
    ++n;
  }
  void write(JsonWriter& w) const {
    w.beginObject();
    w.key("min").value(n > 0 ? min : std::nan(""));
    w.key("max").value(n > 0 ? max : std::nan(""));
    w.key("mean").value(n > 0 ? sum / static_cast<double>(n) : std::nan(""));
    w.key("rms").value(n > 0 ? std::sqrt(sum2 / static_cast<double>(n)) : std::nan(""));
    w.endObject();
  }
};

int run(const Arguments& args, Io& io) {
  constexpr std::string_view kWords = "demo";
  const Result<StandardSeam> seam_kind = standardSeamFromName(*args.value("seam"));
  if (!seam_kind.ok()) return reportError(io, kWords, seam_kind.error());
  const Result<ActualModelKind> model_kind = actualModelKindFromName(*args.value("actual-model"));
  if (!model_kind.ok()) return reportError(io, kWords, model_kind.error());
  const std::uint64_t seed = args.integer("seed");
  const double step = args.number("step-mm");

  Result<SeamModel> seam_model = makeStandardSeam(*seam_kind, StandardSeamParameters{});
  if (!seam_model.ok()) return reportError(io, kWords, seam_model.error());
  const auto seam = std::make_shared<const SeamModel>(std::move(*seam_model));
  Result<LaserLineSensorModel> sensor = LaserLineSensorModel::create(LaserLineSensorSpec::falldorfS5A(), seam);
  if (!sensor.ok()) return reportError(io, kWords, sensor.error());

  const RobotSpec robot = RobotSpec::rx90();
  const ActualRobotModel actual = ActualRobotModel::generate(robot.geometry, *model_kind, seed);
  const Pose T_N_S = referenceSensorTool();
  const Pose T_S_N = T_N_S.inverse();
  Random noise(seed);

  Stat sy;
  Stat sz;
  Stat srx;
  std::uint64_t samples = 0;
  std::uint64_t onsheet = 0;
  JointVector q_previous = JointVector::Zero();
  Configuration configuration;
  bool first = true;
  // Counted steps (not a sum of steps) bound the loop whatever the step: length / 0.01 mm.
  const auto steps = static_cast<std::uint64_t>(std::floor((seam->length() + 1e-9) / step));
  for (std::uint64_t k = 0; k <= steps; ++k) {
    const double s = static_cast<double>(k) * step;
    // The nominal sensor pose: aligned with the seam frame G (x along the seam, z the normal).
    const Pose T_B_S = seam->frame(seam->locationAtArcLength(s));
    const Pose T_B_N = T_B_S * T_S_N;
    if (first) {
      // The first configuration within the limits at the start; held along the seam.
      const Result<IgmSolutions> all = igmAll(robot, T_B_N);
      if (!all.ok()) return reportError(io, kWords, all.error());
      const auto it = std::find_if(all->solutions.begin(), all->solutions.end(),
                                   [](const IgmSolution& x) { return x.within_limits; });
      if (it == all->solutions.end()) {
        return reportError(io, kWords, Error(ErrorKind::kJointLimit, "the seam start is outside the joint limits"));
      }
      configuration = it->configuration;
      q_previous = it->q_rad;
      first = false;
    }
    const Result<JointVector> q = igm(robot, T_B_N, configuration, q_previous);
    if (!q.ok()) return reportError(io, kWords, q.error());
    q_previous = *q;
    const Pose T_B_S_actual = actual.dgm(*q) * T_N_S;
    const SensorFeatures f = sensor->measure(T_B_S_actual, noise);
    ++samples;
    if (f.onsheet) {
      ++onsheet;
      sy.add(f.sy_mm);
      sz.add(f.sz_mm);
      srx.add(radToDeg(f.srx_rad));
    }
    if (args.has("trace")) {
      JsonWriter w;
      w.beginObject().key("s_mm").value(s).key("onsheet").value(f.onsheet);
      w.key("sx_mm").value(f.sx_mm).key("sy_mm").value(f.sy_mm).key("sz_mm").value(f.sz_mm);
      w.key("srx_deg").value(radToDeg(f.srx_rad));
      const JointVector deg = jointsToDegrees(*q);
      w.key("joints_deg").numbers(std::span<const double>(deg.data(), 6));
      w.endObject();
      if (!printLine(io, w.str())) return kExitFailed;
    }
  }
  if (onsheet == 0) {
    return reportError(io, kWords,
                       Error::format(ErrorKind::kInconclusive,
                                     "none of the {} measurements along the {} seam was on sheet: no statistics to "
                                     "give",
                                     samples, toString(*seam_kind)));
  }

  JsonWriter w;
  w.beginObject();
  w.key("robot").value(robot.name);
  w.key("seam").value(toString(*seam_kind));
  w.key("seam_length_mm").value(seam->length());
  w.key("actual_model").value(toString(*model_kind));
  w.key("seed").value(seed);
  w.key("configuration").value(toString(configuration));
  w.key("samples").value(samples);
  w.key("onsheet").value(onsheet);
  w.key("sy_mm");
  sy.write(w);
  w.key("sz_mm");
  sz.write(w);
  w.key("srx_deg");
  srx.write(w);
  w.endObject();
  printLine(io, w.str());
  return kExitOk;
}

}  // namespace demo_command

const Command kDemoCommand = {
    "demo", "the sensor follows the corner seam on an RX90 with robot errors",
    "rlw demo [--seam NAME] [--actual-model KIND] [--seed N] [--step-mm S] [--trace]",
    "An RX90 carries the thesis' sensor tool [-257,-43,163 mm, 0,90,-90 deg] along the nominal\n"
    "seam, aligned with the seam frame, in one configuration. The controller uses the nominal\n"
    "model; an actual model with robot errors (encoder offsets of 0.06 deg on average by default)\n"
    "places the sensor. Prints what the laser-line sensor measures: the statistics of s_y, s_z\n"
    "and s_rx, which would all be zero (up to noise) on a perfect robot.",
    demo_command::kOptions, demo_command::run};

}  // namespace rlw::cli

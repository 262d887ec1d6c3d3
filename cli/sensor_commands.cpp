// sensor_commands.cpp — `rlw sensor measure`: one laser-line sensor measurement of a seam for a
// sensor frame at a given pose in the base frame (sdk sensor area; thesis 3.5.2).
#include <vector>

#include "batch.hpp"
#include "json_writer.hpp"
#include "rlw/core/units.hpp"
#include "rlw/sensor/laser_line_sensor_model.hpp"
#include "seam_source.hpp"

namespace rlw::cli {
namespace sensor_measure_command {

constexpr OptionSpec kPose = OptionSpec::pose(
    "sensor-pose-mm-deg", "x,y,z,rx,ry,rz of T_base_sensor; without it, one pose per line on stdin");

constexpr OptionSpec kOptions[] = {
    kSeamNameOption,
    kSeamFileOption,
    kPose,
    OptionSpec::seed("seed of the noise generator"),
    OptionSpec::flag("ideal", "no noise and no quantisation"),
};

constexpr OptionRule kRules[] = {kOneSeamSource};

Result<std::string> measureOne(LaserLineSensorModel& sensor, Random& rng, bool ideal, std::string_view pose_text) {
  const Result<std::vector<double>> v = parseValue(kPose, pose_text);
  if (!v.ok()) return v.error();
  const std::vector<double>& x = *v;
  const Pose T_B_S = Pose::fromXyzEulerDeg(x[0], x[1], x[2], x[3], x[4], x[5]);
  const SensorFeatures f = ideal ? sensor.measureNominal(T_B_S) : sensor.measure(T_B_S, rng);
  JsonWriter w;
  w.beginObject().key("onsheet").value(f.onsheet);
  w.key("sx_mm").value(f.sx_mm);
  w.key("sy_mm").value(f.sy_mm);
  w.key("sz_mm").value(f.sz_mm);
  w.key("srx_deg").value(radToDeg(f.srx_rad));
  w.endObject();
  return w.str();
}

int run(const Arguments& args, Io& io) {
  constexpr std::string_view kWords = "sensor measure";
  const auto seam = loadSeam(args);
  if (!seam.ok()) return reportError(io, kWords, seam.error());
  Result<LaserLineSensorModel> sensor = LaserLineSensorModel::create(LaserLineSensorSpec::falldorfS5A(), *seam);
  if (!sensor.ok()) return reportError(io, kWords, sensor.error());
  Random rng(args.integer("seed"));
  const bool ideal = args.has("ideal");
  if (const auto pose = args.value("sensor-pose-mm-deg")) {
    return runSingle(io, kWords, measureOne(*sensor, rng, ideal, *pose));
  }
  return runBatch(io, kWords, [&](std::string_view line) { return measureOne(*sensor, rng, ideal, line); });
}

}  // namespace sensor_measure_command

const Command kSensorMeasureCommand = {
    "sensor measure", "one laser-line sensor measurement of a seam",
    "rlw sensor measure (--seam NAME | --seam-file FILE) [--sensor-pose-mm-deg x,y,z,rx,ry,rz] [--seed N] [--ideal]",
    "Prints {\"onsheet\":true,\"sx_mm\":..,\"sy_mm\":..,\"sz_mm\":..,\"srx_deg\":..} for the Falldorf S5A\n"
    "model (thesis 3.5.2, table 2.2) with its sensor frame S at the given pose in the base frame.\n"
    "Noise and quantisation follow table 3.1 unless --ideal. When Onsheet is false the four\n"
    "features are null. Without --sensor-pose-mm-deg, reads one pose per line from standard\n"
    "input: the poses are then one moving sensor (one noise sequence).",
    sensor_measure_command::kOptions, sensor_measure_command::run, sensor_measure_command::kRules};

}  // namespace rlw::cli

// sim_calibrate_command.cpp — `rlw sim calibrate`: one of the tool calibrations of thesis ch. 4 (the
// laser tool 4.2, the sensor tool 4.3, the combined laser-sensor transform 4.4) run by its reference
// procedure on a fresh emulated calibration cell (docs/calibration.md), against the truth the
// emulator knows; progress on standard error, the poses of the sensor tool calibration and the
// camera's images on request.
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstring>
#include <optional>
#include <string>

#include <fmt/format.h>

#include "command.hpp"
#include "json_writer.hpp"
#include "png_image.hpp"
#include "rlw/calibration/calibration_procedure.hpp"
#include "rlw/calibration/hand_eye.hpp"
#include "rlw/calibration/sensorward_laser_frame.hpp"
#include "rlw/core/printable_text.hpp"
#include "rlw/core/units.hpp"
#include "rlw/emulator/calibration_experiment.hpp"
#include "rlw/emulator/emulated_calibration_cell.hpp"
#include "rlw/emulator/tool_mounting.hpp"
#include "rlw/io/text_io.hpp"
#include "rlw/kinematics/actual_robot_model.hpp"

namespace rlw::cli {
namespace sim_calibrate_command {

constexpr std::string_view kWords = "sim calibrate";

// "none" is the nominal robot; the three error models of thesis 3.5.3 by their own names.
Result<ActualModelKind> robotErrorsFromName(std::string_view name) {
  if (name == "none") return ActualModelKind::kNominal;
  if (name != "nominal") {
    if (const Result<ActualModelKind> kind = actualModelKindFromName(name); kind.ok()) return *kind;
  }
  return Error(ErrorKind::kInvalidArgument,
               "the robot errors are none, encoder-offsets, arm-lengths or link-angles");
}

// The three places of the two-edge object of tables 4.4 and 4.5 (sensorObjectPlaces()).
Result<std::size_t> objectPlaceFromName(std::string_view name) {
  if (name == "1") return std::size_t{0};
  if (name == "2") return std::size_t{1};
  if (name == "3") return std::size_t{2};
  return Error(ErrorKind::kInvalidArgument, "the object's place is 1, 2 or 3 (tables 4.4 and 4.5)");
}

constexpr OptionSpec kOptions[] = {
    OptionSpec::text("procedure", "laser-tool (thesis 4.2: T_N_L), sensor-tool (4.3: T_N_S) or combined (4.4: T_L_S)",
                     checkWith<calibrationProcedureFromName>)
        .mandatory(),
    OptionSpec::text("robot-errors",
                     "the robot's actual geometry: none, encoder-offsets, arm-lengths or link-angles (thesis 3.5.3)",
                     checkWith<robotErrorsFromName>)
        .byDefault("none"),
    OptionSpec::text("solver",
                     "sensor-tool only: translation (the thesis: the nominal rotation kept) or full (rotation too)",
                     checkWith<handEyeSolverFromName>),
    OptionSpec::text("object-place",
                     "sensor-tool only: where the two-edge object stands, 1, 2 or 3 (the places of tables 4.4, 4.5)",
                     checkWith<objectPlaceFromName>),
    OptionSpec::seed("seed of the cell's noise (encoders, sensor, camera); the tools' mounting and the robot's "
                     "errors are the cell's own"),
    OptionSpec::outputFile("dump-poses",
                           "sensor-tool only: write every pose used, T_base_flange and T_sensor_object, to this file"),
    OptionSpec::text("save-images", "laser-tool, combined: write the camera's images and the image-processing stages "
                                    "as PNG files into this existing directory"),
    OptionSpec::flag("json", "JSON output (the only form; accepted for scripts)"),
};

// The options that only the sensor tool calibration uses, and the one it cannot.
constexpr std::array<std::string_view, 3> kSensorToolOnly = {"solver", "object-place", "dump-poses"};

void writePoseMmDeg(JsonWriter& w, std::string_view key, const Pose& pose) {
  const Eigen::Vector3d& p = pose.position();
  const EulerXyz e = pose.eulerXyz();
  const std::array<double, 6> v = {p.x(), p.y(), p.z(), radToDeg(e.rx), radToDeg(e.ry), radToDeg(e.rz)};
  w.key(key).numbers(v);
}

void writeMatrix(JsonWriter& w, std::string_view key, const Pose& pose) {
  const Eigen::Matrix4d m = pose.toMatrix();
  w.key(key).beginArray();
  for (int r = 0; r < 4; ++r) {
    const std::array<double, 4> row = {m(r, 0), m(r, 1), m(r, 2), m(r, 3)};
    w.numbers(row);
  }
  w.endArray();
}

void writeIterations(JsonWriter& w, const CalibrationResult& r) {
  w.key("iterations").beginArray();
  for (const CalibrationIteration& it : r.iterations) {
    w.beginObject();
    w.key("step").value(toString(it.step));
    w.key("iteration").value(it.iteration);
    w.key("correction_mm").value(it.correction_mm);
    w.key("correction_deg").value(radToDeg(it.correction_rad));
    w.key("residual").value(it.residual);
    w.key("residual_unit").value(it.residual_unit);
    w.endObject();
  }
  w.endArray();
}

void writeResiduals(JsonWriter& w, const CalibrationResult& r) {
  w.key("residuals").beginArray();
  for (const CalibrationResidual& res : r.residuals) {
    w.beginObject().key("name").value(res.name).key("value").value(res.value);
    w.key("threshold").value(res.threshold).endObject();
  }
  w.endArray();
}

std::string posesJson(const CalibrationResult& r) {
  JsonWriter w;
  w.beginObject().key("poses").beginArray();
  for (const CalibrationPoseRecord& record : r.poses) {
    w.beginObject();
    writeMatrix(w, "T_base_flange", record.T_B_N);
    writeMatrix(w, "T_sensor_object", record.T_S_E);
    w.endObject();
  }
  w.endArray().endObject();
  return w.str();
}

// --save-images: an existing directory that may be written, checked before the run.
Status checkImageDirectory(const std::string& dir) {
  struct stat st {};
  if (::stat(dir.c_str(), &st) != 0) {
    return Error::format(ErrorKind::kIo, "--save-images '{}': {}", printableText(dir), std::strerror(errno));
  }
  if (!S_ISDIR(st.st_mode)) {
    return Error::format(ErrorKind::kIo, "--save-images '{}': not a directory", printableText(dir));
  }
  if (::access(dir.c_str(), W_OK | X_OK) != 0) {
    return Error::format(ErrorKind::kIo, "--save-images '{}': {}", printableText(dir), std::strerror(errno));
  }
  return {};
}

// A label as a file name: letters, digits and '-' kept, anything else '_'.
std::string fileNameOf(std::size_t index, std::string_view label) {
  std::string name = fmt::format("{:04}-", index);
  for (const char c : label) {
    const bool keep = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-';
    name += keep ? c : '_';
  }
  return name + ".png";
}

// Writes the images as they come; the first failure cancels the run at its next robot move.
struct ImageSink {
  std::string dir;
  std::size_t written = 0;
  std::optional<Error> failure;

  void save(std::string_view label, const Image& image) {
    if (failure) return;
    const Result<std::string> png = encodePng(image);
    if (!png.ok()) {
      failure = png.error();
      return;
    }
    const std::string path = dir + "/" + fileNameOf(written, label);
    if (const Status s = writeTextFile(path, *png, "--save-images"); !s) {
      failure = s.error();
      return;
    }
    ++written;
  }
};

int run(const Arguments& args, Io& io) {
  const CalibrationProcedure procedure = *calibrationProcedureFromName(*args.value("procedure"));
  // Options that do not go with the procedure: the command line is wrong.
  for (const std::string_view option : kSensorToolOnly) {
    if (args.has(option) && procedure != CalibrationProcedure::kSensorTool) {
      return reportUsageError(io, kWords,
                              Error::format(ErrorKind::kInvalidArgument,
                                            "--{} applies to --procedure sensor-tool only, not {}", option,
                                            toString(procedure)));
    }
  }
  if (args.has("save-images") && procedure == CalibrationProcedure::kSensorTool) {
    return reportUsageError(io, kWords,
                            Error(ErrorKind::kInvalidArgument,
                                  "--save-images applies to --procedure laser-tool or combined: the sensor tool "
                                  "calibration takes no camera images"));
  }
  ImageSink sink;
  if (args.has("save-images")) {
    sink.dir = *args.value("save-images");
    if (const Status s = checkImageDirectory(sink.dir); !s) return reportError(io, kWords, s.error());
  }

  EmulatedCalibrationCellConfig config;
  config.actual_model = *robotErrorsFromName(*args.value("robot-errors"));
  config.seed = args.integer("seed");
  if (args.has("object-place")) {
    config.scene.T_B_E_sensor = sensorObjectPlaces()[*objectPlaceFromName(*args.value("object-place"))];
  }
  const HandEyeSolver solver =
      args.has("solver") ? *handEyeSolverFromName(*args.value("solver")) : HandEyeSolver::kTranslation;

  CalibrationControl control;
  control.on_iteration = [&io](const CalibrationIteration& it) {
    io.err << fmt::format("rlw {}: {} {}: correction {:.4f} mm {:.4f} deg, residual {:.4g} {}\n", kWords,
                          toString(it.step), it.iteration, it.correction_mm, radToDeg(it.correction_rad),
                          it.residual, it.residual_unit)
           << std::flush;
  };
  if (args.has("save-images")) {
    control.on_image = [&sink](std::string_view label, const Image& image) { sink.save(label, image); };
    control.cancel_requested = [&sink] { return sink.failure.has_value(); };
  }

  const Result<CalibrationRun> made = runReferenceCalibration(procedure, config, solver, control);
  if (!made.ok()) return reportError(io, kWords, made.error());
  if (sink.failure) return reportError(io, kWords, *sink.failure);
  const CalibrationRun& calibration = *made;
  const CalibrationResult& r = calibration.result;
  if (!r.converged) {
    const Error failure = r.error ? Error(r.error->detail.kind(), r.error->describe())
                                  : Error(ErrorKind::kInternal, "the calibration neither converged nor failed");
    return reportError(io, kWords, failure);
  }
  if (args.has("dump-poses")) {
    if (const Status written = writeOutputFile(args, "dump-poses", posesJson(r)); !written) {
      return reportError(io, kWords, written.error());
    }
  }

  JsonWriter w;
  w.beginObject();
  w.key("procedure").value(toString(procedure));
  w.key("transform").value(transformName(procedure));
  w.key("robot_errors").value(*args.value("robot-errors"));
  if (procedure == CalibrationProcedure::kSensorTool) {
    w.key("solver").value(toString(solver));
    w.key("object_place").value(args.value("object-place").value_or("1"));
  }
  w.key("seed").value(args.integer("seed"));
  writePoseMmDeg(w, "estimate_mm_deg", r.estimate);
  writePoseMmDeg(w, "truth_mm_deg", calibration.truth);
  writePoseMmDeg(w, "nominal_mm_deg", r.nominal);
  w.key("position_error_mm").value(r.estimate.distanceTo(calibration.truth));
  w.key("rotation_error_deg").value(radToDeg(r.estimate.angleTo(calibration.truth)));
  if (procedure == CalibrationProcedure::kCombined) {
    // In the frame the head defines (thesis 3.4, x_L toward the sensor): what no robot error reaches.
    const Pose estimate = inSensorwardLaserFrame(r.estimate);
    const Pose truth = inSensorwardLaserFrame(calibration.truth);
    w.key("sensorward_position_error_mm").value(estimate.distanceTo(truth));
    w.key("sensorward_rotation_error_deg").value(radToDeg(estimate.angleTo(truth)));
  }
  writeIterations(w, r);
  writeResiduals(w, r);
  if (r.focal_offset_mm) w.key("focal_offset_mm").value(*r.focal_offset_mm);
  if (calibration.laser_tool) {
    // The combined procedure starts from the laser tool calibration made on the same cell.
    // Its truth is the mounting's (deterministic from the config).
    const Pose T_N_L = mountTools(config.T_N_L_nominal, config.T_N_S_nominal, config.mounting).T_N_L;
    w.key("laser_tool").beginObject();
    writePoseMmDeg(w, "estimate_mm_deg", calibration.laser_tool->estimate);
    w.key("position_error_mm").value(calibration.laser_tool->estimate.distanceTo(T_N_L));
    w.key("rotation_error_deg").value(radToDeg(calibration.laser_tool->estimate.angleTo(T_N_L)));
    w.key("converged").value(calibration.laser_tool->converged);
    w.endObject();
  }
  w.key("simulated_s").value(calibration.simulated_s);
  w.key("images").value(calibration.images);
  if (args.has("save-images")) w.key("images_saved").value(static_cast<std::uint64_t>(sink.written));
  w.key("converged").value(true);
  w.endObject();
  printLine(io, w.str());
  return kExitOk;
}

}  // namespace sim_calibrate_command

const Command kSimCalibrateCommand = {
    "sim calibrate",
    "a tool calibration of thesis ch. 4 on the emulated cell: the transform found against the truth",
    "rlw sim calibrate --procedure laser-tool|sensor-tool|combined\n"
    "                  [--robot-errors none|encoder-offsets|arm-lengths|link-angles] [--solver translation|full]\n"
    "                  [--object-place 1|2|3] [--seed N] [--dump-poses FILE] [--save-images DIR] [--json]",
    "Runs a reference tool calibration (docs/calibration.md) on a fresh emulated RX90 cell whose\n"
    "tools are mounted off their nominal (about 0.5 deg and 1.5 mm) and whose calibration objects the\n"
    "host believes a little off where they stand. laser-tool (thesis 4.2) finds T_N_L with the coaxial\n"
    "camera over the pinhole and the mirror and spot welds on the plate; sensor-tool (4.3) T_N_S from\n"
    "the two-edge object seen from 13 poses and Park and Martin's AX = XB (--solver translation keeps\n"
    "the nominal rotation as the thesis does; full solves it too); combined (4.4) T_L_S from the\n"
    "camera's image of the combined object's spot and line and the sensor's profile, after a\n"
    "laser-tool calibration on the same cell. Prints\n"
    "  {\"procedure\":..,\"transform\":..,\"estimate_mm_deg\":[x,y,z,rx,ry,rz],\"truth_mm_deg\":[..],\n"
    "   \"nominal_mm_deg\":[..],\"position_error_mm\":..,\"rotation_error_deg\":..,\"iterations\":[{\"step\":..,\n"
    "   \"iteration\":..,\"correction_mm\":..,\"correction_deg\":..,\"residual\":..,\"residual_unit\":..},..],\n"
    "   \"residuals\":[{\"name\",\"value\",\"threshold\"}],\"simulated_s\":..,\"images\":N,\"converged\":true}\n"
    "(X-Y-Z Euler degrees; position_error_mm the distance to the truth, rotation_error_deg the angle;\n"
    "combined adds sensorward_position_error_mm and sensorward_rotation_error_deg, the same in the\n"
    "laser frame turned about its beam toward the sensor, thesis 3.4, which no robot error reaches).\n"
    "Every iteration is reported on standard error as it ends. --robot-errors gives the robot the\n"
    "actual geometry of an error model (the controller keeps the nominal one); --object-place moves\n"
    "the two-edge object to one of the three places of tables 4.4 and 4.5. --dump-poses writes\n"
    "  {\"poses\":[{\"T_base_flange\":[[4x4]],\"T_sensor_object\":[[4x4]]},..]}\n"
    "(the flange from the controller's nominal model, the object as measured from the profile), so\n"
    "AX = XB can be checked with other tools. --save-images writes every camera image and, for the\n"
    "combined procedure, the image-processing stages (thresholded, eroded, dilated, skeleton) as\n"
    "numbered PNG files (640 x 480, gray; a laser tool calibration takes 105 images).\n"
    "Errors: a bad option, or an option the procedure does not use, exits 2; a calibration that fails\n"
    "(the step and why) or a file that cannot be written exits 1. A whole calibration takes 0.04 to\n"
    "0.3 s in the release build, about 2 s more with --save-images (docs/performance.md).",
    sim_calibrate_command::kOptions,
    sim_calibrate_command::run};

}  // namespace rlw::cli

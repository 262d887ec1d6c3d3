// teaching_experiment.cpp — point-to-point teaching and re-teaching on the emulated cell, scored by
// its truth (rlw/emulator/teaching_experiment.hpp; thesis 5.6).
#include "rlw/emulator/teaching_experiment.hpp"

#include <fmt/format.h>

#include "rlw/emulator/emulated_cell.hpp"
#include "rlw/job/reference_tools.hpp"
#include "rlw/teaching/reteaching.hpp"

namespace rlw {

std::string_view toString(SensorToolError error) noexcept {
  switch (error) {
    case SensorToolError::kNone: return "none";
    case SensorToolError::kPosition: return "sensor-position";
    case SensorToolError::kOrientation: return "sensor-orientation";
  }
  return "unknown";
}

Result<SensorToolError> sensorToolErrorFromName(std::string_view name) {
  for (const SensorToolError e : {SensorToolError::kNone, SensorToolError::kPosition, SensorToolError::kOrientation}) {
    if (name == toString(e)) return e;
  }
  return Error::format(ErrorKind::kNotFound,
                       "unknown sensor tool error '{}'; allowed: none, sensor-position, sensor-orientation", name);
}

Pose mountedSensorTool(SensorToolError error) noexcept {
  switch (error) {
    case SensorToolError::kNone: break;
    case SensorToolError::kPosition: return Pose::fromXyzEulerDeg(-257.2, -43.2, 163.2, 0, 90, -90);
    case SensorToolError::kOrientation: return Pose::fromXyzEulerDeg(-257, -43, 163, 5, 95, -95);
  }
  return referenceSensorTool();
}

EmulatedCellConfig TeachingExperiment::cellConfig() const {
  EmulatedCellConfig config = EmulatedCellConfig::defaults();
  config.seed = seed;
  config.actual_model = robot_errors;
  config.actual_model_seed = seed;
  config.T_N_S = mountedSensorTool(tool_error);
  config.seams = {*makeStandardSeam(seam, StandardSeamParameters{})};
  return config;
}

Result<TeachingExperimentResult> runTeachingExperiment(const TeachingExperiment& experiment,
                                                       const std::function<void(std::string_view)>& progress) {
  Result<std::unique_ptr<EmulatedCell>> made = EmulatedCell::create(experiment.cellConfig());
  if (!made.ok()) return made.error();
  EmulatedCell& cell = **made;
  const SeamModel& truth = cell.config().seams.front();
  const Tool sensor_tool{"sensor", referenceSensorTool()};  // the host's nominal tools
  const Tool laser_tool{"laser", referenceLaserTool()};
  const Frame base{"base", Pose::identity()};
  const Nanoseconds t0 = cell.now();

  TeachingJob teach;
  teach.algorithm = experiment.algorithm;
  teach.tractrix = experiment.tractrix;
  teach.polyfit = experiment.polyfit;
  teach.sensor_tool = sensor_tool;
  teach.frame = base;
  teach.T_F_S_start = truth.frame(truth.locationAtArcLength(1.0));
  teach.length_mm = truth.length() - 2.0;
  if (progress) {
    teach.on_step = [&](std::size_t step, double taught_mm) {
      if (step % 25 == 0) progress(fmt::format("teaching: step {}, {:.1f} of {:.1f} mm", step, taught_mm, teach.length_mm));
    };
  }
  Result<TaughtSeam> taught = teachSeam(cell.robot(), cell.sensor(), cell, cell.config().sensor.spec, teach);
  if (!taught.ok()) return taught.error();

  ReteachingJob replay;
  replay.tool = laser_tool;
  replay.frame = base;
  replay.locations = taught->buffers.seamTrajectory();
  std::vector<FocalSample> focal;
  focal.reserve(replay.locations.size());
  replay.at_rest = [&](std::size_t index) {
    focal.push_back({cell.now(), cell.actualToolPose(cell.config().T_N_L).position()});
    if (progress && index % 25 == 0) {
      progress(fmt::format("re-teaching with the laser tool: location {} of {}", index, replay.locations.size()));
    }
  };
  const Result<std::vector<ReteachPoint>> replayed = reteachSeam(cell.robot(), cell, replay);
  if (!replayed.ok()) return replayed.error();
  Result<WeldScore> score = scoreWeld(focal, truth);
  if (!score.ok()) return score.error();
  TeachingExperimentResult out;
  out.taught = std::move(*taught);
  out.score = std::move(*score);
  out.duration_s = nsToSeconds(cell.now() - t0);
  return out;
}

}  // namespace rlw

// weld_experiment.cpp — calibrate the tools, then teach or track and weld, on one emulated robot
// (rlw/emulator/weld_experiment.hpp).
#include "rlw/emulator/weld_experiment.hpp"

#include <fmt/format.h>

#include "rlw/calibration/calibration_step.hpp"

namespace rlw {

TrackingExperiment WeldExperiment::defaultTracking() {
  TrackingExperiment e = TrackingExperiment::make(StandardSeam::kCurvedSine, TrackingMode::kRealTimeTrack);
  e.robot_errors = ActualModelKind::kEncoderOffsets;
  return e;
}

Result<WeldExperimentResult> runWeldExperiment(const WeldExperiment& experiment,
                                               const std::function<void(std::string_view)>& progress) {
  if (Status valid = experiment.mounting.validate(); !valid) return valid.error();
  const auto say = [&progress](std::string_view line) {
    if (progress) progress(line);
  };
  const TrackingExperiment& tracking = experiment.tracking;
  WeldExperimentResult out;
  out.mounted = mountTools(referenceLaserTool(), referenceSensorTool(), experiment.mounting);
  out.T_N_L_used = referenceLaserTool();
  out.T_N_S_used = referenceSensorTool();
  if (experiment.calibrate) {
    EmulatedCalibrationCellConfig cal;
    cal.actual_model = tracking.robot_errors;
    cal.actual_model_seed = tracking.seed;
    cal.mounting = experiment.mounting;
    cal.seed = tracking.seed;
    CalibrationControl control;
    if (progress) {
      control.on_iteration = [&say](const CalibrationIteration& it) {
        say(fmt::format("calibration: {} iteration {}: correction {:.3f} mm, {:.3f} deg", toString(it.step),
                        it.iteration, it.correction_mm, radToDeg(it.correction_rad)));
      };
    }
    say("calibrating the laser tool (thesis 4.2), then the laser-sensor transform (4.4)");
    Result<CalibrationRun> run = runReferenceCalibration(CalibrationProcedure::kCombined, cal,
                                                         HandEyeSolver::kTranslation, control);
    if (!run.ok()) return run.error();
    const CalibrationResult& laser = run->laser_tool ? *run->laser_tool : run->result;
    for (const CalibrationResult* r : {&laser, static_cast<const CalibrationResult*>(&run->result)}) {
      if (!r->converged) {
        return Error::format(ErrorKind::kInconclusive, "the {} calibration did not converge: {}",
                             toString(r->procedure), r->error ? r->error->describe() : std::string("no error"));
      }
    }
    out.T_N_L_used = laser.estimate;
    out.T_N_S_used = laser.estimate * run->result.estimate;  // eq. 4.2
    say(fmt::format("calibrated in {:.1f} s of cell time: T_N_L {:.3f} mm and T_N_S {:.3f} mm from the mounting",
                    run->simulated_s, out.T_N_L_used.distanceTo(out.mounted.T_N_L),
                    out.T_N_S_used.distanceTo(out.mounted.T_N_S)));
    out.calibration = std::move(*run);
  } else {
    say("welding with the nominal tools (no calibration)");
  }
  TrackingExperiment weld = tracking;
  weld.T_N_L_mounted = out.mounted.T_N_L;
  weld.T_N_S_mounted = out.mounted.T_N_S;
  weld.T_N_L_believed = out.T_N_L_used;
  weld.T_N_S_believed = out.T_N_S_used;
  say(fmt::format("{} of the {} seam, then the weld (thesis 6.6)", toString(weld.mode), toString(weld.seam)));
  Result<TrackingExperimentResult> welded = runTrackingExperiment(weld, nullptr, progress);
  if (!welded.ok()) return welded.error();
  out.weld = std::move(*welded);
  return out;
}

}  // namespace rlw

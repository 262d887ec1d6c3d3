// calibration_experiment.cpp — tool calibrations on fresh emulated cells
// (rlw/emulator/calibration_experiment.hpp).
#include "rlw/emulator/calibration_experiment.hpp"

#include "rlw/calibration/calibration_setup.hpp"

namespace rlw {

Result<CalibrationRun> runReferenceCalibration(CalibrationProcedure procedure,
                                               const EmulatedCalibrationCellConfig& config, HandEyeSolver solver,
                                               const CalibrationControl& control) {
  Result<std::unique_ptr<EmulatedCalibrationCell>> made = EmulatedCalibrationCell::create(config);
  if (!made.ok()) return made.error();
  EmulatedCalibrationCell& cell = **made;
  CalibrationRun run;
  const Nanoseconds t0 = cell.cell().now();
  std::optional<LaserToolOutput> laser;
  if (procedure == CalibrationProcedure::kCombined) {
    Result<std::unique_ptr<ICalibration>> first =
        makeReferenceCalibration(CalibrationProcedure::kLaserTool, cell.setup(), solver);
    if (!first.ok()) return first.error();
    run.laser_tool = (*first)->run(cell.devices(), control);
    const Result<LaserToolOutput> output = laserToolOutput(*run.laser_tool);
    if (!output.ok()) {
      // The combined calibration cannot start: its result carries the laser tool's failure.
      run.result = *run.laser_tool;
      run.result.procedure = CalibrationProcedure::kCombined;
      run.truth = cell.truth().T_L_S;
      return run;
    }
    laser = *output;
  }
  Result<std::unique_ptr<ICalibration>> procedure_made = makeReferenceCalibration(procedure, cell.setup(), solver, laser);
  if (!procedure_made.ok()) return procedure_made.error();
  run.result = (*procedure_made)->run(cell.devices(), control);
  switch (procedure) {
    case CalibrationProcedure::kLaserTool: run.truth = cell.truth().tools.T_N_L; break;
    case CalibrationProcedure::kSensorTool: run.truth = cell.truth().tools.T_N_S; break;
    case CalibrationProcedure::kCombined: run.truth = cell.truth().T_L_S; break;
  }
  run.simulated_s = nsToSeconds(cell.cell().now() - t0);
  run.images = cell.camera().captures();
  return run;
}

std::vector<Pose> sensorObjectPlaces() {
  const Pose first = CalibrationSceneConfig{}.T_B_E_sensor;
  return {first, Pose::translation(620.0, -560.0, -400.0) * Pose::rotZ(0.0),
          Pose::translation(780.0, -240.0, -400.0) * Pose::rotZ(0.5 * kPi)};
}

}  // namespace rlw

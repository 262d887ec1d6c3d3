// calibration_setup.cpp — the reference procedures configured from a cell's setup
// (rlw/calibration/calibration_setup.hpp).
#include "rlw/calibration/calibration_setup.hpp"

namespace rlw {

LaserToolCalibrationConfig laserToolConfig(const CalibrationSetup& setup) {
  LaserToolCalibrationConfig c;
  c.T_N_L_nominal = setup.T_N_L_nominal;
  c.focal_offset_nominal_mm = setup.focal_offset_nominal_mm;
  c.T_B_R = setup.T_B_R_laser;
  c.object = setup.laser_object;
  return c;
}

SensorToolCalibrationConfig sensorToolConfig(const CalibrationSetup& setup, HandEyeSolver solver) {
  SensorToolCalibrationConfig c;
  c.T_N_S_nominal = setup.T_N_S_nominal;
  c.T_B_E = setup.T_B_E_sensor;
  c.object = setup.sensor_object;
  c.solver = solver;
  return c;
}

CombinedCalibrationConfig combinedConfig(const CalibrationSetup& setup, const LaserToolOutput& laser) {
  CombinedCalibrationConfig c;
  c.laser = laser;
  c.T_L_S_nominal = setup.T_N_L_nominal.inverse() * setup.T_N_S_nominal;  // eq. 4.2
  c.T_B_R = setup.T_B_R_combined;
  c.object = setup.combined_object;
  return c;
}

Result<std::unique_ptr<ICalibration>> makeReferenceCalibration(CalibrationProcedure procedure,
                                                               const CalibrationSetup& setup, HandEyeSolver solver,
                                                               const std::optional<LaserToolOutput>& laser) {
  switch (procedure) {
    case CalibrationProcedure::kLaserTool: {
      Result<std::unique_ptr<LaserToolCalibration>> made = LaserToolCalibration::create(laserToolConfig(setup));
      if (!made.ok()) return made.error();
      return std::unique_ptr<ICalibration>(std::move(*made));
    }
    case CalibrationProcedure::kSensorTool: {
      Result<std::unique_ptr<SensorToolCalibration>> made = SensorToolCalibration::create(sensorToolConfig(setup, solver));
      if (!made.ok()) return made.error();
      return std::unique_ptr<ICalibration>(std::move(*made));
    }
    case CalibrationProcedure::kCombined: {
      if (!laser) {
        return Error(ErrorKind::kInvalidArgument,
                     "the combined calibration needs the laser tool calibration's result (camera model, T_N_L, d)");
      }
      Result<std::unique_ptr<CombinedCalibration>> made = CombinedCalibration::create(combinedConfig(setup, *laser));
      if (!made.ok()) return made.error();
      return std::unique_ptr<ICalibration>(std::move(*made));
    }
  }
  return Error(ErrorKind::kInvalidArgument, "unknown calibration procedure");
}

}  // namespace rlw

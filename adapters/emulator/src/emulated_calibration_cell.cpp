// emulated_calibration_cell.cpp — the emulated cell set up for tool calibration
// (rlw/emulator/emulated_calibration_cell.hpp).
#include "rlw/emulator/emulated_calibration_cell.hpp"

#include <cmath>

#include "rlw/core/random.hpp"

namespace rlw {
namespace {

// The host's idea of where an object stands: the truth moved and tilted a little, seeded.
Pose asPlaced(const Pose& truth, double error_mm, double tilt_rad, Random& rng) {
  const double a = rng.uniform(0.0, 2.0 * kPi);
  const double b = rng.uniform(0.0, 2.0 * kPi);
  const Eigen::Vector3d shift(error_mm * std::cos(a), error_mm * std::sin(a), 0.3 * error_mm * std::cos(b));
  const Eigen::Vector3d tilt_axis(std::cos(b), std::sin(b), 0.0);
  return Pose::translation(shift) * truth * Pose::rotation(tilt_axis, tilt_rad);
}

}  // namespace

Status EmulatedCalibrationCellConfig::validate() const noexcept {
  if (Status s = mounting.validate(); !s) return s;
  if (Status s = scene.validate(); !s) return s;
  if (Status s = camera.validate(); !s) return s;
  if (!(placement_error_mm >= 0.0 && placement_error_mm <= 5.0) ||
      !(placement_tilt_rad >= 0.0 && placement_tilt_rad <= degToRad(3.0))) {
    return Error(ErrorKind::kInvalidArgument,
                 "calibration cell: the placement error is 0 to 5 mm and its tilt 0 to 3 deg");
  }
  return {};
}

Result<std::unique_ptr<EmulatedCalibrationCell>> EmulatedCalibrationCell::create(
    const EmulatedCalibrationCellConfig& config) {
  if (Status valid = config.validate(); !valid) return valid.error();
  const MountedTools tools = mountTools(config.T_N_L_nominal, config.T_N_S_nominal, config.mounting);
  EmulatedCellConfig cell_config = EmulatedCellConfig::defaults();
  cell_config.robot = config.robot;
  cell_config.actual_model = config.actual_model;
  cell_config.actual_model_seed = config.actual_model_seed;
  cell_config.actual_model_magnitudes = config.actual_model_magnitudes;
  cell_config.T_N_L = tools.T_N_L;
  cell_config.T_N_S = tools.T_N_S;
  cell_config.seams.clear();
  cell_config.solids = CalibrationScene(config.scene).solids();
  cell_config.sensor.send_profile = true;
  cell_config.sensor.ideal = !config.sensor_noise;
  cell_config.seed = config.seed;
  cell_config.time_scale = config.time_scale;
  Result<std::unique_ptr<EmulatedCell>> cell = EmulatedCell::create(cell_config);
  if (!cell.ok()) return cell.error();
  return std::unique_ptr<EmulatedCalibrationCell>(new EmulatedCalibrationCell(config, tools, std::move(*cell)));
}

EmulatedCalibrationCell::EmulatedCalibrationCell(const EmulatedCalibrationCellConfig& config,
                                                 const MountedTools& tools, std::unique_ptr<EmulatedCell> cell)
    : config_(config), cell_(std::move(cell)), scene_(std::make_unique<CalibrationScene>(config.scene)) {
  EmulatedCameraConfig camera = config.camera;
  camera.seed = config.seed ^ 0x5CA7E9ULL;
  camera_ = std::make_unique<EmulatedCamera>(*cell_, *scene_, tools.T_N_P(), camera);
  truth_.tools = tools;
  truth_.T_L_S = tools.T_N_L.inverse() * tools.T_N_S;
  truth_.camera = config.camera.truth;
  // The host's placements: the truth a little off, from the mounting's seed (the host measured
  // them once; the noise seed does not move them).
  Random rng(config.mounting.seed ^ 0x91ACE5ULL);
  setup_.T_N_L_nominal = config.T_N_L_nominal;
  setup_.T_N_S_nominal = config.T_N_S_nominal;
  setup_.focal_offset_nominal_mm = 0.0;
  setup_.laser_object = config.scene.laser_object;
  setup_.sensor_object = config.scene.sensor_object;
  setup_.combined_object = config.scene.combined_object;
  setup_.T_B_R_laser = asPlaced(config.scene.T_B_R_laser, config.placement_error_mm, config.placement_tilt_rad, rng);
  setup_.T_B_E_sensor = asPlaced(config.scene.T_B_E_sensor, config.placement_error_mm, config.placement_tilt_rad, rng);
  setup_.T_B_R_combined =
      asPlaced(config.scene.T_B_R_combined, config.placement_error_mm, config.placement_tilt_rad, rng);
}

CalibrationCell EmulatedCalibrationCell::devices() noexcept {
  CalibrationCell c;
  c.robot = &cell_->robot();
  c.clock = cell_.get();
  c.sensor = &cell_->sensor();
  c.camera = camera_.get();
  c.laser = &cell_->laser();
  return c;
}

}  // namespace rlw

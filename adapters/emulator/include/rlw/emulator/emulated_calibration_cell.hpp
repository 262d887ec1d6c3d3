// rlw/emulator/emulated_calibration_cell.hpp — EmulatedCalibrationCell: the emulated cell set up for
// tool calibration (thesis ch. 4; docs/emulator.md, "Calibration"): the cell with the head's tools
// mounted off their nominal (ToolMountDeviations), the calibration objects in the scene
// (CalibrationScene), the sensor sending profiles, and the coaxial camera (EmulatedCamera). It
// gives the calibration its devices (CalibrationCell), the host's knowledge (CalibrationSetup: the
// nominal tools, and the objects' placements as the host measured them, a little off the truth)
// and the truth a real cell lacks (CalibrationTruth).
#pragma once

#include <cstdint>
#include <memory>

#include "rlw/calibration/calibration_cell.hpp"
#include "rlw/calibration/calibration_setup.hpp"
#include "rlw/calibration/coaxial_camera_model.hpp"
#include "rlw/core/result.hpp"
#include "rlw/emulator/calibration_scene.hpp"
#include "rlw/emulator/emulated_camera.hpp"
#include "rlw/emulator/emulated_cell.hpp"
#include "rlw/emulator/tool_mounting.hpp"
#include "rlw/kinematics/actual_robot_model.hpp"
#include "rlw/kinematics/robot_spec.hpp"

namespace rlw {

/// What the emulator knows that a real cell does not.
struct CalibrationTruth {
  MountedTools tools;  ///< T_N_L, T_N_S and d as mounted
  Pose T_L_S;          ///< T_N_L⁻¹ · T_N_S
  CoaxialCameraModel camera;
};

struct EmulatedCalibrationCellConfig {
  RobotSpec robot = RobotSpec::rx90();
  /// The robot's actual geometry (thesis 3.5.3): nominal, or one of the three error models.
  ActualModelKind actual_model = ActualModelKind::kNominal;
  std::uint64_t actual_model_seed = 1;
  ActualModelMagnitudes actual_model_magnitudes;
  /// The nominal tools the host believes in (table 5.2) and how they are really mounted.
  Pose T_N_L_nominal = referenceLaserTool();
  Pose T_N_S_nominal = referenceSensorTool();
  ToolMountDeviations mounting;
  CalibrationSceneConfig scene;
  /// How far off the truth the host's placements of the objects are: each object's frame moved by
  /// this much in a seeded direction and tilted by this much about a seeded horizontal axis.
  double placement_error_mm = 0.4;
  double placement_tilt_rad = degToRad(0.3);
  EmulatedCameraConfig camera;
  /// The seed of the cell's noise: encoders, sensor, camera. The mounting has its own.
  std::uint64_t seed = 1;
  /// The sensor's noise and quantisation (table 3.1) on; false: ideal profiles.
  bool sensor_noise = true;
  /// The clock's time_scale (EmulatedCellConfig::time_scale): 0 simulated, 1 real time.
  double time_scale = 0.0;

  Status validate() const noexcept;
};

class EmulatedCalibrationCell {
 public:
  static Result<std::unique_ptr<EmulatedCalibrationCell>> create(const EmulatedCalibrationCellConfig& config);

  EmulatedCell& cell() noexcept { return *cell_; }
  EmulatedCamera& camera() noexcept { return *camera_; }
  CalibrationScene& scene() noexcept { return *scene_; }
  const EmulatedCalibrationCellConfig& config() const noexcept { return config_; }

  /// The devices, for ICalibration::run.
  CalibrationCell devices() noexcept;
  /// What the host knows.
  const CalibrationSetup& setup() const noexcept { return setup_; }
  const CalibrationTruth& truth() const noexcept { return truth_; }

 private:
  EmulatedCalibrationCell(const EmulatedCalibrationCellConfig& config, const MountedTools& tools,
                          std::unique_ptr<EmulatedCell> cell);

  EmulatedCalibrationCellConfig config_;
  std::unique_ptr<EmulatedCell> cell_;
  std::unique_ptr<CalibrationScene> scene_;
  std::unique_ptr<EmulatedCamera> camera_;
  CalibrationSetup setup_;
  CalibrationTruth truth_;
};

}  // namespace rlw

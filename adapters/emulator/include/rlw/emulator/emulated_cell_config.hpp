// rlw/emulator/emulated_cell_config.hpp — EmulatedCellConfig: everything that makes one emulated
// cell: the arm and its actual geometry (thesis 3.5.3), the elasticity of its links (6.5.2), the
// laser and sensor tools as mounted (table 5.2), the seams of the scene (3.5.1, 5.4), the sensor
// (3.5.2, 6.5.1), the clock's time_scale (docs/conventions.md, "Time"), the seed, the joint controller, the motion
// controller and the sizes of the streams.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "rlw/core/result.hpp"
#include "rlw/emulator/emulated_sensor_config.hpp"
#include "rlw/emulator/joint_controller.hpp"
#include "rlw/emulator/joint_elasticity_config.hpp"
#include "rlw/geometry/pose.hpp"
#include "rlw/job/reference_tools.hpp"
#include "rlw/kinematics/actual_robot_model.hpp"
#include "rlw/kinematics/joint_vector.hpp"
#include "rlw/kinematics/robot_spec.hpp"
#include "rlw/motion/motion_controller.hpp"
#include "rlw/seam/seam_model.hpp"
#include "rlw/sensor/solid_profile.hpp"

namespace rlw {

/// The scene's seams by default: the standard line seam (makeStandardSeam(kLine), default
/// parameters: 200 mm along x_H of kDefaultStandardSeamT_B_H), in B.
std::vector<SeamModel> defaultSeams();

struct EmulatedCellConfig {
  /// The nominal model the controller uses, and the joint limits.
  RobotSpec robot = RobotSpec::rx90();
  /// The geometry the arm really has, which moves the tools in the scene. Nominal by default, so
  /// that what a run measures is the generator and the joint controller alone.
  ActualModelKind actual_model = ActualModelKind::kNominal;
  std::uint64_t actual_model_seed = 1;
  ActualModelMagnitudes actual_model_magnitudes;
  /// When set, the controller corrects its IGM to first order with this identified model (thesis
  /// 7.2; rlw/kinematics/first_order_igm_correction.hpp): every setpoint of the generator, and
  /// IRobot::here(tool, frame) computes with this model's DGM. Empty: the nominal controller.
  std::optional<ActualRobotModel> identified_model;
  /// The laser tool T_N_L whose origin is the focal point the weld record follows.
  Pose T_N_L = referenceLaserTool();
  /// The sensor tool T_N_S as actually mounted: where the emulated sensor looks from.
  Pose T_N_S = referenceSensorTool();
  /// The seams of the scene, in B; the sensor reports the first it is onsheet on. May be empty.
  std::vector<SeamModel> seams = defaultSeams();
  /// Solids of the scene, in B (the calibration objects: rlw/emulator/calibration_scene.hpp): with
  /// sensor.send_profile, a profile falls on them before it falls on a seam. Empty by default.
  std::vector<ConvexSolid> solids;
  /// The laser-line seam sensor: spec, timing, faults, modes.
  EmulatedSensorConfig sensor;
  /// Motor-to-link elasticity of every joint: the encoders measure the motors, the tools follow
  /// the links.
  JointElasticityConfig elasticity;
  /// 0: as fast as possible, in lockstep; s > 0: follow the wall clock scaled by s.
  double time_scale = 0.0;
  /// Seed of every random number of the cell (the encoders' noise; the sensor's timing, noise and
  /// faults, each from a stream derived from it).
  std::uint64_t seed = 1;
  /// Where the arm rests when the cell starts: arm up, forearm forward, wrist bent down.
  JointVector q_initial_rad = jointsFromDegrees((JointVector() << 0.0, 0.0, 90.0, 0.0, 90.0, 0.0).finished());
  /// The setpoint generator; its cycle_ns is the controller cycle of the whole cell.
  MotionControllerConfig motion;
  JointControllerConfig joint_controller;
  /// Encoder resolution: the measured joints are the true ones plus uniform noise of ± one step,
  /// then quantised to the step.
  double encoder_resolution_rad = 1e-6;
  std::size_t sample_capacity = 2500;        ///< joint samples the controller keeps (10 s at 4 ms)
  std::size_t trigger_capacity = 2000;       ///< trigger events kept (10 s at 200 Hz)
  std::size_t weld_record_capacity = 30000;  ///< weld samples kept (2 min of firing)
  bool door_closed = true;                   ///< the laser interlock's door at the start

  /// The defaults above.
  static EmulatedCellConfig defaults() { return {}; }
  /// kInvalidArgument naming the first value out of range.
  Status validate() const noexcept;
};

}  // namespace rlw

// rlw/calibration/laser_tool_calibration.hpp — the laser tool calibration of thesis 4.2, the
// reference implementation of ICalibration for T_N_L (docs/calibration.md).
//
// Over the laser tool object (LaserToolObject at T_B_R), with the coaxial camera and the pilot:
//   1. orientation (4.15–4.32): pure translations of the nominal pilot frame P^n over the pinhole;
//      the pinhole's image displacements give c_x, c_y, φ and the optical axis, which turns P^n;
//      repeated until the turn is below orientation_threshold_rad;
//   2. focus and surface normal (4.33–4.38): over the mirror, the head moved along its axis — a
//      coarse scan taking the smallest reflection, then fine scans with a cubic fit; the drift of
//      the reflection tilts the head normal to the mirror (FocusNormalScan); the aligned pose
//      defines the object's plane and the optical axis in the image;
//   3. position (4.39–4.46): back over the pinhole in that plane, rotations of up to 20° about
//      the nominal pilot origin in eight directions, and two about its axis; the pinhole's image
//      gives the focus position in P^n, which moves P^n; repeated until the move is below
//      position_threshold_mm;
//   4. the pilot-to-YAG focal offset d (4.2.3, step 4): spot welds fired through ILaser at several
//      heights on the anodised plate, each imaged in focus; the smallest spot (a parabola through
//      their areas) is where the YAG focus met the plate.
// T_N_L = T_N_P^a · Trans(0, 0, d) (4.8–4.9). Every step reports its iterations; the robot is
// left at rest over the object (or where a cancellation found it).
#pragma once

#include <memory>
#include <string_view>

#include "rlw/calibration/calibration_motion.hpp"
#include "rlw/calibration/focus_normal_scan.hpp"
#include "rlw/calibration/i_calibration.hpp"
#include "rlw/calibration/laser_tool_object.hpp"
#include "rlw/core/result.hpp"
#include "rlw/core/units.hpp"
#include "rlw/geometry/pose.hpp"
#include "rlw/job/reference_tools.hpp"

namespace rlw {

struct LaserToolCalibrationConfig {
  /// The nominal laser tool, from the head's dimensions (4.2.3).
  Pose T_N_L_nominal = referenceLaserTool();
  /// The nominal pilot-to-YAG offset d: the nominal pilot frame is T_N_L_nominal · Trans(0, 0, −d).
  double focal_offset_nominal_mm = 0.0;
  /// Where the object stands: its frame R (the pinhole, z_R its normal), as far as it is known.
  Pose T_B_R;
  LaserToolObject object = LaserToolObject::laserTool();
  /// The angle about z_R at which the head's x axis lies over the object (x_L along x_R: 0).
  double head_rz_rad = 0.0;
  CalibrationMotion motion;

  // Step 1: translations of translation_xy_mm along ±x, ±y and the four diagonals, and of
  // ±translation_z_mm and half that along z of P^n; from the second iteration on, with the pinhole
  // brought to the image's centre, translation_xy_centred_mm in x and y.
  double translation_xy_mm = 1.0;
  double translation_xy_centred_mm = 3.0;
  double translation_z_mm = 5.0;
  int orientation_max_iterations = 4;
  double orientation_threshold_rad = degToRad(0.01);

  // Step 2.
  FocusNormalScan focus;

  // Step 3: `rotation_count` rotations of `rotation_angle_rad` about axes in the x-y plane of P^n,
  // equally spaced in direction (the thesis), and two of ±axial_rotation_rad about its z axis (RLW:
  // they show the focus' lateral position through sin θ, the tilts only through 1 − cos θ; 0: none).
  int rotation_count = 8;
  double rotation_angle_rad = degToRad(20.0);
  double axial_rotation_rad = degToRad(20.0);
  int position_max_iterations = 4;
  double position_threshold_mm = 0.005;

  // Step 4: `spot_count` spot welds `spot_spacing_mm` apart along x_R over the plate, at heights of
  // the pilot focus above it evenly spread over ±spot_half_range_mm, each `spot_duration_s` at
  // `spot_power_w` from `laser_station`. Off: d stays the nominal.
  bool measure_focal_offset = true;
  int spot_count = 9;
  double spot_half_range_mm = 3.0;
  double spot_spacing_mm = 2.5;
  double spot_power_w = 500.0;
  double spot_duration_s = 0.02;
  int laser_station = 1;

  /// Gray level at and above which a pixel belongs to the pinhole or a weld spot.
  int spot_threshold = 60;

  /// kInvalidArgument naming the first value out of range and the range allowed.
  Status validate() const noexcept;
};

class LaserToolCalibration final : public ICalibration {
 public:
  /// kInvalidArgument when the config does not validate.
  static Result<std::unique_ptr<LaserToolCalibration>> create(const LaserToolCalibrationConfig& config);

  CalibrationProcedure procedure() const noexcept override { return CalibrationProcedure::kLaserTool; }
  std::string_view implementation() const noexcept override { return "thesis"; }
  /// Needs the robot, the clock, the camera and (for step 4) the laser.
  CalibrationResult run(const CalibrationCell& cell, const CalibrationControl& control) override;

  const LaserToolCalibrationConfig& config() const noexcept { return config_; }

 private:
  explicit LaserToolCalibration(const LaserToolCalibrationConfig& config) : config_(config) {}
  LaserToolCalibrationConfig config_;
};

}  // namespace rlw

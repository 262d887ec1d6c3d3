// rlw/emulator/calibration_scene.hpp — the calibration objects of the emulated cell at their true
// poses (thesis 4.2.2 figure 4.4, 4.3.2 figure 4.17, 4.4.1 figure 4.30; docs/emulator.md,
// "Calibration"): the laser tool object (mirror, pinhole with its light, anodised plate), the
// two-edge sensor object and the combined object (spot, line source, mirror, plate, and a
// two-edge object on it). The geometry is the SDK's (LaserToolObject, TwoEdgeObject,
// CombinedObject): one definition for the procedures and the scene.
//
// The plates keep the marks of the laser: every cycle the weld record holds, the beam's axis is
// cut with each object's plane; where it meets a plate it burns a disk of the beam's radius there,
// w(δ) = sqrt(w0² + (δ θ)²) with δ the distance from the YAG focus along the beam (a flat-top
// beam: the mark is the beam's cross-section when the power reaches mark_min_power_w).
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "rlw/calibration/combined_object.hpp"
#include "rlw/calibration/laser_tool_object.hpp"
#include "rlw/calibration/two_edge_object.hpp"
#include "rlw/core/result.hpp"
#include "rlw/core/units.hpp"
#include "rlw/emulator/weld_sample.hpp"
#include "rlw/geometry/pose.hpp"
#include "rlw/sensor/solid_profile.hpp"

namespace rlw {

struct CalibrationSceneConfig {
  /// The laser tool object: its frame R (the pinhole) in B.
  Pose T_B_R_laser = Pose::translation(620.0, -300.0, -400.0) * Pose::rotZ(0.25 * kPi);
  LaserToolObject laser_object = LaserToolObject::laserTool();
  /// The two-edge object alone: its frame E (the corner) in B.
  Pose T_B_E_sensor = Pose::translation(720.0, -420.0, -400.0) * Pose::rotZ(0.25 * kPi);
  TwoEdgeObject sensor_object;
  /// The combined object: its frame R (the spot) in B; its two-edge object at T_R_E.
  Pose T_B_R_combined = Pose::translation(540.0, -420.0, -400.0) * Pose::rotZ(0.25 * kPi);
  CombinedObject combined_object;
  /// The YAG beam at the plate: waist radius, half angle, and the power that marks the anodising.
  double yag_waist_radius_mm = 0.15;
  double yag_half_angle_rad = 0.06;
  double mark_min_power_w = 50.0;

  Status validate() const noexcept;
};

/// One mark on a plate, in the object's frame R (z_R = 0).
struct PlateMark {
  Eigen::Vector2d centre_mm = Eigen::Vector2d::Zero();
  double radius_mm = 0.0;
};

/// One of the two objects with a plate, as the camera sees it.
struct CalibrationSurface {
  Pose T_B_R;
  LaserToolObject object;
  std::vector<PlateMark> marks;
};

class CalibrationScene {
 public:
  explicit CalibrationScene(const CalibrationSceneConfig& config);

  const CalibrationSceneConfig& config() const noexcept { return config_; }
  /// The laser tool object and the combined object's laser part, with their marks.
  std::span<const CalibrationSurface> surfaces() const noexcept { return surfaces_; }
  /// The two-edge objects (alone and on the combined object) as solids in B.
  std::vector<ConvexSolid> solids() const;
  /// Burns the marks of the weld samples after the last one seen (by time).
  void burn(std::span<const WeldSample> record);

 private:
  CalibrationSceneConfig config_;
  std::vector<CalibrationSurface> surfaces_;
  Nanoseconds burnt_until_ns_ = -1;
};

}  // namespace rlw

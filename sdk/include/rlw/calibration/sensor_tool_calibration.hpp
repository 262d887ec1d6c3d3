// rlw/calibration/sensor_tool_calibration.hpp — the sensor tool calibration of thesis 4.3, the
// reference implementation of ICalibration for T_N_S (docs/calibration.md).
//
// The sensor is put in about 13 poses over the two-edge object (TwoEdgeObject at T_B_E): rotations
// about the nominal sensor origin at T_E_S_centre, the object's place corrected after the first
// pose of each iteration from what the sensor saw there (so that a large initial error of the
// tool, the placement or the robot leaves the poses centred on the object; where the first pose
// misses the object, a bounded search around it finds it). At each, ten profiles are averaged into the
// intersections P1–P3 (profile_intersections.hpp) and the object's pose T_S_E (eq. 4.50–4.62,
// edge_object_pose.hpp); the flange pose comes from the robot (Here, the controller's nominal
// model). Park and Martin's least squares solves A X = X B over the consecutive poses (4.63–4.69,
// hand_eye.hpp), with the nominal rotation (the thesis) or the full solution. The poses are then
// made again about the new estimate, until it moves less than the thresholds.
#pragma once

#include <memory>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "rlw/calibration/calibration_motion.hpp"
#include "rlw/calibration/hand_eye.hpp"
#include "rlw/calibration/i_calibration.hpp"
#include "rlw/calibration/two_edge_object.hpp"
#include "rlw/core/result.hpp"
#include "rlw/core/units.hpp"
#include "rlw/geometry/euler_xyz.hpp"
#include "rlw/geometry/pose.hpp"
#include "rlw/job/reference_tools.hpp"

namespace rlw {

/// The thesis' 13 poses (4.3.4) as rotations about the sensor origin, X-Y-Z Euler: none, ±10°
/// about x, ±8° about y, ±15° about z, the four x-y diagonals at (±7°, ±6°), and ±10° about z
/// with ±5° about x.
std::vector<EulerXyz> defaultSensorCalibrationRotations();

/// The search of the object around the first pose: along the laser line (y_S) by ±1.5, ±3 and
/// ±4.5 mm, across it (x_S) and in height (z_S) by ±1.5 mm.
std::vector<Eigen::Vector3d> defaultSensorSearchOffsets();

struct SensorToolCalibrationConfig {
  /// The nominal sensor tool, from the head's dimensions (4.3.3, "Considerations").
  Pose T_N_S_nominal = referenceSensorTool();
  /// Where the object stands: its frame E (the corner), as far as it is known.
  Pose T_B_E;
  TwoEdgeObject object;
  /// The sensor over the object, the poses' centre: aligned with E, 5.5 mm along the ridge, the
  /// top face 1 mm above the middle of the height range.
  Pose T_E_S_centre = Pose::translation(5.5, 0.0, -3.0);
  std::vector<EulerXyz> rotations = defaultSensorCalibrationRotations();
  /// Where the first pose does not show the object (the tool, the placement and the robot's own
  /// errors add up to more than the faces' width), the sensor looks for it at these offsets of the
  /// centre pose in S, in this order, until one shows it; the object's place is corrected from
  /// there, and the first pose made again. Empty: no search.
  std::vector<Eigen::Vector3d> search_offsets_mm = defaultSensorSearchOffsets();
  int profiles_per_pose = 10;
  HandEyeSolver solver = HandEyeSolver::kTranslation;
  /// Converged when an iteration moves the estimate less than these (the sensor's noise moves it
  /// by about 0.01 mm; the full solution's rotation by about 0.1°, which the thesis avoids by
  /// keeping the nominal rotation).
  int max_iterations = 4;
  double threshold_mm = 0.02;
  double threshold_rad = degToRad(0.25);
  /// Points this near a kink of the profile are left out of the line fits.
  double kink_margin_mm = 0.3;
  CalibrationMotion motion;

  Status validate() const noexcept;
};

class SensorToolCalibration final : public ICalibration {
 public:
  static Result<std::unique_ptr<SensorToolCalibration>> create(const SensorToolCalibrationConfig& config);

  CalibrationProcedure procedure() const noexcept override { return CalibrationProcedure::kSensorTool; }
  std::string_view implementation() const noexcept override { return "thesis"; }
  /// Needs the robot, the clock and a sensor that sends profiles (SensorResult::profile_mm).
  CalibrationResult run(const CalibrationCell& cell, const CalibrationControl& control) override;

  const SensorToolCalibrationConfig& config() const noexcept { return config_; }

 private:
  explicit SensorToolCalibration(const SensorToolCalibrationConfig& config) : config_(config) {}
  SensorToolCalibrationConfig config_;
};

}  // namespace rlw

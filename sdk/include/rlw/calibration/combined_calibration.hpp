// rlw/calibration/combined_calibration.hpp — the combined laser and sensor calibration of thesis
// 4.4, the reference implementation of ICalibration for T_L_S (docs/calibration.md).
//
// With the laser tool calibrated (LaserToolOutput: T_N_L, the camera model, d), over the combined
// object (CombinedObject at T_B_R):
//   alignment — over its mirror, the focus and normal scans of the laser tool calibration's step 2
//     put the pilot focus on the surface with the optical axis along its normal (conditions 1, 3);
//   measurement — at several head positions over the spot (offsets in the x-y plane of L), one
//     camera image gives T_L_R (eq. 4.71): the spot's centre of gravity after thresholding and
//     erosion with a circular mask is ^L P_R's x and y, the line's angle by dilation,
//     skeletonisation and the Hough transform (4.72–4.73), refined by a straight-line fit through
//     the thresholded line, its rotation about z; ^L P_R's z is −d
//     (the surface is at the pilot focus, d above it the YAG focus); averaged profiles give T_E_S
//     (4.50–4.62); T_L_S = T_L_R · T_R_E · T_E_S (4.70), averaged over the positions.
// No robot pose enters T_L_S: errors of the robot's model do not reach it (4.4; a test shows it).
#pragma once

#include <memory>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "rlw/calibration/calibration_motion.hpp"
#include "rlw/calibration/combined_object.hpp"
#include "rlw/calibration/focus_normal_scan.hpp"
#include "rlw/calibration/i_calibration.hpp"
#include "rlw/calibration/laser_tool_output.hpp"
#include "rlw/core/result.hpp"
#include "rlw/core/units.hpp"
#include "rlw/geometry/pose.hpp"

namespace rlw {

/// The image-processing settings of 4.4.2 (figures 4.32–4.35).
struct CombinedImageProcessing {
  int threshold = 60;            ///< figure 4.32
  int erosion_diameter_px = 15;  ///< figure 4.33: above the line's width, below the spot's diameter
  double hough_half_range_rad = degToRad(10.0);  ///< figure 4.35: ±10° about the expected angle ...
  double hough_resolution_rad = degToRad(0.1);   ///< ... at 0.1°
  /// The thresholded line's pixels this near the Hough line refine its angle (RLW's addition: the
  /// accumulator's 0.1° would be 0.1 mm at the sensor, 55 mm along the line).
  double refine_band_px = 6.0;

  Status validate() const noexcept;
};

struct CombinedCalibrationConfig {
  /// The laser tool calibration's result (conditions 2–4 of 4.4.1).
  LaserToolOutput laser;
  /// The nominal T_L_S, from the nominal tools (eq. 4.2): where the sensor is expected.
  Pose T_L_S_nominal;
  /// Where the object stands: its frame R (the spot), as far as it is known.
  Pose T_B_R;
  CombinedObject object;
  /// The angle about z_R at which the head's x axis lies over the object.
  double head_rz_rad = 0.0;
  FocusNormalScan focus;
  /// The head positions, offsets of L in its x-y plane from over the spot (4.4.3, figure 4.36).
  std::vector<Eigen::Vector2d> head_offsets_mm = {{0.0, 0.0}, {1.0, 0.0}, {-1.0, 0.0}, {0.0, 1.0}, {0.0, -1.0}};
  int profiles_per_position = 10;
  CombinedImageProcessing image;
  double kink_margin_mm = 0.3;
  CalibrationMotion motion;

  Status validate() const noexcept;
};

class CombinedCalibration final : public ICalibration {
 public:
  static Result<std::unique_ptr<CombinedCalibration>> create(const CombinedCalibrationConfig& config);

  CalibrationProcedure procedure() const noexcept override { return CalibrationProcedure::kCombined; }
  std::string_view implementation() const noexcept override { return "thesis"; }
  /// Needs the robot, the clock, the camera, the laser (the pilot) and a sensor that sends profiles.
  CalibrationResult run(const CalibrationCell& cell, const CalibrationControl& control) override;

  const CombinedCalibrationConfig& config() const noexcept { return config_; }

 private:
  explicit CombinedCalibration(const CombinedCalibrationConfig& config) : config_(config) {}
  CombinedCalibrationConfig config_;
};

}  // namespace rlw

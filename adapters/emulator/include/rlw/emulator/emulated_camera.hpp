// rlw/emulator/emulated_camera.hpp — EmulatedCamera: the emulated cell's coaxial process camera,
// an ICamera (thesis 2.2.4, 4.2.1–4.2.2, 4.4.2; docs/emulator.md, "The coaxial camera").
//
// It rides on the welding head: from the laser tool as actually mounted it knows the pilot frame
// P = L · Trans(0, 0, −d) and its own frame C = P · rot(z, φ), and renders, at the controller time
// of the call, what lies under the head at the actual pose the links give
// (EmulatedCell::actualToolPose):
//   - the calibration objects' surfaces in the plane z_R = 0, each pixel seeing the point its ray
//     along −z_P meets (telecentric: a pixel at (x_C, y_C) looks along the optical axis): the
//     pinhole's light, the line source, the plates with the marks the laser left, the mirror;
//     their edges blurred by the defocus (blur_per_mm of the point's distance from the focal
//     plane z_P = 0);
//   - with the pilot on and its beam on a mirror, the pilot's reflection: the mirror image of the
//     pilot's focus (P's origin) seen where it lies laterally, a disk of radius
//     sqrt(w0² + (δ θ_p)²) for its distance δ from the focal plane, saturated up to
//     pilot_saturation_radius_mm and fading as 1/r² beyond;
// then adds seeded Gaussian noise and rounds to 8 bits. Pixel (u, v) shows the point
// x_C = (u − u_axis) / c_x, y_C = v_sign (v − v_axis) / c_y (CoaxialCameraModel): the truth the
// laser tool calibration has to find.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "rlw/calibration/coaxial_camera_model.hpp"
#include "rlw/core/result.hpp"
#include "rlw/core/random.hpp"
#include "rlw/core/units.hpp"
#include "rlw/geometry/pose.hpp"
#include "rlw/interfaces/i_camera.hpp"

namespace rlw {

class EmulatedCell;
class CalibrationScene;

struct EmulatedCameraConfig {
  int width_px = 640;
  int height_px = 480;
  /// The camera as it is (what the laser tool calibration must find): the thesis' table 4.1 scales
  /// and rotation, the optical axis a little off the image centre, a mirrored image.
  CoaxialCameraModel truth{59.8, 59.6, degToRad(-90.5), 331.7, 236.4, 1.0};
  /// What ICamera::info reports as c_x and c_y: the data sheet's, not the truth.
  double nominal_px_per_mm = 60.0;
  /// The blur of a point off the focal plane: radius per mm of distance (the camera's aperture).
  double blur_per_mm = 0.02;
  /// The pilot beam: its waist radius at the focus and its half angle.
  double pilot_waist_radius_mm = 0.03;
  double pilot_half_angle_rad = 0.05;
  /// Up to this radius the reflection saturates the chip (255); beyond it fades as 1/r².
  double pilot_saturation_radius_mm = 0.35;
  /// Gray levels: the black surface, the mirror, the plate, a mark, the pinhole's light, the line.
  double black_level = 12.0;
  double mirror_level = 6.0;
  double plate_level = 20.0;
  double mark_level = 200.0;
  double light_level = 230.0;
  double line_level = 210.0;
  /// Gaussian noise on every pixel, gray levels.
  double noise_sigma = 2.0;
  std::uint64_t seed = 1;

  Status validate() const noexcept;
};

class EmulatedCamera final : public ICamera {
 public:
  /// `cell` and `scene` must outlive the camera; `T_N_P` is the pilot frame as mounted.
  EmulatedCamera(EmulatedCell& cell, CalibrationScene& scene, const Pose& T_N_P, const EmulatedCameraConfig& config);
  ~EmulatedCamera() override;
  EmulatedCamera(const EmulatedCamera&) = delete;
  EmulatedCamera& operator=(const EmulatedCamera&) = delete;

  /// adapter_name "emulator", the size, the nominal scales.
  Result<CameraInfo> info() override;
  /// One image at the current controller time.
  Result<Image> capture() override;

  /// Images taken so far.
  std::uint64_t captures() const noexcept { return captures_; }

 private:
  EmulatedCell* cell_;
  CalibrationScene* scene_;
  Pose T_N_P_;
  EmulatedCameraConfig config_;
  std::vector<double> noise_;  ///< a table of N(0, σ) deviates, read row by row from seeded offsets
  std::vector<float> canvas_;  ///< the image being drawn, kept between images
  Random capture_rng_;
  std::uint64_t captures_ = 0;
};

}  // namespace rlw

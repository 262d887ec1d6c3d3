// rlw/calibration/coaxial_camera_model.hpp — CoaxialCameraModel: how the coaxial camera's pixels
// map to millimetres in the pilot frame P (thesis 4.2.1–4.2.2, eq. 4.10–4.12), as the laser tool
// calibration finds it.
//
// The camera frame C shares its origin and its z axis (the optical axis, pointing away from the
// workpiece) with P, turned about it by φ: R_P_C = rot(z, φ) (eq. 4.10). A point at (x_C, y_C) in C
// on the focal plane appears at pixel column u = u_axis + c_x x_C and row
// v = v_axis + s c_y y_C: c_x, c_y in pixels per mm (eq. 4.12, pixels need not be square), s = +1
// for the image as the chip sees it through the head's dichroic mirror (one reflection: mirrored
// against a direct view) and −1 for a direct view. (u_axis, v_axis) is where the optical axis
// meets the image: the pilot's reflection in a mirror normal to the beam at the focus (4.2.3,
// step 2; condition 2 of 4.4.1). The imaging is telecentric: a point off the focal plane appears
// at its lateral position, blurred (docs/calibration.md, "The optics").
#pragma once

#include <Eigen/Core>

namespace rlw {

struct CoaxialCameraModel {
  double c_x_px_per_mm = 60.0;
  double c_y_px_per_mm = 60.0;
  double phi_rad = 0.0;       ///< rotation of C about the optical axis in P (and L)
  double axis_u_px = 320.0;   ///< the optical axis in the image, column
  double axis_v_px = 240.0;   ///< and row
  double v_sign = 1.0;        ///< +1: mirrored image (through the dichroic mirror), −1: direct view

  /// A pixel displacement (du, dv) as a displacement in the x-y plane of P, mm.
  Eigen::Vector2d displacementInPilot(const Eigen::Vector2d& d_px) const noexcept;
  /// A pixel as a point in the focal plane of P relative to the optical axis, mm.
  Eigen::Vector2d pointInPilot(const Eigen::Vector2d& px) const noexcept;
  /// The pixel at which a point of P's x-y plane appears.
  Eigen::Vector2d pixelOf(const Eigen::Vector2d& p_pilot_mm) const noexcept;
  /// The angle, about z_P from x_P, of the direction an image direction (du, dv) shows.
  double angleInPilot(const Eigen::Vector2d& d_px) const noexcept;
};

}  // namespace rlw

// rlw/calibration/two_edge_object.hpp — TwoEdgeObject: the sensor tool calibration object of thesis
// 4.3.2 (figures 4.17–4.19): a solid whose three upper faces meet in one corner, the origin of its
// frame E, so that the laser plane of the sensor cuts three lines (figure 4.18) whose
// intersections P1, P2, P3 lie on the three edges ^E n_1, ^E n_2, ^E n_3 (eq. 4.51).
//
// In E (z_E up, away from the object): two roof faces A (y_E > 0) and B (y_E < 0) falling away
// from the ridge along x_E at the face slope σ, z = −|y| tan σ, cut by a top face falling along
// x_E at the top slope τ, z = −x tan τ. The ridge n_1 = x_E lies above the top face for x > 0, so
// P1 is virtual (the outer lines extrapolated); edges 2 = A ∩ top and 3 = B ∩ top are real:
//   n_1 = (1, 0, 0),   n_2 ∝ (1,  tan τ / tan σ, −tan τ),   n_3 ∝ (1, −tan τ / tan σ, −tan τ).
// The solid ends at x_E = 0 and x_E = length, y_E = ±half_width and z_E = −height. With the
// defaults the laser line crosses the top face at x_E ≈ 5.5 mm about 7 mm wide and each roof face
// over about 3 mm of the 14 mm line (docs/calibration.md, "The objects").
#pragma once

#include <array>

#include <Eigen/Core>

#include "rlw/core/units.hpp"

namespace rlw {

struct TwoEdgeObject {
  double face_slope_rad = degToRad(30.0);  ///< σ
  double top_slope_rad = degToRad(20.0);   ///< τ
  double length_mm = 14.0;
  double half_width_mm = 12.0;
  double height_mm = 15.0;

  /// The unit edge direction ^E n_i, i = 1 (the ridge, virtual), 2 (A ∩ top), 3 (B ∩ top).
  Eigen::Vector3d edge(int i) const noexcept;
  /// The solid as eight half-spaces n · x <= c in E, each (n_x, n_y, n_z, c) with n a unit outward
  /// normal: face A, face B, the top face, the bottom, the apex end, the far end, the two sides.
  std::array<Eigen::Vector4d, 8> halfSpaces() const noexcept;
};

}  // namespace rlw

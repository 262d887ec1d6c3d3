// rlw/calibration/pilot_orientation.hpp — step 1 of the laser tool calibration (thesis 4.2.3,
// eq. 4.15–4.32): the orientation of the actual pilot frame P^a, the camera's scale factors c_x,
// c_y and its rotation φ, from pure translations of the nominal pilot frame P^n while the camera
// watches the fixed pinhole.
//
// Derivation (docs/calibration.md): the head moves by Δ_i (in P^n, from the first pose); the
// pinhole, fixed in the world, moves by −Δ_i in P^n, by −R_C_Pn Δ_i in the camera frame, and its
// image by
//     δu_i = −c_x r_1 · Δ_i,        δv_i = −s c_y r_2 · Δ_i                       (4.18–4.20)
// with r_1, r_2 the first two rows of R_C_Pn and s the image's handedness (CoaxialCameraModel).
// Each is a linear system in three unknowns (c_x r_1, s c_y r_2), solved by least squares
// (4.21–4.24); c_x = |c_x r_1|, c_y = |c_y r_2| (4.25), r_3 = r_1 × r_2 / |r_1 × r_2| (4.27),
// r_1 = r_2 × r_3 (4.28). r_3 is the optical axis in P^n (4.30): if r_1 × r_2 points into the
// workpiece the image is a direct view (s = −1) and r_2 is negated. Then (4.30–4.32)
//     z_a = R_N_Pn r_3,   y_a = z_a × x_n / |z_a × x_n|,   x_a = y_a × z_a,
// keeping the nominal x axis as nearly as the new axis allows (the beam has no x of its own).
#pragma once

#include <span>

#include <Eigen/Core>

#include "rlw/core/result.hpp"

namespace rlw {

struct PilotOrientationFit {
  Eigen::Matrix3d R_C_Pn = Eigen::Matrix3d::Identity();  ///< rows r_1^c, r_2, r_3 (eq. 4.29)
  double c_x_px_per_mm = 0.0;
  double c_y_px_per_mm = 0.0;
  double v_sign = 1.0;  ///< +1 mirrored image, −1 direct view
  double residual_rms_px = 0.0;
};

/// From at least three translations Δ_i of P^n (mm, in P^n, not all in one plane) and the
/// pinhole's image displacements (δu_i, δv_i) (pixels) over the same moves. kInvalidArgument for
/// mismatched sizes, kSingular when the translations do not span space.
Result<PilotOrientationFit> fitPilotOrientation(std::span<const Eigen::Vector3d> translations_mm,
                                                std::span<const Eigen::Vector2d> displacements_px);

/// Eq. 4.31–4.32: the frame with z axis `z_a` (in N) whose x is the nominal's as nearly as z_a
/// allows — the laser frame's convention, since the beam has no x of its own.
Eigen::Matrix3d frameWithAxis(const Eigen::Matrix3d& R_N_Pn, const Eigen::Vector3d& z_a) noexcept;

/// R_N_Pa of eq. 4.30–4.32 from the nominal R_N_Pn and the fit's R_C_Pn.
Eigen::Matrix3d actualPilotOrientation(const Eigen::Matrix3d& R_N_Pn, const Eigen::Matrix3d& R_C_Pn) noexcept;

/// φ of eq. 4.10: the camera's rotation about the optical axis in P^a, R_Pa_C = rot(z, φ).
double cameraRotation(const Eigen::Matrix3d& R_N_Pn, const Eigen::Matrix3d& R_N_Pa,
                      const Eigen::Matrix3d& R_C_Pn) noexcept;

}  // namespace rlw

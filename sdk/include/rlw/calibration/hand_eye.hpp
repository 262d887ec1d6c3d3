// rlw/calibration/hand_eye.hpp — the hand-eye problem A X = X B of the sensor tool calibration
// (thesis eq. 4.3, 4.47–4.49, 4.63–4.69; Park and Martin 1994).
//
// A_i = T_Ni_Ni+1 = T_B_Ni⁻¹ T_B_Ni+1 (4.48), the flange's motion from the controller's nominal
// model; B_i = T_Si_Si+1 = T_Si_E T_Si+1_E⁻¹ (4.49), the sensor's motion measured on the object;
// X = T_N_S. The rotation (4.65) R_A R_X = R_X R_B: with α_i = log R_A, β_i = log R_B (rotation
// vectors) α_i = R_X β_i, whose least-squares rotation is R_X = (MᵀM)^(−1/2) Mᵀ with M = Σ β_i α_iᵀ
// (Park and Martin), computed as the rotation nearest to Mᵀ. The translation (4.64) minimises
// η = Σ |(R_A − I) p_X − (R_X p_B − p_A)|² (4.66): the stacked least squares C p_X = d of
// 4.67–4.69. kTranslation keeps the nominal rotation, as the thesis does ("the orientation of the
// nominal tool transformation is used and only the translational part will be calibrated");
// kFull solves the rotation first.
#pragma once

#include <span>
#include <string_view>

#include <Eigen/Core>

#include "rlw/core/result.hpp"
#include "rlw/geometry/pose.hpp"

namespace rlw {

enum class HandEyeSolver { kTranslation, kFull };

/// "translation", "full".
std::string_view toString(HandEyeSolver solver) noexcept;
/// kInvalidArgument listing the names allowed.
Result<HandEyeSolver> handEyeSolverFromName(std::string_view name);

struct HandEyeSolution {
  Pose X;
  /// RMS over the motions of |(R_A − I) p_X − (R_X p_B − p_A)|, mm.
  double translation_residual_rms_mm = 0.0;
  /// RMS over the motions of the angle between R_A R_X and R_X R_B, rad.
  double rotation_residual_rms_rad = 0.0;
};

/// X from the motion pairs (A_i, B_i). kInvalidArgument for mismatched sizes or fewer than two
/// motions; kSingular when the rotations do not determine X (all about one axis).
Result<HandEyeSolution> solveHandEye(std::span<const Pose> A, std::span<const Pose> B, HandEyeSolver solver,
                                     const Eigen::Matrix3d& R_X_nominal);

}  // namespace rlw

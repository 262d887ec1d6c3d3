// rlw/calibration/pilot_position.hpp — step 3 of the laser tool calibration (thesis 4.2.3,
// eq. 4.39–4.46): the position p = ^Pn P_Pa of the actual pilot focus in the nominal pilot frame,
// from rotations of the head about the nominal pilot origin while the camera watches the pinhole.
//
// Derivation (docs/calibration.md): after steps 1–2 P^n and P^a share their orientation, so
// T_Pn_Pa = Trans(p). The head moves from the base pose by the measured M_i = T_Pn0_Pni = [R_i, t_i]
// (a rotation, and what little translation the robot made). The pinhole, at q in P^a_0, is at
//     ^Pa_i R = R_iᵀ (q + p − t_i) − p
// in P^a_i (4.41–4.42 with t_i = 0). The camera measures its x and y, m_i, so two rows of
//     (R_iᵀ − I) p = m_i − R_iᵀ (q − t_i)
// per rotation form the linear system of 4.43–4.44 in p; q = (m_0, q_z) with q_z the pinhole's
// height in P^a_0, 0 once step 2 has focused on the object's plane. p's z is seen through the tilt
// of the rotations. At least two rotations about different axes; the thesis uses eight of up to 20°.
#pragma once

#include <span>

#include <Eigen/Core>

#include "rlw/core/result.hpp"
#include "rlw/geometry/pose.hpp"

namespace rlw {

struct PilotPositionFit {
  Eigen::Vector3d p_mm = Eigen::Vector3d::Zero();
  double residual_rms_mm = 0.0;
};

/// `motions[i]` = T_Pn0_Pni for the rotated poses i = 1 … n; `pinhole_mm[0]` the pinhole's x, y in
/// P^a at the base pose and `pinhole_mm[i]` at motion i (so pinhole_mm has one more element).
/// kInvalidArgument for mismatched sizes; kSingular when the rotations do not determine p.
Result<PilotPositionFit> fitPilotPosition(std::span<const Pose> motions,
                                          std::span<const Eigen::Vector2d> pinhole_mm,
                                          double pinhole_height_mm = 0.0);

}  // namespace rlw

// rlw/tracking/orientation_correction.hpp — the orientation correction of real-time seam tracking
// (thesis 6.6.2 eq. 6.32, 6.6.3 eq. 6.33–6.42): the orientation a seam location must have so that,
// when the laser focal point is on it, the sensor (l ahead) is on the nominal trajectory.
//
// Look-ahead (eq. 6.32): l = |^L P_S| = |^N P_S − ^N P_L|, the distance from the laser tool to the
// sensor tool. ^L P_S itself is the sensor's origin in the laser frame, R_N_Lᵀ (^N P_S − ^N P_L)
// (eq. 4.2), (55, 0, 0) mm for the thesis' tools.
//
// Correction, for a seam location T_F_G with the uncorrected orientation R^uncor:
//   1. the intersection ^F P_n(λ^int) of the nominal trajectory with the sphere of radius l around
//      ^F P_G, ahead of the nominal point nearest to it (eq. 6.33–6.38, sphere_intersection.hpp);
//   2. ^L P_n = R^uncorᵀ (^F P_n(λ^int) − ^F P_G) (eq. 6.40, a point: position and rotation);
//   3. R^rel rotates ^L P_S onto ^L P_n: angle θ = atan2(|^L P_S × ^L P_n|, ^L P_S · ^L P_n)
//      (eq. 6.41 written without the loss of accuracy of arccos near 0) about the unit axis
//      u = ^L P_S × ^L P_n / |…| (eq. 6.42 prints the factors the other way round, which turns the
//      sensor away from the nominal trajectory: docs/tracking.md, "Errata"); no rotation when
//      θ ≈ 0;
//   4. R^cor = R^uncor R^rel (eq. 6.39). Then ^F P_G + R^cor ^L P_S = ^F P_n(λ^int): the sensor
//      lies on the nominal trajectory.
// The two cases without an intersection (6.6.3): the nominal trajectory is shorter than l — no
// correction at all; the seam location lies within l of the end of the nominal trajectory (the
// sensor has passed its end) — the caller keeps the last correction it applied.
#pragma once

#include <memory>
#include <string_view>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "rlw/geometry/pose.hpp"
#include "rlw/seam/seam_location.hpp"
#include "rlw/seam/seam_model.hpp"
#include "rlw/seam/sphere_intersection.hpp"

namespace rlw {

/// l of eq. 6.32: |^N P_S − ^N P_L|, mm.
double lookAheadDistance(const Pose& T_N_S, const Pose& T_N_L) noexcept;
/// ^L P_S: the sensor's origin in the laser frame (eq. 4.2 with the two tools).
Eigen::Vector3d sensorInLaserFrame(const Pose& T_N_S, const Pose& T_N_L) noexcept;

/// R^rel of eq. 6.41–6.42: the rotation about an axis normal to both that turns the direction of
/// `from` into the direction of `to` (identity when they are already in line, or either is zero).
Eigen::Quaterniond relativeRotation(const Eigen::Vector3d& from, const Eigen::Vector3d& to) noexcept;

enum class CorrectionOutcome {
  kCorrected,        ///< R^rel from the intersection
  kNominalTooShort,  ///< the nominal trajectory is shorter than l: no correction
  kPastNominalEnd,   ///< the location is within l of the nominal trajectory's end: keep the last one
  kNotConverged,     ///< the intersection did not converge (or none was found ahead): keep the last one
};
std::string_view toString(CorrectionOutcome outcome) noexcept;

struct OrientationCorrectionResult {
  CorrectionOutcome outcome = CorrectionOutcome::kNotConverged;
  Eigen::Quaterniond R_rel = Eigen::Quaterniond::Identity();  ///< valid for kCorrected
  Eigen::Vector3d intersection_mm = Eigen::Vector3d::Zero();  ///< ^F P_n(λ^int), for kCorrected
  SeamLocation intersection_at;
  int iterations = 0;
};

class OrientationCorrector {
 public:
  /// For the nominal trajectory (in F) and ^L P_S (|^L P_S| = l > 0).
  OrientationCorrector(std::shared_ptr<const SeamModel> nominal, const Eigen::Vector3d& P_L_S,
                       const SphereQuery& query) noexcept;

  double lookAheadMm() const noexcept { return l_mm_; }
  /// The correction of a seam location whose position has the nominal point `nearest` (its
  /// projection on the nominal trajectory). Never allocates; moves its search hint forward.
  OrientationCorrectionResult correct(const Pose& T_F_G_uncorrected, const SeamLocation& nearest) noexcept;
  /// Forgets the search hint.
  void reset() noexcept { hint_ = 0; }

 private:
  std::shared_ptr<const SeamModel> nominal_;
  Eigen::Vector3d P_L_S_;
  double l_mm_;
  SphereQuery query_;
  std::size_t hint_ = 0;
};

}  // namespace rlw

// orientation_correction.cpp — look-ahead, the sphere intersection and R^rel
// (rlw/tracking/orientation_correction.hpp; thesis eq. 6.32–6.42).
#include "rlw/tracking/orientation_correction.hpp"

#include <cmath>

namespace rlw {

double lookAheadDistance(const Pose& T_N_S, const Pose& T_N_L) noexcept {
  return (T_N_S.position() - T_N_L.position()).norm();  // eq. 6.32
}

Eigen::Vector3d sensorInLaserFrame(const Pose& T_N_S, const Pose& T_N_L) noexcept {
  return (T_N_L.inverse() * T_N_S).position();
}

Eigen::Quaterniond relativeRotation(const Eigen::Vector3d& from, const Eigen::Vector3d& to) noexcept {
  const Eigen::Vector3d cross = from.cross(to);
  const double sin_part = cross.norm();  // |a||b| sin θ
  const double cos_part = from.dot(to);  // |a||b| cos θ
  if (sin_part <= 1e-15 * from.norm() * to.norm() && cos_part >= 0.0) return Eigen::Quaterniond::Identity();
  if (sin_part == 0.0) {
    // Opposite directions: any axis normal to `from` does; the one nearest z of the frame.
    Eigen::Vector3d axis = from.cross(Eigen::Vector3d::UnitX());
    if (axis.squaredNorm() < 1e-12 * from.squaredNorm()) axis = from.cross(Eigen::Vector3d::UnitY());
    return Eigen::Quaterniond(Eigen::AngleAxisd(3.14159265358979323846, axis.normalized()));
  }
  const double theta = std::atan2(sin_part, cos_part);  // eq. 6.41
  const Eigen::Vector3d u = cross / sin_part;            // eq. 6.42 (the corrected order)
  return Eigen::Quaterniond(Eigen::AngleAxisd(theta, u));
}

std::string_view toString(CorrectionOutcome outcome) noexcept {
  switch (outcome) {
    case CorrectionOutcome::kCorrected: return "corrected";
    case CorrectionOutcome::kNominalTooShort: return "nominal_too_short";
    case CorrectionOutcome::kPastNominalEnd: return "past_nominal_end";
    case CorrectionOutcome::kNotConverged: return "not_converged";
  }
  return "unknown";
}

OrientationCorrector::OrientationCorrector(std::shared_ptr<const SeamModel> nominal, const Eigen::Vector3d& P_L_S,
                                           const SphereQuery& query) noexcept
    : nominal_(std::move(nominal)), P_L_S_(P_L_S), l_mm_(P_L_S.norm()), query_(query) {}

OrientationCorrectionResult OrientationCorrector::correct(const Pose& T_F_G_uncorrected,
                                                          const SeamLocation& nearest) noexcept {
  OrientationCorrectionResult out;
  const SeamModel& nominal = *nominal_;
  if (nominal.length() < l_mm_) {  // first case of 6.6.3
    out.outcome = CorrectionOutcome::kNominalTooShort;
    return out;
  }
  const Eigen::Vector3d& P_G = T_F_G_uncorrected.position();
  const SphereIntersection hit = intersectSphereAhead(nominal, P_G, l_mm_, nearest, hint_, query_);
  out.iterations = hit.iterations;
  if (hit.outcome == SphereOutcome::kNoCrossing) {  // second case: the end is nearer than l
    out.outcome = CorrectionOutcome::kPastNominalEnd;
    return out;
  }
  if (!hit.found()) {
    out.outcome = CorrectionOutcome::kNotConverged;
    return out;
  }
  // eq. 6.40: the intersection in the laser frame placed at the uncorrected location.
  const Eigen::Vector3d P_L_n = T_F_G_uncorrected.orientation().conjugate() * (hit.point_mm - P_G);
  out.R_rel = relativeRotation(P_L_S_, P_L_n);
  out.intersection_mm = hit.point_mm;
  out.intersection_at = hit.location;
  out.outcome = CorrectionOutcome::kCorrected;
  return out;
}

}  // namespace rlw

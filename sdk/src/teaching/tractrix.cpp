// tractrix.cpp — the adapted tractrix prediction (rlw/teaching/tractrix.hpp; thesis eq. 5.4–5.6)
// and the teaching parameters (rlw/teaching/teaching_parameters.hpp).
#include "rlw/teaching/tractrix.hpp"

#include <cmath>
#include <string>

#include "rlw/sensor/seam_pose_in_sensor.hpp"

namespace rlw {

std::string_view toString(TeachingAlgorithm algorithm) noexcept {
  switch (algorithm) {
    case TeachingAlgorithm::kTractrix: return "tractrix";
    case TeachingAlgorithm::kPolyfit: return "polyfit";
  }
  return "unknown";
}

Result<TeachingAlgorithm> teachingAlgorithmFromName(std::string_view name) {
  if (name == "tractrix") return TeachingAlgorithm::kTractrix;
  if (name == "polyfit") return TeachingAlgorithm::kPolyfit;
  return Error::format(ErrorKind::kNotFound, "unknown teaching algorithm '{}'; algorithms are: tractrix, polyfit",
                       name);
}

Status TractrixParameters::validate() const noexcept {
  if (!(std::isfinite(step_mm) && step_mm > 0.0)) {
    return Error::format(ErrorKind::kInvalidArgument, "tractrix step {} mm must be positive", step_mm);
  }
  if (!(k_alpha >= 0.0 && k_alpha <= 1.0) || !(k_beta >= 0.0 && k_beta <= 1.0)) {
    return Error::format(ErrorKind::kInvalidArgument, "tractrix gains K_alpha {} and K_beta {} must lie in [0, 1]",
                         k_alpha, k_beta);
  }
  return {};
}

Status PolyfitParameters::validate() const noexcept {
  if (!(std::isfinite(step_mm) && step_mm > 0.0)) {
    return Error::format(ErrorKind::kInvalidArgument, "polyfit step {} mm must be positive", step_mm);
  }
  if (order < 0 || order > 5 || points < 1 || points < order || points > 128) {
    return Error::format(ErrorKind::kInvalidArgument,
                         "polyfit order n = {} and points m = {}: n from 0 to 5, m from max(1, n) to 128", order,
                         points);
  }
  if (!(k_gamma >= 0.0 && k_gamma <= 1.0)) {
    return Error::format(ErrorKind::kInvalidArgument, "polyfit gain K_gamma {} must lie in [0, 1]", k_gamma);
  }
  return {};
}

Pose tractrixPrediction(const Pose& T_F_G_p, const SensorFeatures& features, const LaserLineSensorSpec& spec,
                        const TractrixParameters& parameters) noexcept {
  const double theta = surfaceTiltFromLineAngle(features.srx_rad, spec.diode_angle_rad);
  const double c = std::cos(theta);
  const double s = std::sin(theta);
  const double y_G = features.sy_mm * c + features.sz_mm * s;   // the offset in G (argument of eq. 5.5)
  const double z_G = -features.sy_mm * s + features.sz_mm * c;  // (argument of eq. 5.6)
  const double ds = parameters.step_mm;
  const double alpha = parameters.k_alpha * std::atan(y_G / ds);  // eq. 5.5
  const double beta = -parameters.k_beta * std::atan(z_G / ds);   // eq. 5.6, sign for z out of the sheet
  return T_F_G_p * Pose::rotZ(alpha) * Pose::rotY(beta) * Pose::translation(ds, 0.0, 0.0);  // eq. 5.4
}

}  // namespace rlw

// focus_normal_fit.cpp — the focus and the mirror's normal from the pilot's reflection, eq.
// 4.33–4.38 (rlw/calibration/focus_normal_fit.hpp).
#include "rlw/calibration/focus_normal_fit.hpp"

#include <algorithm>
#include <cmath>

#include "rlw/calibration/least_squares.hpp"

namespace rlw {

Result<std::size_t> smallestSpot(std::span<const double> areas) {
  if (areas.empty()) return Error(ErrorKind::kInvalidArgument, "focus scan: no spot sizes");
  return static_cast<std::size_t>(std::min_element(areas.begin(), areas.end()) - areas.begin());
}

Result<FocusFit> cubicFocusFit(std::span<const double> dz_mm, std::span<const double> areas) {
  if (dz_mm.size() != areas.size() || dz_mm.size() < 5) {
    return Error::format(ErrorKind::kInvalidArgument,
                         "focus fit: {} heights and {} spot sizes; give at least 5 pairs", dz_mm.size(),
                         areas.size());
  }
  const Result<LeastSquaresSolution> fit = polynomialFit(dz_mm, areas, 3);
  if (!fit.ok()) return fit.error();
  const Eigen::VectorXd& c = fit->x;
  const double lo = *std::min_element(dz_mm.begin(), dz_mm.end());
  const double hi = *std::max_element(dz_mm.begin(), dz_mm.end());
  // S'(z) = c1 + 2 c2 z + 3 c3 z²; a minimum where S' = 0 and S'' = 2 c2 + 6 c3 z > 0.
  double best = polynomialValue(c, lo) <= polynomialValue(c, hi) ? lo : hi;
  const double a = 3.0 * c(3);
  const double b = 2.0 * c(2);
  const double k = c(1);
  const auto consider = [&](double z) {
    if (z >= lo && z <= hi && 2.0 * c(2) + 6.0 * c(3) * z > 0.0 &&
        polynomialValue(c, z) <= polynomialValue(c, best)) {
      best = z;
    }
  };
  if (std::abs(a) < 1e-12 * (std::abs(b) + std::abs(k) + 1e-300)) {
    if (b != 0.0) consider(-k / b);
  } else {
    const double disc = b * b - 4.0 * a * k;
    if (disc >= 0.0) {
      // The numerically stable pair of roots.
      const double q = -0.5 * (b + std::copysign(std::sqrt(disc), b));
      if (q != 0.0) consider(k / q);
      consider(q / a);
    }
  }
  FocusFit out;
  out.dz_min_mm = best;
  out.residual_rms = fit->residual_rms;
  return out;
}

Result<DriftFit> driftFit(std::span<const double> dz_mm, std::span<const Eigen::Vector2d> positions_mm) {
  if (dz_mm.size() != positions_mm.size() || dz_mm.size() < 3) {
    return Error::format(ErrorKind::kInvalidArgument,
                         "drift fit: {} heights and {} positions; give at least 3 pairs", dz_mm.size(),
                         positions_mm.size());
  }
  std::vector<double> x(positions_mm.size());
  std::vector<double> y(positions_mm.size());
  for (std::size_t i = 0; i < positions_mm.size(); ++i) {
    x[i] = positions_mm[i].x();
    y[i] = positions_mm[i].y();
  }
  const Result<LeastSquaresSolution> fx = polynomialFit(dz_mm, x, 1);  // eq. 4.35
  if (!fx.ok()) return fx.error();
  const Result<LeastSquaresSolution> fy = polynomialFit(dz_mm, y, 1);  // eq. 4.36
  if (!fy.ok()) return fy.error();
  DriftFit out;
  out.drift_mm_per_mm = {fx->x(1), fy->x(1)};
  out.residual_rms_mm = std::sqrt(fx->residual_rms * fx->residual_rms + fy->residual_rms * fy->residual_rms);
  return out;
}

Eigen::Vector3d mirrorNormalFromDrift(const Eigen::Vector2d& drift_mm_per_mm, double drift_per_tilt) noexcept {
  const double a = drift_mm_per_mm.norm();
  if (a == 0.0) return Eigen::Vector3d::UnitZ();
  // Telecentric (k < 0): |a| = (|k| / 2) sin 2θ exactly; the reflected beam's axis (k > 0):
  // |a| = (|k| / 2) tan 2θ — the thesis' 2γ = arctan(a_y), 2β = arctan(a_x) (eq. 4.37–4.38).
  const double ratio = 2.0 * a / std::abs(drift_per_tilt);
  const double theta = 0.5 * (drift_per_tilt < 0.0 ? std::asin(std::min(1.0, ratio)) : std::atan(ratio));
  // The normal's lateral part m_xy = a / k for small tilts: against the drift for negative k.
  const Eigen::Vector2d m_xy = std::copysign(1.0, drift_per_tilt) * std::sin(theta) * drift_mm_per_mm / a;
  return {m_xy.x(), m_xy.y(), std::cos(theta)};
}

}  // namespace rlw

// polyfit.cpp — the polyfit prediction (rlw/teaching/polyfit.hpp; thesis eq. 5.7–5.15) and the
// teaching buffers' seam trajectory (rlw/teaching/teaching_buffers.hpp).
#include "rlw/teaching/polyfit.hpp"

#include <algorithm>
#include <array>

#include "rlw/geometry/polynomial_fit.hpp"
#include "rlw/geometry/quaternion.hpp"
#include "rlw/teaching/teaching_buffers.hpp"

namespace rlw {

std::vector<Pose> TeachingBuffers::seamTrajectory() const {
  std::vector<Pose> out;
  out.reserve(size());
  for (std::size_t p = 0; p < size(); ++p) out.push_back(seamLocation(p));
  return out;
}

Result<Pose> polyfitPrediction(std::span<const Pose> seam_locations, const Pose& T_F_S_p,
                               const PolyfitParameters& parameters) noexcept {
  if (const Status valid = parameters.validate(); !valid) return valid.error();
  if (seam_locations.empty()) return Error(ErrorKind::kInvalidArgument, "polyfit needs at least one seam location");
  const std::size_t count = std::min<std::size_t>(static_cast<std::size_t>(parameters.points) + 1, seam_locations.size());
  const std::span<const Pose> window = seam_locations.last(count);
  Eigen::Vector3d direction;
  Eigen::Vector3d at;
  if (count == 1) {
    at = window[0].position();
    direction = window[0].transformVector(Eigen::Vector3d::UnitX());
  } else {
    std::array<Eigen::Vector3d, kMaxPolynomialFitPoints> positions;
    std::array<double, kMaxPolynomialFitPoints> steps;
    // The parameter is the chord length from the window's start: the thesis' teach step j (eq. 5.7)
    // times Δs while the steps are equal, and still the place along the seam when one is not (the
    // last step, shortened to end on the length: counted as a whole step it would be extrapolated
    // by the rest of one).
    for (std::size_t j = 0; j < count; ++j) {
      positions[j] = window[j].position();
      steps[j] = j == 0 ? 0.0 : steps[j - 1] + (positions[j] - positions[j - 1]).norm();
    }
    for (std::size_t j = 1; j < count; ++j) {
      if (!(steps[j] > steps[j - 1])) {
        return Error(ErrorKind::kInvalidArgument, "polyfit needs distinct seam locations: two coincide");
      }
    }
    const int order = std::min<int>(parameters.order, static_cast<int>(count) - 1);
    const Result<PolynomialFitValue> fit =
        fitPolynomial(std::span<const Eigen::Vector3d>(positions.data(), count),
                      std::span<const double>(steps.data(), count), order, steps[count - 1]);
    if (!fit.ok()) return fit.error();
    at = fit->value;               // p(p)
    direction = fit->derivative;   // ṗ(p), eq. 5.9
    if (direction.norm() < 1e-9) {
      return Error(ErrorKind::kInvalidArgument, "the polyfit polynomial has no direction: the seam locations coincide");
    }
  }
  const Eigen::Vector3d r_x = direction.normalized();                 // eq. 5.12
  const Eigen::Vector3d position = at + parameters.step_mm * r_x;     // eq. 5.10
  Eigen::Vector3d normal_sum = Eigen::Vector3d::Zero();
  for (const Pose& g : window) normal_sum += g.transformVector(Eigen::Vector3d::UnitZ());
  const Eigen::Vector3d r_z = normal_sum.normalized();                // eq. 5.11
  const Eigen::Vector3d y = r_z.cross(r_x);
  if (y.norm() < 1e-9) {
    return Error(ErrorKind::kInvalidArgument, "the polyfit direction is along the surface normal");
  }
  const Eigen::Vector3d r_y = y.normalized();                         // eq. 5.13
  const Eigen::Vector3d r_x_c = r_y.cross(r_z);                       // eq. 5.14
  Eigen::Matrix3d r;
  r.col(0) = r_x_c;
  r.col(1) = r_y;
  r.col(2) = r_z;                                                     // eq. 5.15
  const Eigen::Quaterniond predicted = quaternionFromRotation(r);
  const Eigen::Quaterniond orientation = slerp(T_F_S_p.orientation(), predicted, parameters.k_gamma);
  return Pose(position, orientation);
}

}  // namespace rlw

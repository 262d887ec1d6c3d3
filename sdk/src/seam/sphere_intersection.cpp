// sphere_intersection.cpp — the first point of the seam ahead at a distance r from a centre
// (rlw/seam/sphere_intersection.hpp; thesis eq. 6.33–6.38).
#include "rlw/seam/sphere_intersection.hpp"

#include <algorithm>
#include <cmath>

#include "bracketed_newton.hpp"

namespace rlw {

std::string_view toString(SphereOutcome outcome) noexcept {
  switch (outcome) {
    case SphereOutcome::kFound: return "found";
    case SphereOutcome::kNoCrossing: return "no_crossing";
    case SphereOutcome::kStartsOutside: return "starts_outside";
    case SphereOutcome::kNotConverged: return "not_converged";
  }
  return "unknown";
}

SphereIntersection intersectSphereAhead(const SeamModel& seam, const Eigen::Vector3d& centre, double radius,
                                        const SeamLocation& from, std::size_t& hint,
                                        const SphereQuery& query) noexcept {
  SphereIntersection out;
  const std::size_t count = seam.segmentCount();
  const auto distance = [&](const SeamLocation& at) { return (seam.position(at) - centre).norm(); };
  const double f_from = distance(from) - radius;
  if (f_from > 0.0) {
    out.outcome = SphereOutcome::kStartsOutside;
    return out;
  }
  // The segment to start at: the hint when it lies ahead of `from` and still starts inside.
  std::size_t segment = from.segment;
  double lambda_start = from.lambda;
  if (hint > from.segment && hint < count && distance({hint, 0.0}) <= radius) {
    segment = hint;
    lambda_start = 0.0;
  }
  for (; segment < count && out.segments_searched < query.max_segments; ++segment, lambda_start = 0.0) {
    ++out.segments_searched;
    const double f_end = distance({segment, 1.0}) - radius;  // eq. 6.35: |P_n+1 − c| ≥ r
    if (f_end < 0.0) continue;
    const double f_begin = distance({segment, lambda_start}) - radius;  // eq. 6.34, ≤ 0 here
    const CubicSegment& p = seam.positionCubic(segment);
    const double span = 1.0 - lambda_start;  // Newton on u ∈ [0, 1], λ = λ_start + u · span
    const auto f = [&](double u) { return (p.value(lambda_start + u * span) - centre).norm() - radius; };
    const auto df = [&](double u) {  // the exact derivative of |P − c| − r with respect to u
      const double lambda = lambda_start + u * span;
      const Eigen::Vector3d r = p.value(lambda) - centre;
      const double n = r.norm();
      return n > 0.0 ? span * r.dot(p.derivative(lambda)) / n : 0.0;
    };
    const detail::BracketedRoot root =
        detail::bracketedNewton(f, df, f_begin, f_end, query.tolerance_mm, query.max_iterations);
    out.location = {segment, lambda_start + root.lambda * span};
    out.point_mm = seam.position(out.location);
    out.iterations = root.iterations;
    out.outcome = root.converged ? SphereOutcome::kFound : SphereOutcome::kNotConverged;
    hint = segment;
    return out;
  }
  out.outcome = SphereOutcome::kNoCrossing;
  return out;
}

}  // namespace rlw

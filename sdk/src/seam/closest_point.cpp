// closest_point.cpp — projection of a point onto the seam spline (rlw/seam/closest_point.hpp).
#include "rlw/seam/closest_point.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rlw {
namespace {

struct SegmentFoot {
  double lambda = 0.0;
  double distance2 = std::numeric_limits<double>::infinity();
};

// The minimum of |P(λ) − p|² on one segment (local, from the best of five samples).
SegmentFoot footOnSegment(const CubicSegment& c, const Eigen::Vector3d& p, const ClosestPointQuery& query) noexcept {
  SegmentFoot best;
  for (int i = 0; i <= 4; ++i) {
    const double lambda = 0.25 * i;
    const double d2 = (c.value(lambda) - p).squaredNorm();
    if (d2 < best.distance2) best = {lambda, d2};
  }
  double lambda = best.lambda;
  for (int it = 0; it < query.max_iterations; ++it) {
    const Eigen::Vector3d r = c.value(lambda) - p;
    const Eigen::Vector3d d1 = c.derivative(lambda);
    const double g = r.dot(d1);  // ½ d(d²)/dλ
    const double speed2 = d1.squaredNorm();
    if (speed2 <= 0.0 || std::abs(g) <= query.tolerance_mm * std::sqrt(speed2)) break;
    const double g1 = speed2 + r.dot(c.secondDerivative(lambda));
    double step = g1 > 0.0 ? g / g1 : (g > 0.0 ? lambda : lambda - 1.0);  // not convex here: go to the end it points at
    bool improved = false;
    for (int halving = 0; halving <= 5; ++halving, step *= 0.5) {
      const double candidate = std::clamp(lambda - step, 0.0, 1.0);
      const double d2 = (c.value(candidate) - p).squaredNorm();
      if (d2 < best.distance2) {
        best = {candidate, d2};
        improved = candidate != lambda;
        lambda = candidate;
        break;
      }
    }
    if (!improved) break;  // at an end of the segment, or no step lowers d²: a minimum
  }
  return best;
}

}  // namespace

ClosestPointHint nearestBasePointHint(const SeamModel& seam, const Eigen::Vector3d& p) noexcept {
  ClosestPointHint hint;
  double best = std::numeric_limits<double>::infinity();
  const std::span<const SeamBasePoint> k = seam.basePoints();
  for (std::size_t n = 0; n < k.size(); ++n) {
    const double d = (k[n].position_mm - p).squaredNorm();
    if (d < best) {
      best = d;
      hint.segment = std::min(n, seam.segmentCount() - 1);
    }
  }
  return hint;
}

SeamProjection closestPoint(const SeamModel& seam, const Eigen::Vector3d& p, ClosestPointHint& hint,
                            const ClosestPointQuery& query) noexcept {
  SeamProjection out;
  const std::size_t count = seam.segmentCount();
  const std::size_t start = std::min(hint.segment, count - 1);
  SegmentFoot best;
  std::size_t best_segment = start;
  const auto consider = [&](std::size_t segment) {
    ++out.segments_searched;
    const BoundingSphere& bounds = seam.segmentBounds(segment);
    const double lower = (bounds.centre_mm - p).norm() - bounds.radius_mm;
    if (lower > 0.0 && lower * lower >= best.distance2) return false;  // nothing nearer in it
    const SegmentFoot foot = footOnSegment(seam.positionCubic(segment), p, query);
    if (foot.distance2 < best.distance2) {
      best = foot;
      best_segment = segment;
    }
    return true;
  };
  consider(start);
  int misses_up = 0;
  int misses_down = 0;
  for (std::size_t k = 1; out.segments_searched < query.max_segments; ++k) {
    const bool up = start + k < count && misses_up < 3;
    const bool down = k <= start && misses_down < 3;
    if (!up && !down) break;
    if (up) misses_up = consider(start + k) ? 0 : misses_up + 1;
    if (down && out.segments_searched < query.max_segments) misses_down = consider(start - k) ? 0 : misses_down + 1;
  }
  hint.segment = best_segment;
  out.location = {best_segment, best.lambda};
  out.point_mm = seam.position(out.location);
  out.distance_mm = std::sqrt(best.distance2);
  const Eigen::Vector3d offset = p - out.point_mm;
  if (best_segment == 0 && best.lambda == 0.0) {
    out.before_start = offset.dot(seam.derivative(out.location)) < 0.0;
  }
  if (best_segment + 1 == count && best.lambda == 1.0) {
    out.beyond_end = offset.dot(seam.derivative(out.location)) > 0.0;
  }
  return out;
}

}  // namespace rlw

// rlw/seam/closest_point.hpp — the point of the seam spline nearest to a point in space: the
// projection the tracker and the scoring use (the 3 mm rule of thesis 6.6.2, how far along the
// nominal trajectory a tool is, the lateral and focal error of a weld against the true seam).
//
// Per segment, d²(λ) = |P(λ) − p|² is minimised on [0, 1]: the best of five samples, then Newton on
// g(λ) = (P(λ) − p) · P'(λ) (g' = |P'|² + (P − p) · P''), clamped to the segment and accepted only
// when it lowers d² (halved up to five times otherwise). Segments are searched outward from the
// hint (n, n+1, n−1, …); a segment whose bounding sphere cannot hold a nearer point is skipped, and
// a direction is given up after three such segments in a row, so a point moving along the seam
// costs a few segments per call, and the answer is the nearest point of the stretch of seam
// around the hint (a seam that comes back on itself far from the hint is not looked at). Never
// allocates; bounded work (at most max_segments segments, max_iterations steps each).
#pragma once

#include <cstddef>

#include <Eigen/Core>

#include "rlw/seam/seam_location.hpp"
#include "rlw/seam/seam_model.hpp"

namespace rlw {

struct ClosestPointQuery {
  /// Newton steps per segment.
  int max_iterations = 20;
  /// Stop when |g| / |P'| (the tangential distance to the foot point) is below this, mm.
  double tolerance_mm = 1e-9;
  /// Segments looked at, at most.
  std::size_t max_segments = 64;
};

/// Where the search starts; closestPoint moves it to the segment of the answer.
struct ClosestPointHint {
  std::size_t segment = 0;
};

struct SeamProjection {
  SeamLocation location;
  Eigen::Vector3d point_mm = Eigen::Vector3d::Zero();  ///< P(λ) at the foot point
  double distance_mm = 0.0;                            ///< |p − P(λ)|
  /// The foot point is the first or the last base point and the point lies beyond it (its offset
  /// from the seam has a component along the tangent there).
  bool before_start = false;
  bool beyond_end = false;
  std::size_t segments_searched = 0;
};

/// A hint for a point with no history: the segment starting at the base point nearest to `p`
/// (a scan of every base point: for starting a search, not for every cycle).
ClosestPointHint nearestBasePointHint(const SeamModel& seam, const Eigen::Vector3d& p) noexcept;

/// The point of `seam` nearest to `p` around the hint (see the file comment). Never allocates.
SeamProjection closestPoint(const SeamModel& seam, const Eigen::Vector3d& p, ClosestPointHint& hint,
                            const ClosestPointQuery& query = {}) noexcept;

}  // namespace rlw

// rlw/seam/sphere_intersection.hpp — where the seam spline, going forward from a location, first
// reaches a given distance from a point: the intersection of the nominal trajectory with the
// sphere of radius l (the look-ahead) around a seam location, thesis 6.6.3, eq. 6.33–6.38.
//
// Segment search (eq. 6.34–6.35). From the segment of `from` forward, the first segment n with
// |P_n − c| ≤ r and |P_n+1 − c| ≥ r, where P_n and P_n+1 are its ends (on the first segment, P_n is
// the point at `from`). A hint, the segment of the previous intersection, lets a centre that moves
// forward along the seam skip the segments it has passed: the search starts there when that
// segment still starts inside the sphere.
//
// Root (eq. 6.36–6.38). f(λ) = |P(λ) − c| − r, Newton λ_j+1 = λ_j − f/f' until |f| < ε, the step
// halved while it leaves the segment or makes |f| grow (the thesis' two rules), and the bracket on
// which f changes sign bisected where no halved step helps (as in the plane intersection). The
// derivative is the exact f'(λ) = (P − c) · P' / |P − c|; the thesis' eq. 6.37 divides by |P'|
// instead, which is f' only where P − c is parallel to P' (docs/tracking.md, "Errata").
#pragma once

#include <cstddef>
#include <string_view>

#include <Eigen/Core>

#include "rlw/seam/seam_location.hpp"
#include "rlw/seam/seam_model.hpp"

namespace rlw {

enum class SphereOutcome {
  kFound,          ///< a point at distance r ahead of `from`
  kNoCrossing,     ///< the seam ahead never gets as far as r from the centre (it ends first)
  kStartsOutside,  ///< the seam at `from` is already farther than r from the centre
  kNotConverged,   ///< |f| ≥ ε after max_iterations
};
/// "found", "no_crossing", "starts_outside", "not_converged".
std::string_view toString(SphereOutcome outcome) noexcept;

struct SphereQuery {
  /// ε of eq. 6.38, mm (thesis: typically 0.1 mm).
  double tolerance_mm = 0.1;
  int max_iterations = 30;
  /// Segments looked at, at most.
  std::size_t max_segments = 512;
};

struct SphereIntersection {
  SphereOutcome outcome = SphereOutcome::kNoCrossing;
  SeamLocation location;                               ///< λ^int on its segment
  Eigen::Vector3d point_mm = Eigen::Vector3d::Zero();  ///< ^F P_n(λ^int)
  int iterations = 0;
  std::size_t segments_searched = 0;
  bool found() const noexcept { return outcome == SphereOutcome::kFound; }
};

/// The first point of `seam` at or after `from` whose distance from `centre` is `radius`.
/// `hint` is the segment to try first (see the file comment); it is moved to the answer's segment.
/// Never allocates.
SphereIntersection intersectSphereAhead(const SeamModel& seam, const Eigen::Vector3d& centre, double radius,
                                        const SeamLocation& from, std::size_t& hint,
                                        const SphereQuery& query = {}) noexcept;

}  // namespace rlw

// rlw/calibration/profile_intersections.hpp — the intersections P1, P2, P3 of the two-edge object's
// edges with the sensor's laser plane, from one profile (thesis 4.3.2, figure 4.18).
//
// The profile (s_y, s_z) crosses the object in three straight parts: the roof face on one side, the
// top face, the roof face on the other side. The two kinks are found as the pair of break points
// that minimise the summed squared residual of three straight-line fits (s_z on s_y; every split
// tried, each fit in constant time from running sums); the lines are then fitted again without the
// points within `margin_mm` of a kink. P2 and P3 are where the top line meets the outer lines, P1
// (virtual) where the outer lines meet. Each lies on the laser plane, s_x = s_z tan α (eq. 3.11).
#pragma once

#include <array>
#include <span>

#include <Eigen/Core>

#include "rlw/core/result.hpp"

namespace rlw {

/// s_z = a + b s_y in the laser plane.
struct ProfileLine {
  double a_mm = 0.0;
  double b = 0.0;
};

struct ProfileIntersections {
  /// P1 (outer ∩ outer, virtual), P2 (top ∩ the outer line on the side of edge 2), P3, in S.
  std::array<Eigen::Vector3d, 3> P_S;
  /// The fitted lines: the outer line at negative s_y, the top, the outer line at positive s_y.
  std::array<ProfileLine, 3> lines;
  double fit_rms_mm = 0.0;  ///< of the three final fits together
};

/// `edge2_at_positive_sy`: whether edge 2 (face A ∩ top) is met at the larger s_y — true when y_S
/// points roughly along y_E. kInvalidArgument when the profile has fewer than 30 points or a part
/// with fewer than 8 after the margins; kSingular for parallel lines.
Result<ProfileIntersections> profileIntersections(std::span<const Eigen::Vector2d> profile_mm,
                                                  double diode_angle_rad, bool edge2_at_positive_sy,
                                                  double margin_mm = 0.3);

}  // namespace rlw

// solid_profile.cpp — the laser-line profile of convex solids (rlw/sensor/solid_profile.hpp).
#include "rlw/sensor/solid_profile.hpp"

#include <cmath>
#include <limits>

namespace rlw {

ConvexSolid ConvexSolid::transformed(const Pose& T_a_b) const {
  ConvexSolid out;
  out.half_spaces.reserve(half_spaces.size());
  for (const Eigen::Vector4d& h : half_spaces) {
    // n_b · x_b <= c with x_b = R_ba (x_a − p_ab): (R_ab n_b) · x_a <= c + (R_ab n_b) · p_ab.
    const Eigen::Vector3d n = T_a_b.transformVector(h.head<3>());
    out.half_spaces.emplace_back(n.x(), n.y(), n.z(), h.w() + n.dot(T_a_b.position()));
  }
  return out;
}

void solidProfile(std::span<const ConvexSolid> solids_in_S, const LaserLineSensorSpec& spec, int columns,
                  std::vector<Eigen::Vector2d>& out) {
  if (columns < 2) return;
  const double tan_alpha = std::tan(spec.diode_angle_rad);
  const double half_line = 0.5 * spec.scan_line_mm;
  const double half_height = 0.5 * spec.height_range_mm;
  const Eigen::Vector3d d(tan_alpha, 0.0, 1.0);  // along the column's line per mm of s_z
  for (int k = 0; k < columns; ++k) {
    const double sy = -half_line + 2.0 * half_line * k / (columns - 1);
    const Eigen::Vector3d o(0.0, sy, 0.0);
    double best = -std::numeric_limits<double>::infinity();
    for (const ConvexSolid& solid : solids_in_S) {
      // The s_z interval inside every half-space: n · (o + s d) <= c.
      double lo = -std::numeric_limits<double>::infinity();
      double hi = std::numeric_limits<double>::infinity();
      for (const Eigen::Vector4d& h : solid.half_spaces) {
        const double nd = h.head<3>().dot(d);
        const double rest = h.w() - h.head<3>().dot(o);
        if (nd > 0.0) {
          hi = std::min(hi, rest / nd);
        } else if (nd < 0.0) {
          lo = std::max(lo, rest / nd);
        } else if (rest < 0.0) {
          hi = -std::numeric_limits<double>::infinity();  // parallel and outside
        }
      }
      if (lo <= hi) best = std::max(best, hi);
    }
    if (std::isfinite(best) && std::abs(best) <= half_height) out.emplace_back(sy, best);
  }
}

}  // namespace rlw

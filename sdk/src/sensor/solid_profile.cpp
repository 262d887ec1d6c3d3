// solid_profile.cpp — the laser-line profile of convex solids (rlw/sensor/solid_profile.hpp).
#include "rlw/sensor/solid_profile.hpp"

#include <algorithm>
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
  constexpr double kInf = std::numeric_limits<double>::infinity();
  // Per half-space, n · d along the column's line d = (tan α, 0, 1), and n_y: then for the column at
  // s_y the line x = (0, s_y, 0) + s_z d is inside where s_z (n · d) <= c − n_y s_y.
  struct Face {
    double nd, ny, c;
  };
  std::vector<Face> faces;
  std::vector<std::size_t> ends;  // one past each solid's last face
  for (const ConvexSolid& solid : solids_in_S) {
    for (const Eigen::Vector4d& h : solid.half_spaces) faces.push_back({h.x() * tan_alpha + h.z(), h.y(), h.w()});
    ends.push_back(faces.size());
  }
  for (int k = 0; k < columns; ++k) {
    const double sy = -half_line + 2.0 * half_line * k / (columns - 1);
    double best = -kInf;
    std::size_t begin = 0;
    for (const std::size_t end : ends) {
      double lo = -kInf;
      double hi = kInf;
      for (std::size_t f = begin; f < end; ++f) {
        const Face& face = faces[f];
        const double rest = face.c - face.ny * sy;
        if (face.nd > 0.0) {
          hi = std::min(hi, rest / face.nd);
        } else if (face.nd < 0.0) {
          lo = std::max(lo, rest / face.nd);
        } else if (rest < 0.0) {
          hi = -kInf;  // parallel and outside
        }
      }
      if (lo <= hi) best = std::max(best, hi);
      begin = end;
    }
    if (std::isfinite(best) && std::abs(best) <= half_height) out.emplace_back(sy, best);
  }
}

}  // namespace rlw

// two_edge_object.cpp — the edges and faces of the two-edge object (rlw/calibration/two_edge_object.hpp).
#include "rlw/calibration/two_edge_object.hpp"

#include <cmath>

namespace rlw {

Eigen::Vector3d TwoEdgeObject::edge(int i) const noexcept {
  if (i == 1) return Eigen::Vector3d::UnitX();
  const double t = std::tan(top_slope_rad);
  const double lateral = t / std::tan(face_slope_rad);
  return Eigen::Vector3d(1.0, i == 2 ? lateral : -lateral, -t).normalized();
}

std::array<Eigen::Vector4d, 8> TwoEdgeObject::halfSpaces() const noexcept {
  const double ss = std::sin(face_slope_rad);
  const double cs = std::cos(face_slope_rad);
  const double st = std::sin(top_slope_rad);
  const double ct = std::cos(top_slope_rad);
  return {{
      {0.0, ss, cs, 0.0},               // face A: z <= −y tan σ
      {0.0, -ss, cs, 0.0},              // face B: z <= y tan σ
      {st, 0.0, ct, 0.0},               // top: z <= −x tan τ
      {0.0, 0.0, -1.0, height_mm},      // bottom: z >= −height
      {-1.0, 0.0, 0.0, 0.0},            // the apex end: x >= 0
      {1.0, 0.0, 0.0, length_mm},       // the far end
      {0.0, 1.0, 0.0, half_width_mm},   // the sides
      {0.0, -1.0, 0.0, half_width_mm},
  }};
}

}  // namespace rlw

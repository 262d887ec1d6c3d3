// rlw/sensor/solid_profile.hpp — the laser-line profile of convex solids: what the sensor's camera
// sees where its laser plane falls on objects that are not seams — the two-edge calibration object
// of thesis 4.3.2 (figure 4.18), or any solid bounded by planes.
//
// A solid is the intersection of half-spaces n · x <= c (n a unit outward normal). Image column k
// looks at s_y = −scan/2 + scan · k / (columns − 1); on the laser plane (s_x = s_z tan α, eq. 3.11)
// that column is the line x(s_z) = (s_z tan α, s_y, s_z). The laser comes from above (the housing,
// +z_S): the profile point is where that line leaves the uppermost solid, the largest s_z inside
// any, kept when it lies in the height range |s_z| <= range/2. Columns that miss every solid, or
// meet one only outside the height range, give no point.
#pragma once

#include <span>
#include <vector>

#include <Eigen/Core>

#include "rlw/geometry/pose.hpp"
#include "rlw/sensor/laser_line_sensor_spec.hpp"

namespace rlw {

struct ConvexSolid {
  /// (n_x, n_y, n_z, c): the half-space n · x <= c, n of unit length.
  std::vector<Eigen::Vector4d> half_spaces;

  /// The same solid in another frame: given T_a_b and the solid in b, the solid in a.
  ConvexSolid transformed(const Pose& T_a_b) const;
};

/// The noise-free profile (s_y, s_z) of the solids, given in S, over `columns` image columns
/// (at least 2), in column order. Appends to `out`.
void solidProfile(std::span<const ConvexSolid> solids_in_S, const LaserLineSensorSpec& spec, int columns,
                  std::vector<Eigen::Vector2d>& out);

}  // namespace rlw

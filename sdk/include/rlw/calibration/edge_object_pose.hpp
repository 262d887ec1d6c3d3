// rlw/calibration/edge_object_pose.hpp — the sensor's pose on the two-edge object from the three
// intersections of one profile (thesis 4.3.2, eq. 4.50–4.62).
//
// ^E P_i = t_i ^E n_i (4.51). The distances between the intersections are the same in S and E, so
// the law of cosines in the three triangles of figure 4.20 gives
//     f_ij(t) = t_i² + t_j² − 2 t_i t_j (n_i · n_j) − d_ij² = 0,  (i, j) ∈ {(1,2), (1,3), (2,3)}  (4.53)
// with d_ij = |^S P_i − ^S P_j| — d_ij is the squared distance in the printed equation, which is
// dimensionally wrong as printed (docs/calibration.md, "Errata"). Newton–Raphson with the
// analytical Jacobian ∂f_ij/∂t_i = 2 t_i − 2 t_j n_i · n_j solves it from a start near the answer
// (several t fit the same triangle: the start picks the one the sensor is near). Then frame Z,
// origin P1, R_S_Z = rot(y, α) (its x the laser plane's normal, 4.54), has ^Z P_i = (0, y_i, z_i),
// and (4.55–4.58)
//     t_i n_i − t_1 n_1 = ^E_Z r_y y_i + ^E_Z r_z z_i,   i = 2, 3
// six equations for the columns r_y, r_z of R_E_Z (4.59; as printed its rows carry the indices 1
// and 2 where 2 and 3 are meant); they are normalised, r_x = r_y × r_z / |r_y × r_z| (4.60),
// r_z = r_x × r_y (4.61), and T_E_S = T_E_Z · T_Z_S (4.62) with ^E P_Z = t_1 n_1 (4.57).
#pragma once

#include <array>

#include <Eigen/Core>

#include "rlw/calibration/two_edge_object.hpp"
#include "rlw/core/result.hpp"
#include "rlw/geometry/pose.hpp"

namespace rlw {

/// t of eq. 4.53 from the intersections in S and the unit edges in E, starting at t0 (mm).
/// kSingular when the Jacobian is singular on the way, kTimeout (no convergence) after
/// max_iterations; converged means |Δt| < 1e-10 mm.
Result<Eigen::Vector3d> solveEdgeDistances(const std::array<Eigen::Vector3d, 3>& P_S,
                                           const std::array<Eigen::Vector3d, 3>& n_E,
                                           const Eigen::Vector3d& t0_mm, int max_iterations = 50);

/// T_E_S from the intersections in S, their distances t along the edges and the diode angle α
/// (eq. 4.54–4.62). kSingular for a degenerate triangle.
Result<Pose> sensorPoseFromIntersections(const std::array<Eigen::Vector3d, 3>& P_S, const Eigen::Vector3d& t_mm,
                                         const std::array<Eigen::Vector3d, 3>& n_E, double diode_angle_rad);

/// Both: t started from where the laser plane of the sensor at `T_E_S_guess` cuts the edges.
Result<Pose> sensorPoseOnObject(const std::array<Eigen::Vector3d, 3>& P_S, const TwoEdgeObject& object,
                                double diode_angle_rad, const Pose& T_E_S_guess);

}  // namespace rlw

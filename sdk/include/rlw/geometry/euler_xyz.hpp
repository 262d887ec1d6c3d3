// rlw/geometry/euler_xyz.hpp — X-Y-Z Euler angles, the Stäubli Rx Ry Rz convention
// (thesis 3.3.2, eq. 3.6; appendix B.3.2 with its errata (docs/errata.md): B.24–B.27 as printed are a Z-X-Z
// product and are not used).
//
//   R = rot(x, rx) · rot(y, ry) · rot(z, rz)
//
// Conversion back to angles returns rx, rz in (-π, π] and ry in [-π/2, π/2]. At ry = ±π/2
// (gimbal lock: |cos ry| below kGimbalLockCos) only rx ± rz is defined; the answer is then
// rx = 0 with the whole rotation about the common axis in rz. The thesis' own tools,
// [.. 0, 90, -90 deg], sit exactly there and come back unchanged.
#pragma once

#include <Eigen/Core>

namespace rlw {

/// X-Y-Z Euler angles in radians: rx = γ, ry = β, rz = φ of the thesis.
struct EulerXyz {
  double rx = 0.0;
  double ry = 0.0;
  double rz = 0.0;
};

/// |cos ry| below which the angles are treated as gimbal-locked.
inline constexpr double kGimbalLockCos = 1e-14;

/// R = rot(x, rx) · rot(y, ry) · rot(z, rz).
Eigen::Matrix3d rotationFromEulerXyz(const EulerXyz& angles) noexcept;

/// The angles of a rotation matrix (see the file comment for ranges and gimbal lock).
/// `r` must be a rotation matrix (orthonormal, det +1).
EulerXyz eulerXyzFromRotation(const Eigen::Matrix3d& r) noexcept;

}  // namespace rlw

// rlw/geometry/quaternion.hpp — unit-quaternion algebra used throughout RLW (thesis 3.3.1,
// appendix B.3.1; section 6.4.2 for slerp and squad; section 6.6.4 for averaging).
//
// Quaternions are Eigen::Quaterniond (w = q_s, (x, y, z) = q_v); the product is the Hamilton
// product of eq. B.22. q and −q are the same rotation. Functions that build a quaternion from a
// rotation return the one with w ≥ 0. Slerp takes the short way round; squad and its intermediate
// quaternions expect their keys brought into one hemisphere first (alignHemisphere), as every
// interpolation of orientation needs (docs/geometry.md).
#pragma once

#include <cstddef>
#include <span>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "rlw/core/result.hpp"

namespace rlw {

/// Quaternion of a rotation matrix by the branch of the largest of trace, r00, r11, r22
/// (all four branches of Shepperd's method; eq. B.18–B.21 is the first). Result has w ≥ 0.
Eigen::Quaterniond quaternionFromRotation(const Eigen::Matrix3d& r) noexcept;

/// Rotation matrix of a unit quaternion (eq. B.17).
Eigen::Matrix3d rotationFromQuaternion(const Eigen::Quaterniond& q) noexcept;

/// Unit quaternion of a rotation of `angle_rad` about `axis` (eq. 3.5); `axis` need not be unit
/// but must not be zero.
Eigen::Quaterniond quaternionFromAxisAngle(const Eigen::Vector3d& axis, double angle_rad) noexcept;

/// Axis and angle of a unit quaternion; angle in [0, π] (the short way), axis unit length.
/// For the identity the axis is x and the angle 0.
struct AxisAngle {
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();
  double angle_rad = 0.0;
};
AxisAngle axisAngleFromQuaternion(const Eigen::Quaterniond& q) noexcept;

/// Rotation vector (axis · angle) of the shortest rotation that q represents.
Eigen::Vector3d rotationVector(const Eigen::Quaterniond& q) noexcept;

/// log of a unit quaternion: the pure quaternion (0, u·θ/2), returned as its vector part.
/// Uses q as given (no hemisphere flip), so log(−q) differs from log(q).
Eigen::Vector3d quaternionLog(const Eigen::Quaterniond& q) noexcept;

/// exp of the pure quaternion (0, v): (cos|v|, v/|v| · sin|v|). Inverse of quaternionLog.
Eigen::Quaterniond quaternionExp(const Eigen::Vector3d& v) noexcept;

/// q^t = exp(t · log q) for a unit quaternion.
Eigen::Quaterniond quaternionPow(const Eigen::Quaterniond& q, double t) noexcept;

/// `q` or `−q`, whichever has a non-negative dot product with `reference`.
Eigen::Quaterniond alignHemisphere(const Eigen::Quaterniond& q,
                                   const Eigen::Quaterniond& reference) noexcept;

/// Angle of the shortest rotation from a to b, in [0, π].
double angularDistance(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) noexcept;

/// Spherical linear interpolation Slerp(q0, q1, t) = q0 (q0⁻¹ q1)^t (eq. 6.12), the short way.
Eigen::Quaterniond slerp(const Eigen::Quaterniond& q0, const Eigen::Quaterniond& q1, double t) noexcept;

/// Slerp without the hemisphere flip: follows q0 → q1 exactly as given. Used inside squad.
Eigen::Quaterniond slerpNoFlip(const Eigen::Quaterniond& q0, const Eigen::Quaterniond& q1,
                               double t) noexcept;

/// Intermediate quaternion of eq. 6.13 for key `q` between `prev` and `next`:
///   Qⁱ = Q exp(−(log(Q⁻¹ Q_next) + log(Q⁻¹ Q_prev)) / 4).
/// All three must be in one hemisphere (see alignHemisphere).
Eigen::Quaterniond squadIntermediate(const Eigen::Quaterniond& prev, const Eigen::Quaterniond& q,
                                     const Eigen::Quaterniond& next) noexcept;

/// Squad(q0, q1, s0, s1, t) of eq. 6.11:
///   Slerp(q0, q1, t) (Slerp(q0, q1, t)⁻¹ Slerp(s0, s1, t))^(2t(1−t)),
/// written equivalently as slerpNoFlip(Slerp(q0,q1,t), Slerp(s0,s1,t), 2t(1−t)).
Eigen::Quaterniond squad(const Eigen::Quaterniond& q0, const Eigen::Quaterniond& q1,
                         const Eigen::Quaterniond& s0, const Eigen::Quaterniond& s1, double t) noexcept;

/// Normalised quaternion average of eq. 6.47–6.48, after bringing every quaternion into the
/// hemisphere of the first (so the average always exists). Fails with kInvalidArgument for an
/// empty list.
Result<Eigen::Quaterniond> averageQuaternions(std::span<const Eigen::Quaterniond> quaternions) noexcept;

}  // namespace rlw

// rlw/geometry/pose.hpp — Pose: the location of one frame in another, as a position in mm and a
// unit quaternion (thesis 3.2, appendix B.1–B.2).
//
// Naming follows the thesis' ^a_b T (GUIDE, "Conventions"): a variable T_a_b is the pose of frame
// b in frame a, so T_a_b * T_b_c == T_a_c and T_a_b.transformPoint(p_b) == p_a.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "rlw/geometry/euler_xyz.hpp"

namespace rlw {

class Pose {
 public:
  /// The identity.
  Pose() noexcept : position_(Eigen::Vector3d::Zero()), orientation_(Eigen::Quaterniond::Identity()) {}
  /// A position and an orientation; the quaternion is normalised (and must not be zero).
  Pose(const Eigen::Vector3d& position_mm, const Eigen::Quaterniond& orientation) noexcept;
  /// A position and a rotation matrix (must be a rotation matrix).
  Pose(const Eigen::Vector3d& position_mm, const Eigen::Matrix3d& rotation) noexcept;
  /// A position and a quaternion kept bit for bit, not normalised again: for a pose rebuilt from
  /// its own components (the wire protocol sends a pose exactly). `unit` must be of unit length.
  static Pose fromUnitQuaternion(const Eigen::Vector3d& position_mm, const Eigen::Quaterniond& unit) noexcept;

  static Pose identity() noexcept { return {}; }
  /// Trans(x, y, z) of eq. B.13.
  static Pose translation(double x_mm, double y_mm, double z_mm) noexcept;
  static Pose translation(const Eigen::Vector3d& p_mm) noexcept;
  /// Rot(u, θ) of eq. B.14: a pure rotation about an axis through the origin.
  static Pose rotation(const Eigen::Vector3d& axis, double angle_rad) noexcept;
  static Pose rotX(double angle_rad) noexcept;
  static Pose rotY(double angle_rad) noexcept;
  static Pose rotZ(double angle_rad) noexcept;
  /// [x y z mm, rx ry rz rad] in the X-Y-Z Euler convention (Stäubli Rx Ry Rz).
  static Pose fromXyzEuler(const Eigen::Vector3d& position_mm, const EulerXyz& angles) noexcept;
  static Pose fromXyzEuler(double x_mm, double y_mm, double z_mm, double rx_rad, double ry_rad,
                           double rz_rad) noexcept;
  /// [x y z mm, rx ry rz deg] — the form of the thesis' tables; degrees only at the edges.
  static Pose fromXyzEulerDeg(double x_mm, double y_mm, double z_mm, double rx_deg, double ry_deg,
                              double rz_deg) noexcept;
  /// From an isometry (the linear part must be a rotation).
  static Pose fromIsometry(const Eigen::Isometry3d& t) noexcept;
  /// From a 4×4 homogeneous transformation matrix (eq. 3.4; the last row is ignored).
  static Pose fromMatrix(const Eigen::Matrix4d& t) noexcept;

  const Eigen::Vector3d& position() const noexcept { return position_; }
  const Eigen::Quaterniond& orientation() const noexcept { return orientation_; }
  Eigen::Matrix3d rotationMatrix() const noexcept;
  EulerXyz eulerXyz() const noexcept;
  Eigen::Isometry3d toIsometry() const noexcept;
  Eigen::Matrix4d toMatrix() const noexcept;

  /// Composition: (T_a_b * T_b_c) == T_a_c (eq. B.12).
  Pose operator*(const Pose& other) const noexcept;
  /// T_a_b.inverse() == T_b_a (eq. B.10).
  Pose inverse() const noexcept;
  /// A point given in frame b, expressed in frame a (eq. B.11).
  Eigen::Vector3d transformPoint(const Eigen::Vector3d& p_b) const noexcept;
  /// A direction given in frame b, expressed in frame a (rotation only).
  Eigen::Vector3d transformVector(const Eigen::Vector3d& v_b) const noexcept;

  /// Distance between the origins, in mm.
  double distanceTo(const Pose& other) const noexcept;
  /// Angle of the rotation between the orientations, in [0, π].
  double angleTo(const Pose& other) const noexcept;
  /// True when positions agree within `tol_mm` and orientations within `tol_rad`.
  bool isApprox(const Pose& other, double tol_mm = 1e-9, double tol_rad = 1e-12) const noexcept;

 private:
  struct Exact {};
  Pose(Exact, const Eigen::Vector3d& position_mm, const Eigen::Quaterniond& unit) noexcept
      : position_(position_mm), orientation_(unit) {}

  Eigen::Vector3d position_;
  Eigen::Quaterniond orientation_;
};

}  // namespace rlw

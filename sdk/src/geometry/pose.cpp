// pose.cpp — composition, inverse and conversions of Pose (rlw/geometry/pose.hpp; appendix B.2).
#include "rlw/geometry/pose.hpp"

#include "rlw/core/units.hpp"
#include "rlw/geometry/quaternion.hpp"
#include "rlw/geometry/rotation.hpp"

namespace rlw {

Pose::Pose(const Eigen::Vector3d& position_mm, const Eigen::Quaterniond& orientation) noexcept
    : position_(position_mm), orientation_(orientation.normalized()) {}

Pose::Pose(const Eigen::Vector3d& position_mm, const Eigen::Matrix3d& rotation) noexcept
    : position_(position_mm), orientation_(quaternionFromRotation(rotation)) {}  // already unit

Pose Pose::fromUnitQuaternion(const Eigen::Vector3d& position_mm, const Eigen::Quaterniond& unit) noexcept {
  return {Exact{}, position_mm, unit};
}

Pose Pose::translation(double x_mm, double y_mm, double z_mm) noexcept {
  return {Eigen::Vector3d(x_mm, y_mm, z_mm), Eigen::Quaterniond::Identity()};
}

Pose Pose::translation(const Eigen::Vector3d& p_mm) noexcept {
  return {p_mm, Eigen::Quaterniond::Identity()};
}

Pose Pose::rotation(const Eigen::Vector3d& axis, double angle_rad) noexcept {
  return {Eigen::Vector3d::Zero(), quaternionFromAxisAngle(axis, angle_rad)};
}

Pose Pose::rotX(double angle_rad) noexcept { return rotation(Eigen::Vector3d::UnitX(), angle_rad); }
Pose Pose::rotY(double angle_rad) noexcept { return rotation(Eigen::Vector3d::UnitY(), angle_rad); }
Pose Pose::rotZ(double angle_rad) noexcept { return rotation(Eigen::Vector3d::UnitZ(), angle_rad); }

Pose Pose::fromXyzEuler(const Eigen::Vector3d& position_mm, const EulerXyz& angles) noexcept {
  return {position_mm, rotationFromEulerXyz(angles)};
}

Pose Pose::fromXyzEuler(double x_mm, double y_mm, double z_mm, double rx_rad, double ry_rad,
                        double rz_rad) noexcept {
  return fromXyzEuler(Eigen::Vector3d(x_mm, y_mm, z_mm), EulerXyz{rx_rad, ry_rad, rz_rad});
}

Pose Pose::fromXyzEulerDeg(double x_mm, double y_mm, double z_mm, double rx_deg, double ry_deg,
                           double rz_deg) noexcept {
  return fromXyzEuler(x_mm, y_mm, z_mm, degToRad(rx_deg), degToRad(ry_deg), degToRad(rz_deg));
}

Pose Pose::fromIsometry(const Eigen::Isometry3d& t) noexcept {
  return {Eigen::Vector3d(t.translation()), Eigen::Matrix3d(t.linear())};
}

Pose Pose::fromMatrix(const Eigen::Matrix4d& t) noexcept {
  return {Eigen::Vector3d(t.block<3, 1>(0, 3)), Eigen::Matrix3d(t.block<3, 3>(0, 0))};
}

Eigen::Matrix3d Pose::rotationMatrix() const noexcept { return rotationFromQuaternion(orientation_); }

EulerXyz Pose::eulerXyz() const noexcept { return eulerXyzFromRotation(rotationMatrix()); }

Eigen::Isometry3d Pose::toIsometry() const noexcept {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = rotationMatrix();
  t.translation() = position_;
  return t;
}

Eigen::Matrix4d Pose::toMatrix() const noexcept { return toIsometry().matrix(); }

Pose Pose::operator*(const Pose& other) const noexcept {
  return {position_ + orientation_ * other.position_, orientation_ * other.orientation_};
}

Pose Pose::inverse() const noexcept {
  const Eigen::Quaterniond inv = orientation_.conjugate();
  return {-(inv * position_), inv};
}

Eigen::Vector3d Pose::transformPoint(const Eigen::Vector3d& p_b) const noexcept {
  return position_ + orientation_ * p_b;
}

Eigen::Vector3d Pose::transformVector(const Eigen::Vector3d& v_b) const noexcept {
  return orientation_ * v_b;
}

double Pose::distanceTo(const Pose& other) const noexcept {
  return (position_ - other.position_).norm();
}

double Pose::angleTo(const Pose& other) const noexcept {
  return angularDistance(orientation_, other.orientation_);
}

bool Pose::isApprox(const Pose& other, double tol_mm, double tol_rad) const noexcept {
  return distanceTo(other) <= tol_mm && angleTo(other) <= tol_rad;
}

}  // namespace rlw

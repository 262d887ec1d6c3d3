// mdh_chain.cpp — forward kinematics of a modified-DH chain (rlw/kinematics/mdh_chain.hpp).
#include "rlw/kinematics/mdh_chain.hpp"

#include "rlw/core/sin_cos.hpp"
#include "rlw/core/units.hpp"

namespace rlw {

MdhChain MdhChain::nominal(const RobotGeometry& g) noexcept {
  return MdhChain({MdhLink{0.0, 0.0, 0.0, 0.0}, MdhLink{-kPi / 2, 0.0, -kPi / 2, 0.0},
                   MdhLink{0.0, g.d3_mm, kPi / 2, 0.0}, MdhLink{kPi / 2, 0.0, 0.0, g.rl4_mm},
                   MdhLink{-kPi / 2, 0.0, 0.0, 0.0}, MdhLink{kPi / 2, 0.0, 0.0, 0.0}},
                  g.d6_mm);
}

std::array<Pose, kJointCount + 1> MdhChain::frames(const JointVector& q) const noexcept {
  std::array<Pose, kJointCount + 1> out;
  Pose T = Pose::identity();
  for (std::size_t j = 0; j < links_.size(); ++j) {
    const MdhLink& l = links_[j];
    T = T * Pose::rotX(l.alpha_rad) * Pose::translation(l.d_mm, 0.0, 0.0) *
        Pose::rotZ(q[static_cast<Eigen::Index>(j)] + l.theta0_rad) * Pose::translation(0.0, 0.0, l.r_mm);
    out[j] = T;
  }
  out[kJointCount] = T * Pose::translation(0.0, 0.0, flange_offset_mm_);
  return out;
}

Pose MdhChain::dgm(const JointVector& q) const noexcept {
  // frames() link by link, as rotation matrix and position (no quaternion per link) and the twelve
  // sines and cosines at once: T_j-1_j = (Rx(α) Rz(θ), (d, −r sin α, r cos α)).
  Eigen::Array<double, 2 * kJointCount, 1> angle;
  for (std::size_t j = 0; j < links_.size(); ++j) {
    angle[static_cast<Eigen::Index>(j)] = q[static_cast<Eigen::Index>(j)] + links_[j].theta0_rad;
    angle[static_cast<Eigen::Index>(j + kJointCount)] = links_[j].alpha_rad;
  }
  Eigen::Array<double, 2 * kJointCount, 1> s;
  Eigen::Array<double, 2 * kJointCount, 1> c;
  sinCos(angle, s, c);
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  for (std::size_t j = 0; j < links_.size(); ++j) {
    const auto t = static_cast<Eigen::Index>(j);
    const auto a = static_cast<Eigen::Index>(j + kJointCount);
    const MdhLink& l = links_[j];
    p += R * Eigen::Vector3d(l.d_mm, -l.r_mm * s[a], l.r_mm * c[a]);
    Eigen::Matrix3d link;
    link << c[t], -s[t], 0.0, c[a] * s[t], c[a] * c[t], -s[a], s[a] * s[t], s[a] * c[t], c[a];
    R = R * link;
  }
  p += flange_offset_mm_ * R.col(2);
  return Pose(p, R);
}

}  // namespace rlw

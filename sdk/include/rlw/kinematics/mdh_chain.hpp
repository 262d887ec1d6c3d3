// rlw/kinematics/mdh_chain.hpp — MdhChain: a six-joint serial chain in modified (Craig,
// Khalil–Kleinfinger) Denavit–Hartenberg parameters, followed by a fixed flange offset.
//
// Link j is T_{j-1}_j = Rot_x(α_j) · Trans_x(d_j) · Rot_z(θ_j) · Trans_z(r_j) with θ_j = q_j + θ0_j.
// MdhChain::nominal() is the RX chain checked against the symbolic DGM of app. C.1
// (docs/kinematics.md; dgm_test.cpp):
//   (α, d, θ0, r) = (0, 0, 0, 0), (−π/2, 0, −π/2, 0), (0, D3, π/2, 0), (π/2, 0, 0, RL4),
//                   (−π/2, 0, 0, 0), (π/2, 0, 0, 0), then Trans_z(D6) to the flange.
// It is the base of the "actual" robot models (actual_robot_model.hpp): encoder offsets are θ0
// errors, arm lengths d and r errors, link angles α errors (thesis 3.5.3).
#pragma once

#include <array>

#include "rlw/geometry/pose.hpp"
#include "rlw/kinematics/joint_vector.hpp"
#include "rlw/kinematics/robot_spec.hpp"

namespace rlw {

struct MdhLink {
  double alpha_rad = 0.0;  ///< α_j: twist about x_{j-1}
  double d_mm = 0.0;       ///< d_j: distance along x_{j-1}
  double theta0_rad = 0.0; ///< θ0_j: joint offset, θ_j = q_j + θ0_j
  double r_mm = 0.0;       ///< r_j: offset along z_j
};

class MdhChain {
 public:
  MdhChain(const std::array<MdhLink, kJointCount>& links, double flange_offset_mm) noexcept
      : links_(links), flange_offset_mm_(flange_offset_mm) {}

  /// The nominal chain of an RX-series arm (equals dgm() to rounding).
  static MdhChain nominal(const RobotGeometry& geometry) noexcept;

  const std::array<MdhLink, kJointCount>& links() const noexcept { return links_; }
  std::array<MdhLink, kJointCount>& links() noexcept { return links_; }
  double flangeOffsetMm() const noexcept { return flange_offset_mm_; }
  void setFlangeOffsetMm(double d6_mm) noexcept { flange_offset_mm_ = d6_mm; }

  /// T_B_N for joint positions q.
  Pose dgm(const JointVector& q) const noexcept;
  /// The frames T_B_j of joints 1…6 (index 0…5) and the flange (index 6): joint j turns about
  /// the z axis of frame j.
  std::array<Pose, kJointCount + 1> frames(const JointVector& q) const noexcept;

 private:
  std::array<MdhLink, kJointCount> links_;
  double flange_offset_mm_;
};

}  // namespace rlw

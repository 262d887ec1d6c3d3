// rlw/conformance/workspace.hpp — Workspace: the box of a robot's work frame within which the
// Robot.Motion suite may place its motions (docs/conformance.md, "Where the motions are"): a vendor
// whose arm cannot reach the suite's line, corner or random paths there says so, and the checks that
// would leave the box are not verified instead of failing on an unreachable pose.
#pragma once

#include <string>

#include <Eigen/Core>

namespace rlw::conformance {

struct Workspace {
  Eigen::Vector3d min_mm = Eigen::Vector3d::Constant(-1e9);  ///< in the work frame
  Eigen::Vector3d max_mm = Eigen::Vector3d::Constant(1e9);

  /// A box from its two corners (each coordinate ordered).
  static Workspace box(const Eigen::Vector3d& a_mm, const Eigen::Vector3d& b_mm) noexcept {
    return Workspace{a_mm.cwiseMin(b_mm), a_mm.cwiseMax(b_mm)};
  }
  bool contains(const Eigen::Vector3d& p_mm) const noexcept {
    return (p_mm.array() >= min_mm.array()).all() && (p_mm.array() <= max_mm.array()).all();
  }
  /// "[x0, x1] × [y0, y1] × [z0, z1] mm", for messages.
  std::string describe() const;
};

}  // namespace rlw::conformance

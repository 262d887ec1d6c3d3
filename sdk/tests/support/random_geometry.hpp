// random_geometry.hpp — seeded random rotations and poses for the SDK tests.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "rlw/core/random.hpp"
#include "rlw/geometry/pose.hpp"
#include "rlw/kinematics/joint_limits.hpp"

namespace rlw::test {

/// Uniformly distributed random unit quaternion (Shoemake's method).
inline Eigen::Quaterniond randomQuaternion(Random& rng) {
  const double u1 = rng.uniform01();
  const double u2 = rng.uniform(0.0, 2.0 * 3.141592653589793);
  const double u3 = rng.uniform(0.0, 2.0 * 3.141592653589793);
  const double a = std::sqrt(1.0 - u1);
  const double b = std::sqrt(u1);
  return {a * std::sin(u2), a * std::cos(u2), b * std::sin(u3), b * std::cos(u3)};
}

inline Pose randomPose(Random& rng, double extent_mm = 1000.0) {
  return {Eigen::Vector3d(rng.uniform(-extent_mm, extent_mm), rng.uniform(-extent_mm, extent_mm),
                          rng.uniform(-extent_mm, extent_mm)),
          randomQuaternion(rng)};
}

/// Joints drawn uniformly within the limits.
inline JointVector randomJointsWithinLimits(Random& rng, const JointLimits& lim) {
  JointVector q;
  for (int j = 0; j < kJointCount; ++j) q[j] = rng.uniform(lim.min_rad[j], lim.max_rad[j]);
  return q;
}

}  // namespace rlw::test

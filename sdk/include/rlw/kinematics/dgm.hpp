// rlw/kinematics/dgm.hpp — the nominal Direct Geometric Model of the Stäubli RX series:
// T_B_N = DGM(q), the flange frame N in the base frame B (thesis 3.5.3, eq. 3.29; app. C.1).
//
// The symbolic expressions of appendix C.1 (with the corrected S3 = sin q3, C3 = cos q3). They are
// proven equal to the modified Denavit–Hartenberg chain of MdhChain::nominal() by a test. The base
// frame B has its origin where the axes of joints 1 and 2 cross; at q = 0 the arm points straight
// up and the flange is at z = D3 + RL4 + D6. Allocation-free; 6 sin/cos pairs.
#pragma once

#include "rlw/geometry/pose.hpp"
#include "rlw/kinematics/joint_vector.hpp"
#include "rlw/kinematics/robot_spec.hpp"

namespace rlw {

/// The flange pose T_B_N for joint positions q (rad).
Pose dgm(const RobotGeometry& geometry, const JointVector& q) noexcept;

/// The same as a 4×4 homogeneous matrix (as the thesis writes it).
Eigen::Matrix4d dgmMatrix(const RobotGeometry& geometry, const JointVector& q) noexcept;

}  // namespace rlw

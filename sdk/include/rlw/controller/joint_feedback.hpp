// rlw/controller/joint_feedback.hpp — JointFeedback: what the joint level's encoders report at the
// end of a controller cycle (thesis 2.4.1: the CS8 measures the motor angles; 6.5.1: the measured
// joints that enter the joint buffer).
#pragma once

#include "rlw/kinematics/joint_vector.hpp"

namespace rlw {

struct JointFeedback {
  JointVector q_rad = JointVector::Zero();     ///< q_m, the measured joint positions
  JointVector qd_rad_s = JointVector::Zero();  ///< q̇_m, the measured joint velocities
};

}  // namespace rlw

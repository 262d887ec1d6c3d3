// dgm_test.cpp — the symbolic DGM of app. C.1 equals the modified-DH chain of MdhChain::nominal()
// (rlw/kinematics/dgm.hpp, rlw/kinematics/mdh_chain.hpp).
#include <gtest/gtest.h>

#include "rlw/core/random.hpp"
#include "rlw/core/units.hpp"
#include "rlw/kinematics/dgm.hpp"
#include "rlw/kinematics/mdh_chain.hpp"

namespace rlw {
namespace {

JointVector randomJoints(Random& rng) {
  JointVector q;
  for (int j = 0; j < kJointCount; ++j) q[j] = rng.uniform(-kPi, kPi);
  return q;
}

TEST(Dgm, ArmPointsStraightUpAtZero) {
  const Pose T_B_N = dgm(RobotSpec::rx90().geometry, JointVector::Zero());
  EXPECT_LT((T_B_N.position() - Eigen::Vector3d(0, 0, 985)).norm(), 1e-12);
  EXPECT_TRUE(T_B_N.orientation().isApprox(Eigen::Quaterniond::Identity(), 1e-15));
  EXPECT_NEAR(dgm(RobotSpec::rx130().geometry, JointVector::Zero()).position().z(), 1360.0, 1e-12);
}

TEST(Dgm, KnownPoseWithTheUpperArmHorizontal) {
  // q2 = 90° lays the upper arm along +x; q3 = −90° points the forearm back up; the wrist then
  // faces up, so the flange is at (D3, 0, RL4 + D6).
  const RobotGeometry g = RobotSpec::rx90().geometry;
  JointVector q = JointVector::Zero();
  q[1] = degToRad(90);
  q[2] = degToRad(-90);
  EXPECT_LT((dgm(g, q).position() - Eigen::Vector3d(450, 0, 535)).norm(), 1e-12);
  q[2] = 0.0;  // stretched horizontally
  EXPECT_LT((dgm(g, q).position() - Eigen::Vector3d(985, 0, 0)).norm(), 1e-12);
}

TEST(Dgm, SymbolicModelEqualsModifiedDhChain) {
  for (const RobotSpec& spec : {RobotSpec::rx90(), RobotSpec::rx130()}) {
    const MdhChain chain = MdhChain::nominal(spec.geometry);
    Random rng(1);
    for (int i = 0; i < 10000; ++i) {
      const JointVector q = randomJoints(rng);
      const Eigen::Matrix4d a = dgmMatrix(spec.geometry, q);
      const Eigen::Matrix4d b = chain.dgm(q).toMatrix();
      ASSERT_LT((a.block<3, 1>(0, 3) - b.block<3, 1>(0, 3)).norm(), 1e-9) << spec.name << " " << i;
      ASSERT_LT((a.block<3, 3>(0, 0) - b.block<3, 3>(0, 0)).cwiseAbs().maxCoeff(), 1e-13);
    }
  }
}

TEST(Dgm, RotationIsOrthonormal) {
  Random rng(2);
  for (int i = 0; i < 1000; ++i) {
    const Eigen::Matrix4d t = dgmMatrix(RobotSpec::rx90().geometry, randomJoints(rng));
    const Eigen::Matrix3d r = t.block<3, 3>(0, 0);
    ASSERT_LT((r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(), 1e-14);
    ASSERT_NEAR(r.determinant(), 1.0, 1e-14);
  }
}

}  // namespace
}  // namespace rlw

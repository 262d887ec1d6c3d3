// first_order_igm_correction_test.cpp — the first-order IGM correction of thesis 7.2 and the
// partially identified model (rlw/kinematics/first_order_igm_correction.hpp).
#include <cmath>

#include <gtest/gtest.h>

#include "../support/allocation_counter.hpp"
#include "rlw/core/random.hpp"
#include "rlw/core/units.hpp"
#include "rlw/kinematics/dgm.hpp"
#include "rlw/kinematics/first_order_igm_correction.hpp"

namespace rlw {
namespace {

// Not a namespace-scope constant: RobotSpec::rx90() must not run during static initialisation.
const RobotSpec& rx90Spec() {
  static const RobotSpec spec = RobotSpec::rx90();
  return spec;
}

// Joints of a working pose of the arm: lefty-above-positive, well inside the limits, the wrist
// centre at least 200 mm in front of the base axis and q5 at least 23° from the wrist singularity
// (near a singularity a small Cartesian correction is a large joint change, and first order is
// not enough).
JointVector workingPoseJoints(Random& rng) {
  const RobotGeometry& g = rx90Spec().geometry;
  for (;;) {
    JointVector q;
    q << rng.uniform(-1.0, 1.0), rng.uniform(-0.6, 0.6), rng.uniform(0.6, 2.0), rng.uniform(-1.5, 1.5),
        rng.uniform(0.4, 1.8), rng.uniform(-1.5, 1.5);
    if (g.d3_mm * std::sin(q[1]) + g.rl4_mm * std::sin(q[1] + q[2]) > 200.0) return q;
  }
}

double flangeMiss(const Pose& a, const Pose& b) { return (a.position() - b.position()).norm(); }

TEST(FirstOrderIgmCorrection, TheActualArmReachesThePoseAskedFor) {
  Random rng(7);
  for (const ActualModelKind kind :
       {ActualModelKind::kEncoderOffsets, ActualModelKind::kArmLengths, ActualModelKind::kLinkAngles}) {
    const ActualRobotModel actual = ActualRobotModel::generate(rx90Spec().geometry, kind, 3);
    const FirstOrderIgmCorrection correction = *FirstOrderIgmCorrection::create(rx90Spec(), actual);
    double worst_before = 0.0;
    double worst_after = 0.0;
    double worst_angle = 0.0;
    for (int k = 0; k < 300; ++k) {
      const JointVector q_n = workingPoseJoints(rng);
      const Pose T = dgm(rx90Spec().geometry, q_n);
      const Result<JointVector> q_c = correction.correct(q_n);
      ASSERT_TRUE(q_c.ok()) << q_c.error().message();
      worst_before = std::max(worst_before, flangeMiss(actual.dgm(q_n), T));
      worst_after = std::max(worst_after, flangeMiss(actual.dgm(*q_c), T));
      worst_angle = std::max(worst_angle, actual.dgm(*q_c).angleTo(T));
    }
    EXPECT_GT(worst_before, 0.2) << toString(kind);  // the uncorrected model error at the flange
    EXPECT_LT(worst_after, 5e-3) << toString(kind);  // first order: the error's change over the step (3 µm)
    EXPECT_LT(worst_angle, 1e-5) << toString(kind);
  }
}

TEST(FirstOrderIgmCorrection, WithTenPercentOfTheErrorLeftTheArmIsTenTimesCloser) {
  Random rng(8);
  const ActualRobotModel actual = ActualRobotModel::generate(rx90Spec().geometry, ActualModelKind::kEncoderOffsets, 5);
  const ActualRobotModel identified = partiallyIdentifiedModel(rx90Spec().geometry, actual, 0.1);
  const FirstOrderIgmCorrection correction = *FirstOrderIgmCorrection::create(rx90Spec(), identified);
  double before = 0.0;
  double after = 0.0;
  for (int k = 0; k < 300; ++k) {
    const JointVector q_n = workingPoseJoints(rng);
    const Pose T = dgm(rx90Spec().geometry, q_n);
    before += flangeMiss(actual.dgm(q_n), T);
    after += flangeMiss(actual.dgm(*correction.correct(q_n)), T);
  }
  EXPECT_NEAR(after / before, 0.1, 0.01);  // the errors are small: the tip error is linear in them
}

TEST(FirstOrderIgmCorrection, PartialIdentificationInterpolatesTheParameters) {
  const ActualRobotModel actual = ActualRobotModel::generate(rx90Spec().geometry, ActualModelKind::kArmLengths, 2);
  const JointVector q = jointsFromDegrees((JointVector() << 10, -20, 100, 30, 50, -40).finished());
  EXPECT_TRUE(partiallyIdentifiedModel(rx90Spec().geometry, actual, 0.0).dgm(q).isApprox(actual.dgm(q), 1e-12, 1e-14));
  EXPECT_TRUE(partiallyIdentifiedModel(rx90Spec().geometry, actual, 1.0).dgm(q).isApprox(dgm(rx90Spec().geometry, q), 1e-9, 1e-12));
  const ActualRobotModel tenth = partiallyIdentifiedModel(rx90Spec().geometry, actual, 0.1);
  EXPECT_NEAR(tenth.flangeOffsetError(), 0.9 * actual.flangeOffsetError(), 1e-12);
  EXPECT_NEAR(tenth.errors()[2].d_mm, 0.9 * actual.errors()[2].d_mm, 1e-12);
}

TEST(FirstOrderIgmCorrection, UncorrectInvertsCorrect) {
  Random rng(9);
  const ActualRobotModel actual = ActualRobotModel::generate(rx90Spec().geometry, ActualModelKind::kLinkAngles, 4);
  const FirstOrderIgmCorrection correction = *FirstOrderIgmCorrection::create(rx90Spec(), actual);
  for (int k = 0; k < 100; ++k) {
    const JointVector q_c = workingPoseJoints(rng);
    const Result<JointVector> q_n = correction.uncorrect(q_c);
    ASSERT_TRUE(q_n.ok());
    EXPECT_LT((*correction.correct(*q_n) - q_c).cwiseAbs().maxCoeff(), 1e-11);
  }
}

TEST(FirstOrderIgmCorrection, DoesNotAllocate) {
  const ActualRobotModel actual = ActualRobotModel::generate(rx90Spec().geometry, ActualModelKind::kEncoderOffsets, 1);
  const FirstOrderIgmCorrection correction = *FirstOrderIgmCorrection::create(rx90Spec(), actual);
  Random rng(1);
  const JointVector q = workingPoseJoints(rng);
  const test::AllocationCounter allocations;
  double sum = 0.0;
  for (int k = 0; k < 100; ++k) sum += (*correction.correct(q))[0];
  EXPECT_EQ(allocations.count(), 0U);
  EXPECT_TRUE(std::isfinite(sum));
}

}  // namespace
}  // namespace rlw

// actual_robot_model_test.cpp — the three actual-model kinds: zero errors equal the nominal DGM,
// seeded generation, magnitudes (rlw/kinematics/actual_robot_model.hpp).
#include <cmath>

#include <gtest/gtest.h>

#include "../support/random_geometry.hpp"

#include "rlw/core/random.hpp"
#include "rlw/core/units.hpp"
#include "rlw/kinematics/actual_robot_model.hpp"
#include "rlw/kinematics/dgm.hpp"

namespace rlw {
namespace {

using test::randomJointsWithinLimits;

// RMS flange position error of a model against the nominal DGM over random joints.
double rmsFlangeErrorMm(const ActualRobotModel& model, const RobotSpec& spec) {
  Random rng(99);
  double sum = 0;
  const int n = 2000;
  for (int i = 0; i < n; ++i) {
    const JointVector q = randomJointsWithinLimits(rng, spec.limits);
    sum += std::pow(model.dgm(q).distanceTo(dgm(spec.geometry, q)), 2);
  }
  return std::sqrt(sum / n);
}

TEST(ActualRobotModel, WithZeroErrorsEqualsTheNominalDgm) {
  const RobotSpec spec = RobotSpec::rx90();
  Random rng(1);
  const ActualModelMagnitudes zero{0.0, 0.0, 0.0};
  for (const ActualModelKind kind : {ActualModelKind::kNominal, ActualModelKind::kEncoderOffsets,
                                     ActualModelKind::kArmLengths, ActualModelKind::kLinkAngles}) {
    const ActualRobotModel model = ActualRobotModel::generate(spec.geometry, kind, 5, zero);
    for (int i = 0; i < 2000; ++i) {
      const JointVector q = randomJointsWithinLimits(rng, spec.limits);
      ASSERT_LT(model.dgm(q).distanceTo(dgm(spec.geometry, q)), 1e-9) << toString(kind);
      ASSERT_LT(model.dgm(q).angleTo(dgm(spec.geometry, q)), 1e-12);
    }
  }
}

TEST(MdhChain, TheDgmIsTheLastOfTheFramesOfTheChain) {
  // dgm() composes the links as matrices with the sines and cosines at once; frames() link by link
  // as poses, by the definition of the header. They agree for every kind of error.
  const RobotSpec spec = RobotSpec::rx90();
  Random rng(2);
  for (const ActualModelKind kind : {ActualModelKind::kNominal, ActualModelKind::kEncoderOffsets,
                                     ActualModelKind::kArmLengths, ActualModelKind::kLinkAngles}) {
    ActualModelMagnitudes large;  // errors large enough to matter: 2°, 5 mm, 2°
    large.encoder_offset_mean_abs_rad = degToRad(2.0);
    large.arm_length_sigma_mm = 5.0;
    large.link_angle_sigma_rad = degToRad(2.0);
    const MdhChain chain = ActualRobotModel::generate(spec.geometry, kind, 7, large).chain();
    for (int i = 0; i < 500; ++i) {
      const JointVector q = randomJointsWithinLimits(rng, spec.limits);
      const Pose by_frames = chain.frames(q)[kJointCount];
      ASSERT_LT(chain.dgm(q).distanceTo(by_frames), 1e-9) << toString(kind);
      ASSERT_LT(chain.dgm(q).angleTo(by_frames), 1e-12) << toString(kind);
    }
  }
}

TEST(ActualRobotModel, SameSeedSameModelOtherSeedOtherModel) {
  const RobotGeometry g = RobotSpec::rx90().geometry;
  const auto a = ActualRobotModel::generate(g, ActualModelKind::kEncoderOffsets, 17);
  const auto b = ActualRobotModel::generate(g, ActualModelKind::kEncoderOffsets, 17);
  const auto c = ActualRobotModel::generate(g, ActualModelKind::kEncoderOffsets, 18);
  for (std::size_t j = 0; j < kJointCount; ++j) {
    EXPECT_EQ(a.errors()[j].theta0_rad, b.errors()[j].theta0_rad);
  }
  EXPECT_NE(a.errors()[0].theta0_rad, c.errors()[0].theta0_rad);
}

TEST(ActualRobotModel, EncoderOffsetsAverageTheThesisMagnitude) {
  const RobotSpec spec = RobotSpec::rx90();
  double sum_abs = 0;
  int n = 0;
  double rms_sum = 0;
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    const auto m = ActualRobotModel::generate(spec.geometry, ActualModelKind::kEncoderOffsets, seed);
    for (const MdhLink& e : m.errors()) {
      EXPECT_EQ(e.alpha_rad, 0.0);
      EXPECT_EQ(e.d_mm, 0.0);
      EXPECT_EQ(e.r_mm, 0.0);
      EXPECT_GE(std::abs(radToDeg(e.theta0_rad)), 0.03 - 1e-12);
      EXPECT_LE(std::abs(radToDeg(e.theta0_rad)), 0.09 + 1e-12);
      sum_abs += std::abs(radToDeg(e.theta0_rad));
      ++n;
    }
    if (seed < 5) rms_sum += rmsFlangeErrorMm(m, spec);
  }
  EXPECT_NEAR(sum_abs / n, 0.06, 0.005);
  // "about 0.06° on average, giving roughly 0.5 mm flange error on an RX90" (thesis 5.6.3).
  const double rms = rms_sum / 5;
  EXPECT_GT(rms, 0.3);
  EXPECT_LT(rms, 1.5);
}

TEST(ActualRobotModel, ArmLengthErrorsMoveThePositionOnly) {
  const RobotSpec spec = RobotSpec::rx90();
  const auto m = ActualRobotModel::generate(spec.geometry, ActualModelKind::kArmLengths, 4);
  Random rng(2);
  double worst = 0;
  for (int i = 0; i < 500; ++i) {
    const JointVector q = randomJointsWithinLimits(rng, spec.limits);
    ASSERT_LT(m.dgm(q).angleTo(dgm(spec.geometry, q)), 1e-13);
    worst = std::max(worst, m.dgm(q).distanceTo(dgm(spec.geometry, q)));
  }
  EXPECT_GT(worst, 0.1);
  EXPECT_LT(worst, 3.0);
}

TEST(ActualRobotModel, LinkAngleErrorsTurnTheFlange) {
  const RobotSpec spec = RobotSpec::rx90();
  const auto m = ActualRobotModel::generate(spec.geometry, ActualModelKind::kLinkAngles, 4);
  const double rms = rmsFlangeErrorMm(m, spec);
  EXPECT_GT(rms, 0.1);
  EXPECT_LT(rms, 2.0);
  JointVector q;
  q << 0.1, 0.2, 0.3, 0.4, 0.5, 0.6;
  EXPECT_GT(m.dgm(q).angleTo(dgm(spec.geometry, q)), 1e-5);
}

TEST(ActualRobotModel, KindNamesRoundTrip) {
  for (const ActualModelKind k : {ActualModelKind::kNominal, ActualModelKind::kEncoderOffsets,
                                  ActualModelKind::kArmLengths, ActualModelKind::kLinkAngles}) {
    const auto back = actualModelKindFromName(toString(k));
    ASSERT_TRUE(back.ok());
    EXPECT_EQ(*back, k);
  }
  EXPECT_EQ(actualModelKindFromName("wobbly").error().kind(), ErrorKind::kNotFound);
}

}  // namespace
}  // namespace rlw

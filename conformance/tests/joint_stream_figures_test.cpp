// joint_stream_figures_test.cpp — the joint-stream figures on synthetic streams: exact motion
// passes, a velocity jump, a late velocity and a lost sample fail.
#include "rlw/conformance/joint_stream_figures.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "stream_support.hpp"

namespace rlw::conformance::test {
namespace {

TEST(TrapezoidResidual, ExactVelocitiesOfATrapezoidalProfileStayWithinTheBound) {
  const MotionRecord r = trapezoidalRecord(0.5, 0.5);
  const Figure f = trapezoidResidual(r, JointStream::kDesired);
  EXPECT_TRUE(f.passed()) << describe(f);
  EXPECT_LT(f.value, 0.6 * *f.threshold);
}

TEST(TrapezoidResidual, AVelocityHalfACycleLateFailsAtFullAcceleration) {
  MotionRecord r = trapezoidalRecord(1.0, 0.5);
  // Backward differences: the velocity of the middle of the last period, not of the sample.
  for (std::size_t k = 1; k < r.samples.size(); ++k) {
    r.samples[k].qd_desired_rad_s =
        (r.samples[k].q_desired_rad - r.samples[k - 1].q_desired_rad) / nsToSeconds(r.cycle_ns);
  }
  const Figure f = trapezoidResidual(r, JointStream::kDesired);
  EXPECT_FALSE(f.passed()) << describe(f);
  // The measured stream may be half a cycle late.
  for (JointSample& s : r.samples) {
    s.q_measured_rad = s.q_desired_rad;
    s.qd_measured_rad_s = s.qd_desired_rad_s;
  }
  EXPECT_TRUE(trapezoidResidual(r, JointStream::kMeasured).passed());
}

TEST(TrapezoidResidual, TheMeasuredBoundScalesWithTheEncoderStepTheRobotReports) {
  // Measured joints quantised to a step three times the bound that assumes the emulator's 1 µrad:
  // the quantisation alone leaves residuals of up to a step, beyond it.
  MotionRecord r = trapezoidalRecord(0.5, 0.5);
  const double kStep = 3.0 * *trapezoidResidual(r, JointStream::kMeasured).threshold;
  for (JointSample& s : r.samples) {
    for (Eigen::Index j = 0; j < 6; ++j) s.q_measured_rad[j] = kStep * std::round(s.q_desired_rad[j] / kStep);
    s.qd_measured_rad_s = s.qd_desired_rad_s;
  }
  const Figure assumed = trapezoidResidual(r, JointStream::kMeasured);
  EXPECT_FALSE(assumed.passed()) << describe(assumed);
  EXPECT_GT(assumed.value, 10.0 * kAssumedEncoderResolutionRad);
  r.encoder_resolution_rad = kStep;  // reported by the robot (RobotInfo)
  const Figure reported = trapezoidResidual(r, JointStream::kMeasured);
  EXPECT_TRUE(reported.passed()) << describe(reported);
  // Ten steps of the reported encoder in the bound (of whichever joint came nearest to it).
  EXPECT_GT(*reported.threshold, 10.0 * kStep);
}

TEST(VelocityJump, WithinTheAccelerationLimitPassesAndAStepFails) {
  MotionRecord r = trapezoidalRecord(0.99, 0.5);
  const Figure ok = velocityJump(r);
  EXPECT_TRUE(ok.passed()) << describe(ok);
  EXPECT_GT(ok.value, 0.9 * *ok.threshold);  // the profile accelerates at the limit
  r.samples[40].qd_desired_rad_s[4] += 0.5;
  const Figure bad = velocityJump(r);
  EXPECT_FALSE(bad.passed()) << describe(bad);
  EXPECT_NE(bad.where.find("joint 5"), std::string::npos) << bad.where;
}

TEST(SamplesLost, CountsTheMissingCycles) {
  MotionRecord r = trapezoidalRecord(0.5, 0.5);
  EXPECT_EQ(samplesLost(r).value, 0.0);
  r.samples.erase(r.samples.begin() + 10, r.samples.begin() + 13);
  const Figure f = samplesLost(r);
  EXPECT_EQ(f.value, 3.0);
  EXPECT_FALSE(f.passed());
}

TEST(DesiredJointMotion, ZeroAtRest) {
  MotionRecord r = trapezoidalRecord(0.5, 0.5);
  r.samples.resize(1);
  r.samples.resize(20, r.samples.front());
  EXPECT_TRUE(desiredJointMotion(r).passed());
  r.samples.back().q_desired_rad[0] += 1e-9;
  EXPECT_FALSE(desiredJointMotion(r).passed());
}

}  // namespace
}  // namespace rlw::conformance::test

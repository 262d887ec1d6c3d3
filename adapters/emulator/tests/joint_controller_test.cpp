// joint_controller_test.cpp — JointController: zero error at constant velocity with feed-forward,
// the lag 2ζv/ω without it, the error r̈/ω² while accelerating, a well-damped step, the brakes.
#include "rlw/emulator/joint_controller.hpp"

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "test_cycle.hpp"

namespace rlw {
namespace {

using test::kCycleNs;
constexpr double kTs = 0.004;

JointVector unitJoint0(double value) {
  JointVector v = JointVector::Zero();
  v[0] = value;
  return v;
}

// Runs `cycles` cycles of q_d(t) = 0.5 a t² + v t on joint 0 and returns r − q at the end.
double errorAfter(const JointControllerConfig& config, double v, double a, int cycles) {
  JointController servo(config, kCycleNs, JointVector::Zero());
  for (int k = 1; k <= cycles; ++k) {
    const double t = k * kTs;
    servo.follow(unitJoint0(0.5 * a * t * t + v * t), unitJoint0(a * t + v));
  }
  const double t = cycles * kTs;
  return 0.5 * a * t * t + v * t - servo.position()[0];
}

TEST(JointController, NoErrorAtConstantVelocityWithFeedForward) {
  EXPECT_NEAR(errorAfter(JointControllerConfig{}, 0.5, 0.0, 250), 0.0, 1e-9);
}

TEST(JointController, LagsTwoZetaVOverOmegaWithoutFeedForward) {
  JointControllerConfig config;
  config.velocity_feedforward = 0.0;
  const double omega = 2 * kPi * config.bandwidth_hz;
  const double expected = 2 * config.damping * 0.5 / omega;
  EXPECT_NEAR(errorAfter(config, 0.5, 0.0, 250), expected, 1e-3 * expected);
}

TEST(JointController, ErrorWhileAcceleratingIsAccelerationOverOmegaSquared) {
  const JointControllerConfig config;
  const double omega = 2 * kPi * config.bandwidth_hz;
  const double a = 2.0;  // rad/s²
  const double expected = a / (omega * omega);
  EXPECT_NEAR(errorAfter(config, 0.0, a, 250), expected, 1e-3 * expected);
  // A slower loop lags more: the bandwidth is what sets the error.
  JointControllerConfig slow = config;
  slow.bandwidth_hz = config.bandwidth_hz / 2;
  EXPECT_NEAR(errorAfter(slow, 0.0, a, 250), 4 * expected, 4e-3 * expected);
}

TEST(JointController, AStepIsWellDamped) {
  JointControllerConfig config;
  config.velocity_feedforward = 0.0;
  JointController servo(config, kCycleNs, JointVector::Zero());
  double peak = 0.0;
  double at_100ms = 0.0;
  for (int k = 1; k <= 250; ++k) {
    servo.follow(unitJoint0(0.01), JointVector::Zero());
    peak = std::max(peak, servo.position()[0]);
    if (k == 25) at_100ms = servo.position()[0];
  }
  EXPECT_LT(peak, 0.01 * 1.002);     // ζ = 0.9: 0.15 % in theory
  EXPECT_GT(at_100ms, 0.01 * 0.99);  // and settled to 1 % within 0.1 s
  EXPECT_NEAR(servo.position()[0], 0.01, 1e-9);
}

TEST(JointController, TheBrakesHold) {
  JointController servo(JointControllerConfig{}, kCycleNs, JointVector::Zero());
  for (int k = 1; k <= 5; ++k) servo.follow(unitJoint0(0.1 * k * kTs), unitJoint0(0.1));
  const JointVector held = servo.position();
  ASSERT_GT(servo.velocity()[0], 0.0);
  for (int k = 0; k < 10; ++k) servo.hold();
  EXPECT_EQ(servo.position(), held);
  EXPECT_EQ(servo.velocity(), JointVector::Zero());
  // Back under power, with the setpoint where the arm is, it stays there.
  servo.follow(held, JointVector::Zero());
  EXPECT_NEAR((servo.position() - held).norm(), 0.0, 1e-15);
}

TEST(JointController, ValidatesItsParameters) {
  EXPECT_TRUE(JointControllerConfig{}.validate().ok());
  JointControllerConfig c;
  c.bandwidth_hz = 0.0;
  EXPECT_NE(c.validate().error().message().find("bandwidth"), std::string_view::npos);
  c = {};
  c.damping = -1.0;
  EXPECT_NE(c.validate().error().message().find("damping"), std::string_view::npos);
  c = {};
  c.velocity_feedforward = 1.5;
  EXPECT_NE(c.validate().error().message().find("feed-forward"), std::string_view::npos);
  c = {};
  c.substeps = 0;
  EXPECT_EQ(c.validate().error().kind(), ErrorKind::kInvalidArgument);
}

}  // namespace
}  // namespace rlw

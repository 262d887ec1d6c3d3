// joint_elasticity_test.cpp — the elastic links: their phase delay and gain behind the motors match
// the filter's frequency response, rigid links are the motors exactly, the motors (and so the
// encoders and the joint stream) do not feel the links, and the tools follow the links.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cell_test_support.hpp"
#include "rlw/emulator/joint_controller.hpp"
#include "rlw/experiments/motion_experiment.hpp"
#include "rlw/experiments/motion_figures.hpp"
#include "rlw/kinematics/dgm.hpp"

namespace rlw::test {
namespace {

constexpr double kTs = 0.004;

struct SineFit {
  double amplitude = 0.0;
  double phase_rad = 0.0;
};

// The fundamental of samples x_k at t_k = k T_s over a whole number of periods.
SineFit fit(const std::vector<double>& x, double omega, int first_cycle) {
  double s = 0.0;
  double c = 0.0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    const double t = (first_cycle + static_cast<double>(k)) * kTs;
    s += x[k] * std::sin(omega * t);
    c += x[k] * std::cos(omega * t);
  }
  const double n = static_cast<double>(x.size());
  return {2.0 * std::hypot(s, c) / n, std::atan2(c, s)};
}

struct Lag {
  double delay_ms = 0.0;
  double gain = 0.0;
};

// Joint 0 follows a sine of `frequency_hz`; after the transients, the link's lag behind the motor.
Lag measuredLag(double frequency_hz) {
  const JointElasticityConfig elasticity;
  JointController servo(JointControllerConfig{}, elasticity, 4'000'000, JointVector::Zero());
  const double omega = 2.0 * kPi * frequency_hz;
  constexpr double kAmplitude = 0.01;  // rad
  constexpr int kSettle = 500;         // 2 s: the link's transient (ζω_n = 25 /s) has gone
  constexpr int kRecord = 500;         // 2 s: a whole number of periods at 1.5, 4, 8 and 10 Hz
  std::vector<double> motor;
  std::vector<double> link;
  for (int k = 1; k <= kSettle + kRecord; ++k) {
    const double t = k * kTs;
    JointVector q = JointVector::Zero();
    JointVector qd = JointVector::Zero();
    q[0] = kAmplitude * std::sin(omega * t);
    qd[0] = kAmplitude * omega * std::cos(omega * t);
    servo.follow(q, qd);
    if (k > kSettle) {
      motor.push_back(servo.position()[0]);
      link.push_back(servo.linkPosition()[0]);
    }
  }
  const SineFit m = fit(motor, omega, kSettle + 1);
  const SineFit l = fit(link, omega, kSettle + 1);
  return {(m.phase_rad - l.phase_rad) / omega * 1e3, l.amplitude / m.amplitude};
}

TEST(JointElasticity, TheAnalyticalDelayIsAMicrosecondAtTheSyncFrequencyAndFiftyAtTen) {
  const JointElasticityConfig e;
  EXPECT_NEAR(e.phaseDelayMs(1.5), 0.00112, 0.00001);
  EXPECT_NEAR(e.phaseDelayMs(10.0), 0.0529, 0.0001);
  // atan(2ζr / (1 − r²)) − atan(2ζr), r = f / f_n, over ω.
  const double r = 8.0 / 40.0;
  const double expected = (std::atan(0.2 * r / (1 - r * r)) - std::atan(0.2 * r)) / (2 * kPi * 8.0) * 1e3;
  EXPECT_NEAR(e.phaseDelayMs(8.0), expected, 1e-12);
  JointElasticityConfig rigid;
  rigid.enabled = false;
  EXPECT_EQ(rigid.phaseDelayMs(8.0), 0.0);
  EXPECT_EQ(rigid.gain(8.0), 1.0);
}

class LinkLag : public testing::TestWithParam<double> {};

TEST_P(LinkLag, MatchesTheFilterResponse) {
  const double f = GetParam();
  const JointElasticityConfig e;
  const Lag lag = measuredLag(f);
  EXPECT_NEAR(lag.delay_ms, e.phaseDelayMs(f), 0.02 * e.phaseDelayMs(f)) << f << " Hz";
  EXPECT_NEAR(lag.gain, e.gain(f), 1e-4 * e.gain(f)) << f << " Hz";
  RecordProperty("measured_delay_ms", std::to_string(lag.delay_ms));
  RecordProperty("analytical_delay_ms", std::to_string(e.phaseDelayMs(f)));
  RecordProperty("measured_gain", std::to_string(lag.gain));
}

INSTANTIATE_TEST_SUITE_P(Frequencies, LinkLag, testing::Values(1.5, 4.0, 8.0, 10.0),
                         [](const testing::TestParamInfo<double>& param_info) {
                           return std::to_string(static_cast<int>(param_info.param * 10)) + "dHz";
                         });

TEST(JointElasticity, RigidLinksAreTheMotorsAndTheMotorsDoNotFeelTheLinks) {
  JointController rigid(JointControllerConfig{}, 4'000'000, JointVector::Zero());
  JointController elastic(JointControllerConfig{}, JointElasticityConfig{}, 4'000'000, JointVector::Zero());
  for (int k = 1; k <= 300; ++k) {
    JointVector q = JointVector::Constant(0.2 * std::sin(3.0 * k * kTs));
    JointVector qd = JointVector::Constant(0.6 * std::cos(3.0 * k * kTs));
    if (k > 200) {
      rigid.hold();
      elastic.hold();
    } else {
      rigid.follow(q, qd);
      elastic.follow(q, qd);
    }
    ASSERT_EQ(rigid.linkPosition(), rigid.position());
    ASSERT_EQ(rigid.linkVelocity(), rigid.velocity());
    ASSERT_EQ(elastic.position(), rigid.position()) << "cycle " << k;  // bit for bit
    ASSERT_EQ(elastic.velocity(), rigid.velocity());
  }
  // Held, the link swings on about the braked motor and settles.
  JointController held(JointControllerConfig{}, JointElasticityConfig{}, 4'000'000, JointVector::Zero());
  for (int k = 1; k <= 50; ++k)
    held.follow(JointVector::Constant(0.05 * k * kTs), JointVector::Constant(0.05));
  held.brake();
  const double swing = (held.linkPosition() - held.position()).norm();
  EXPECT_GT(swing, 1e-6);
  for (int k = 0; k < 250; ++k) held.hold();  // 1 s: e^(−25) of the swing is left
  EXPECT_LT((held.linkPosition() - held.position()).norm(), 1e-4 * swing + 1e-12);
}

struct ToolRun {
  std::vector<JointSample> samples;
  std::vector<Pose> actual;  ///< the actual laser tool pose at each sample
};

ToolRun runExperiment(MotionExperimentKind kind, bool elastic) {
  EmulatedCellConfig config;
  config.elasticity.enabled = elastic;
  auto cell = makeCell(config);
  const MotionExperiment line = MotionExperiment::make(kind);
  EXPECT_TRUE(cell->robot().enablePower().ok());
  EXPECT_TRUE(cell->robot().moveJ(line.locations.front().T_F_T, line.tool, line.frame, JointMotion{}).ok());
  waitForRest(*cell);
  EXPECT_TRUE(cell->sleepFor(1'000'000'000).ok());
  drainSamples(cell->robot());
  const std::span<const PathPoint> points(line.locations.data() + 1, line.locations.size() - 1);
  EXPECT_TRUE(cell->robot().startTrajectory(line.tool, line.frame, points).ok());
  ToolRun run;
  for (int k = 0; k < 1600; ++k) {  // 6.4 s: the line (5.3 s) or the corner (3.7 s), then at rest
    EXPECT_TRUE(cell->sleepFor(kCycleNs).ok());
    const std::vector<JointSample> s = drainSamples(cell->robot());
    run.samples.insert(run.samples.end(), s.begin(), s.end());
    run.actual.push_back(cell->actualToolPose(line.tool.T_N_T));
  }
  return run;
}

// The encoders sit on the motors: the joint stream is that of a rigid arm, bit for bit. The tool
// rides on the links: it lags while the speed changes and rings a little after, and settles.
class ElasticTool : public testing::TestWithParam<MotionExperimentKind> {};

TEST_P(ElasticTool, TheEncodersMeasureTheMotorsTheToolsFollowTheLinks) {
  const ToolRun elastic = runExperiment(GetParam(), true);
  const ToolRun rigid = runExperiment(GetParam(), false);
  expectSameStreams(elastic.samples, rigid.samples);
  ASSERT_EQ(elastic.actual.size(), rigid.actual.size());
  // The actual laser focal point against the desired one (nominal model = actual here), over the
  // run and at constant velocity (motion_figures.hpp's definition: speeds steady for 48 ms), on the
  // straights and where the tool turns steadily.
  double largest = 0.0;
  double error_elastic = 0.0;
  double error_rigid = 0.0;
  double steady_elastic = 0.0;
  double steady_rigid = 0.0;
  double turning_elastic = 0.0;
  double turning_rigid = 0.0;
  const RobotGeometry& g = RobotSpec::rx90().geometry;
  const MotionExperiment line = MotionExperiment::make(GetParam());
  Nanoseconds unsteady_since = elastic.samples.front().t_ns;
  const std::vector<SpeedsOverCycle> speeds = desiredToolSpeeds(g, line.tool, line.frame, elastic.samples, 4'000'000);
  for (std::size_t k = 0; k < elastic.actual.size(); ++k) {
    largest = std::max(largest, elastic.actual[k].distanceTo(rigid.actual[k]));
    const Pose desired = dgm(g, elastic.samples[k].q_desired_rad) * line.tool.T_N_T;
    const double e = elastic.actual[k].distanceTo(desired);
    const double r = rigid.actual[k].distanceTo(desired);
    error_elastic = std::max(error_elastic, e);
    error_rigid = std::max(error_rigid, r);
    // Steady as motionFigures() has it: both speeds over the cycle defined, changing by less than the
    // thresholds, moving.
    const double v = speeds[k].linear_mm_s;
    const double w = speeds[k].angular_rad_s;
    if (k == 0 || std::isnan(v) || std::isnan(speeds[k - 1].linear_mm_s) ||
        std::abs(v - speeds[k - 1].linear_mm_s) / 0.004 > kSteadyLinearAccelerationMmS2 ||
        std::abs(w - speeds[k - 1].angular_rad_s) / 0.004 > kSteadyAngularAccelerationRadS2 || v < 1.0) {
      unsteady_since = elastic.samples[k].t_ns;
    }
    if (elastic.samples[k].t_ns - unsteady_since >= kSteadyWindowNs) {
      const bool turning = w >= kTurningRadS;
      double& worst_elastic = turning ? turning_elastic : steady_elastic;
      double& worst_rigid = turning ? turning_rigid : steady_rigid;
      worst_elastic = std::max(worst_elastic, e);
      worst_rigid = std::max(worst_rigid, r);
    }
  }
  EXPECT_GT(largest, 0.01);  // the links lag while accelerating at 1 m/s²: about a / ω_n² = 0.06 mm
  EXPECT_LT(largest, 0.2);
  EXPECT_LT(elastic.actual.back().distanceTo(rigid.actual.back()), 1e-4);  // at rest a second later
  RecordProperty("link_minus_motor_max_mm", std::to_string(largest));
  RecordProperty("laser_tool_error_max_elastic_mm", std::to_string(error_elastic));
  RecordProperty("laser_tool_error_max_rigid_mm", std::to_string(error_rigid));
  RecordProperty("laser_tool_error_constant_velocity_elastic_mm", std::to_string(steady_elastic));
  RecordProperty("laser_tool_error_constant_velocity_rigid_mm", std::to_string(steady_rigid));
  RecordProperty("laser_tool_error_constant_rotation_elastic_mm", std::to_string(turning_elastic));
  RecordProperty("laser_tool_error_constant_rotation_rigid_mm", std::to_string(turning_rigid));
  EXPECT_LT(steady_elastic, 0.05);  // thesis 6.4.4: better than 0.05 mm at constant velocity
}

INSTANTIATE_TEST_SUITE_P(Experiments, ElasticTool,
                         testing::Values(MotionExperimentKind::kLine, MotionExperimentKind::kCorner),
                         [](const testing::TestParamInfo<MotionExperimentKind>& param_info) {
                           return std::string(toString(param_info.param));
                         });

}  // namespace
}  // namespace rlw::test

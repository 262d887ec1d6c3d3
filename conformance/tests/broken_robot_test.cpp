// broken_robot_test.cpp — the checks can fail: an IRobot decorator around the emulated robot with
// one deliberate fault makes the check that looks for it fail, with its figure beyond the
// threshold or the problem named; without the emergency-stop hook that check is skipped; a failed
// figure fails the googletest test that reports it, and the run and certificate it is part of.
#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>

#include "rlw/conformance/robot_motion_checks.hpp"
#include "rlw/conformance/robot_motion_suite.hpp"
#include "rlw/conformance/runner.hpp"
#include "rlw/conformance/test_trajectory.hpp"
#include "rlw/conformance/workspace.hpp"
#include "rlw/emulator/emulated_cell.hpp"

namespace rlw::conformance::test {
namespace {

enum class Fault {
  kNone,
  kVelocityJump,    ///< the reported desired velocity of joint 5 jumps by 0.3 rad/s every 0.8 s while moving
  kIgnoresAppends,  ///< appendTrajectory says yes and does nothing
  kIgnoresStop,     ///< stop says yes and does nothing
  kSlow,            ///< plans every segment 2 % below its programmed speeds
  kOffsetPath,      ///< follows every location 50 µm off along the frame's y
};

class BrokenRobot final : public IRobot {
 public:
  BrokenRobot(IRobot& inner, Fault fault) : inner_(inner), fault_(fault) {}

  Result<RobotInfo> info() override { return inner_.info(); }
  Result<RobotStatus> status() override { return inner_.status(); }
  Result<JointVector> here() override { return inner_.here(); }
  Result<Pose> here(const Tool& tool, const Frame& frame) override { return inner_.here(tool, frame); }
  Status enablePower() override { return inner_.enablePower(); }
  Status disablePower() override { return inner_.disablePower(); }
  Status moveJ(const JointVector& target_rad, const JointMotion& motion) override {
    return inner_.moveJ(target_rad, motion);
  }
  Status moveJ(const Pose& T_F_T, const Tool& tool, const Frame& frame, const JointMotion& motion) override {
    return inner_.moveJ(T_F_T, tool, frame, motion);
  }
  Status moveL(const Pose& T_F_T, const Tool& tool, const Frame& frame,
               const MotionDescriptor& motion) override {
    return inner_.moveL(T_F_T, tool, frame, motion);
  }
  Status startTrajectory(const Tool& tool, const Frame& frame, std::span<const PathPoint> points) override {
    const std::vector<PathPoint> altered = alter(points);
    return inner_.startTrajectory(tool, frame, altered);
  }
  Status appendTrajectory(std::span<const PathPoint> points) override {
    const std::vector<PathPoint> altered = alter(points);
    return fault_ == Fault::kIgnoresAppends ? Status{} : inner_.appendTrajectory(altered);
  }
  Status stop() override { return fault_ == Fault::kIgnoresStop ? Status{} : inner_.stop(); }
  Result<std::size_t> drainJointSamples(std::span<JointSample> out) override {
    const Result<std::size_t> n = inner_.drainJointSamples(out);
    if (n.ok() && fault_ == Fault::kVelocityJump) {
      for (std::size_t i = 0; i < *n; ++i) {
        if (out[i].cycle % 200 == 0 && out[i].qd_desired_rad_s.norm() > 0.0)
          out[i].qd_desired_rad_s[4] += 0.3;
      }
    }
    return n;
  }
  Status setTriggerSchedule(const TriggerSchedule& schedule) override {
    return inner_.setTriggerSchedule(schedule);
  }
  Result<std::size_t> drainTriggerEvents(std::span<TriggerEvent> out) override {
    return inner_.drainTriggerEvents(out);
  }

 private:
  std::vector<PathPoint> alter(std::span<const PathPoint> points) const {
    std::vector<PathPoint> out(points.begin(), points.end());
    for (PathPoint& p : out) {
      if (fault_ == Fault::kSlow) {
        p.motion.linear_velocity_mm_s *= 0.98;
        p.motion.angular_velocity_rad_s *= 0.98;
      } else if (fault_ == Fault::kOffsetPath) {
        p.T_F_T = Pose::translation(0.0, 0.05, 0.0) * p.T_F_T;
      }
    }
    return out;
  }

  IRobot& inner_;
  Fault fault_;
};

// An emulated RX90 behind a BrokenRobot; with the emergency-stop hook or without.
RobotUnderTest brokenEmulator(Fault fault, bool with_emergency_stop = true) {
  struct Owner {
    std::unique_ptr<EmulatedCell> cell;
    std::unique_ptr<BrokenRobot> robot;
  };
  auto owner = std::make_shared<Owner>();
  Result<std::unique_ptr<EmulatedCell>> cell = EmulatedCell::create(EmulatedCellConfig::defaults());
  EXPECT_TRUE(cell.ok());
  owner->cell = std::move(*cell);
  owner->robot = std::make_unique<BrokenRobot>(owner->cell->robot(), fault);
  RobotUnderTest r;
  r.robot = owner->robot.get();
  r.clock = owner->cell.get();
  if (with_emergency_stop) {
    r.press_emergency_stop = [c = owner->cell.get()] {
      c->pressEmergencyStop();
      return Status{};
    };
  }
  r.owner = owner;
  return r;
}

void expectBeyondThreshold(const CheckOutcome& outcome, const std::string& name) {
  EXPECT_FALSE(outcome.passed());
  const Figure* f = outcome.find(name);
  ASSERT_NE(f, nullptr) << name << " missing; problems: " << testing::PrintToString(outcome.problems);
  ASSERT_TRUE(f->threshold.has_value());
  EXPECT_GT(f->value, *f->threshold) << describe(*f);
}

TEST(BrokenRobot, AVelocityJumpFailsJointVelocityContinuity) {
  const RobotUnderTest robot = brokenEmulator(Fault::kVelocityJump);
  const CheckOutcome continuity = checkJointVelocityContinuous(robot);
  expectBeyondThreshold(continuity, "max_joint_velocity_jump_rad_s");
  const Figure* jump = continuity.find("max_joint_velocity_jump_rad_s");
  ASSERT_NE(jump, nullptr);
  EXPECT_NE(jump->where.find("joint 5"), std::string::npos) << jump->where;
  EXPECT_TRUE(continuity.problems.empty());
  // The positions no longer match the velocities either.
  expectBeyondThreshold(checkJointPositionsMatchVelocities(robot), "desired_trapezoid_residual_rad");
}

TEST(BrokenRobot, IgnoredAppendsFailAppendingDuringMotion) {
  const CheckOutcome outcome = checkAppendingDuringMotion(brokenEmulator(Fault::kIgnoresAppends));
  expectBeyondThreshold(outcome, "max_location_miss_um");
  const Figure* miss = outcome.find("max_location_miss_um");
  ASSERT_NE(miss, nullptr);
  EXPECT_GT(miss->value, 1000.0);  // millimetres away
}

TEST(BrokenRobot, RunningTwoPercentSlowFailsProgrammedSpeedHeld) {
  const CheckOutcome outcome = checkProgrammedSpeedHeld(brokenEmulator(Fault::kSlow));
  expectBeyondThreshold(outcome, "programmed_speed_shortfall_pct");
  const Figure* shortfall = outcome.find("programmed_speed_shortfall_pct");
  ASSERT_NE(shortfall, nullptr);
  EXPECT_GT(shortfall->value, 1.99);  // 2 % slow, a little more where a transition was steady
  EXPECT_LT(shortfall->value, 2.2);
  // And the geometry is still followed.
  EXPECT_TRUE(checkPathFollowsProgrammedGeometry(brokenEmulator(Fault::kSlow)).passed());
}

TEST(BrokenRobot, A50MicrometreOffsetFailsPathFollowsProgrammedGeometry) {
  const CheckOutcome outcome = checkPathFollowsProgrammedGeometry(brokenEmulator(Fault::kOffsetPath));
  expectBeyondThreshold(outcome, "max_geometry_deviation_um");
  const Figure* deviation = outcome.find("max_geometry_deviation_um");
  ASSERT_NE(deviation, nullptr);
  EXPECT_NEAR(deviation->value, 50.0, 0.1);
}

TEST(BrokenRobot, AnIgnoredStopFailsStopDeceleration) {
  const CheckOutcome outcome = checkStopDecelerates(brokenEmulator(Fault::kIgnoresStop));
  expectBeyondThreshold(outcome, "stop_time_s");
  expectBeyondThreshold(outcome, "stop_distance_mm");
  ASSERT_FALSE(outcome.problems.empty());
  EXPECT_NE(outcome.problems.front().find("expected stop_requested"), std::string::npos)
      << outcome.problems.front();
}

TEST(BrokenRobot, WithoutTheEmergencyStopHookTheCheckIsSkipped) {
  const CheckOutcome outcome = checkEmergencyStopDecelerates(brokenEmulator(Fault::kIgnoresStop, false));
  ASSERT_TRUE(outcome.skipped.has_value());
  EXPECT_NE(outcome.skipped->find("press_emergency_stop"), std::string::npos);
  EXPECT_TRUE(outcome.figures.empty());
  EXPECT_TRUE(outcome.problems.empty());
}

// ---- where the motions are: the work frame and the workspace ------------------------------------

TEST(WorkFrame, TheMotionsGoWhereTheVendorPutsThem) {
  const Frame suite = conformanceFrame(RobotSpec::rx90());
  // 30 mm aside and 20 mm up from the thesis' placement: the arm reaches it, every check holds.
  RobotUnderTest shifted = brokenEmulator(Fault::kNone);
  shifted.work_frame = Frame{"vendor", Pose::translation(0.0, 30.0, 20.0) * suite.T_B_F};
  const CheckOutcome near = checkPassesThroughEveryLocation(shifted);
  EXPECT_TRUE(near.passed()) << testing::PrintToString(near.problems);
  // 3 m away the arm reaches nothing: the check fails at the start, so the frame was used.
  RobotUnderTest far = brokenEmulator(Fault::kNone);
  far.work_frame = Frame{"vendor", Pose::translation(3000.0, 0.0, 0.0) * suite.T_B_F};
  const CheckOutcome away = checkPassesThroughEveryLocation(far);
  EXPECT_FALSE(away.passed());
  ASSERT_FALSE(away.problems.empty());
  EXPECT_NE(away.problems.front().find("does not suit this robot"), std::string::npos) << away.problems.front();
}

TEST(WorkFrame, AMotionOutsideTheWorkspaceIsNotVerified) {
  RobotUnderTest small = brokenEmulator(Fault::kNone);
  // The line runs 200 mm along x of the work frame; a box 100 mm long cannot hold it.
  small.workspace = Workspace::box({-50.0, -50.0, -10.0}, {100.0, 50.0, 10.0});
  const CheckOutcome outcome = checkPassesThroughEveryLocation(small);
  ASSERT_TRUE(outcome.skipped.has_value());
  EXPECT_EQ(outcome.skipped->rfind("not verified: the line trajectory's location", 0), 0U) << *outcome.skipped;
  EXPECT_NE(outcome.skipped->find("outside the robot's workspace [-50, 100] × [-50, 50] × [-10, 10] mm"),
            std::string::npos)
      << *outcome.skipped;
  EXPECT_TRUE(outcome.problems.empty());
  // A box that holds every motion changes nothing.
  RobotUnderTest roomy = brokenEmulator(Fault::kNone);
  roomy.workspace = Workspace::box({-300.0, -400.0, -50.0}, {400.0, 400.0, 50.0});
  const CheckOutcome inside = checkPassesThroughEveryLocation(roomy);
  EXPECT_TRUE(inside.passed()) << testing::PrintToString(inside.problems);
  EXPECT_FALSE(inside.skipped.has_value());
}

void reportFailedFigure() {
  CheckOutcome outcome;
  outcome.add(Figure{"max_location_miss_um", 2.5, 1.0, "line, location 3 of 4"});
  reportOutcome(outcome);
}

TEST(ReportOutcome, AFigureBeyondItsThresholdFailsTheTest) {
  EXPECT_NONFATAL_FAILURE(reportFailedFigure(), "max_location_miss_um 2.5 exceeds 1 (line, location 3 of 4)");
}

// The suite instantiated, as a vendor would, for an emulator behind a BrokenRobot: without a fault
// for googletest's own run of this binary, ignoring appends when a test sets this flag before it
// calls the runner (whose child process inherits it).
bool g_faulty_ignores_appends = false;

Result<RobotUnderTest> makeFaultyEmulator() {
  return brokenEmulator(g_faulty_ignores_appends ? Fault::kIgnoresAppends : Fault::kNone);
}

TEST(Runner, AFailingCheckFailsTheRunAndSaysWhy) {
  g_faulty_ignores_appends = true;
  const Result<ConformanceReport> report = runConformance({{"faulty"}, {"Robot.Motion"}});
  g_faulty_ignores_appends = false;
  ASSERT_TRUE(report.ok()) << report.error().describe();
  EXPECT_FALSE(report->passed());
  // A robot that accepts every append and does nothing with it fails each check that appends:
  // during motion and while streaming (the locations are missed), and after a stop and without
  // power (an append that should have been refused was accepted). The other nine pass.
  std::vector<std::string> failed;
  for (const CheckReport& c : report->checks) {
    if (c.verdict != Verdict::kFail) continue;
    failed.push_back(c.id);
    ASSERT_FALSE(c.messages.empty()) << c.id;
  }
  std::sort(failed.begin(), failed.end());
  EXPECT_EQ(failed, (std::vector<std::string>{"faulty/RobotMotion.AppendingDuringMotion/rx90",
                                              "faulty/RobotMotion.HostGoesSilent/rx90",
                                              "faulty/RobotMotion.MotionWithPowerOffRefused/rx90",
                                              "faulty/RobotMotion.StopDecelerates/rx90"}));
  EXPECT_EQ(report->count(Verdict::kPass), 9U);
  for (const CheckReport& c : report->checks) {
    if (c.id != "faulty/RobotMotion.AppendingDuringMotion/rx90") continue;
    ASSERT_FALSE(c.messages.empty());
    EXPECT_EQ(c.messages.front().rfind("max_location_miss_um ", 0), 0U) << c.messages.front();
    const auto miss = std::find_if(c.figures.begin(), c.figures.end(),
                                   [](const Figure& f) { return f.name == "max_location_miss_um"; });
    ASSERT_NE(miss, c.figures.end());
    EXPECT_GT(miss->value, *miss->threshold);
  }
  // The speeds the speed check plotted reach the runner, bounded: linear and rotational of each of
  // its three motions, the tool moving in each (the faults are in appending, not in speed; the
  // line's rotational speed is zero throughout).
  const auto speeds = std::find_if(report->checks.begin(), report->checks.end(), [](const CheckReport& c) {
    return c.id == "faulty/RobotMotion.CartesianSpeedWithinDescriptors/rx90";
  });
  ASSERT_NE(speeds, report->checks.end());
  ASSERT_EQ(speeds->series.size(), 6U);
  for (const Series& s : speeds->series) {
    EXPECT_TRUE(s.plot == "linear tool speed" || s.plot == "rotational tool speed") << s.plot;
    EXPECT_EQ(s.x.size(), s.y.size());
    EXPECT_GE(s.x.size(), kMaxSeriesPoints / 3) << s.label;  // a point a run at least: downsampled, not cut
    EXPECT_LE(s.x.size(), kMaxSeriesPoints) << s.label;
    if (s.plot == "linear tool speed") {
      EXPECT_GT(*std::max_element(s.y.begin(), s.y.end()), 1.0) << s.label;
    }
  }
  EXPECT_GT(*std::max_element(speeds->series[3].y.begin(), speeds->series[3].y.end()), 1.0);  // the corner turns
  EXPECT_EQ(speeds->series[0].label, "line");
  EXPECT_EQ(speeds->series[2].label, "corner");
  ASSERT_EQ(report->adapters.size(), 1U);
  EXPECT_EQ(report->adapters.front().name, "faulty");
  EXPECT_EQ(report->adapters.front().reported_name, "emulator");
}

}  // namespace

INSTANTIATE_TEST_SUITE_P(faulty, RobotMotion, testing::Values(NamedRobotFactory{"rx90", &makeFaultyEmulator}),
                         robotFactoryName);

}  // namespace rlw::conformance::test

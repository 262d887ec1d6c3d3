// robot_motion_suite.cpp — the tests of the abstract suite RobotMotion, profile Robot.Motion
// (rlw/conformance/robot_motion_suite.hpp): one per check of robot_motion_checks.hpp, each on a
// fresh robot from the factory the suite is instantiated with.
#include "rlw/conformance/robot_motion_suite.hpp"

#include "rlw/conformance/figure_recorder.hpp"
#include "rlw/conformance/robot_motion_checks.hpp"

namespace rlw::conformance {

void RobotMotion::SetUp() {
  Result<RobotUnderTest> made = GetParam().make();
  if (!made.ok()) {
    // A factory that cannot make its robot here (no server to reach) skips, saying why.
    if (made.error().kind() == ErrorKind::kUnsupported) {
      GTEST_SKIP() << "the robot factory cannot make a robot: " << made.error().message();
    }
    FAIL() << "the robot factory failed: " << made.error().describe();
  }
  robot_ = std::move(*made);
  if (robot_.robot == nullptr || robot_.clock == nullptr) {
    FAIL() << "the robot factory gave no robot or no clock";
  }
  const Result<RobotInfo> info = robot_.robot->info();
  if (!info.ok()) FAIL() << "IRobot::info failed: " << info.error().describe();
  const std::string suite = testing::UnitTest::GetInstance()->current_test_info()->test_suite_name();
  FigureRecorder::instance().recordAdapter(
      currentTestId(), AdapterReport{suite.substr(0, suite.find('/')), GetParam().name, info->adapter_name,
                                     info->adapter_version, info->spec.name});
  RecordProperty("adapter_version", info->adapter_version);
}

void reportOutcome(const CheckOutcome& outcome) {
  for (const Figure& f : outcome.figures) {
    recordFigure(f);
    if (!f.passed()) ADD_FAILURE() << describe(f);
  }
  for (const Series& s : outcome.series) recordSeries(s);
  for (const std::string& p : outcome.problems) ADD_FAILURE() << p;
  if (outcome.skipped) GTEST_SKIP() << *outcome.skipped;
}

std::string robotFactoryName(const testing::TestParamInfo<NamedRobotFactory>& info) {
  return info.param.name;
}

TEST_P(RobotMotion, JointPositionsMatchVelocities) {
  reportOutcome(checkJointPositionsMatchVelocities(robot()));
}

TEST_P(RobotMotion, JointVelocityContinuous) { reportOutcome(checkJointVelocityContinuous(robot())); }

TEST_P(RobotMotion, CartesianSpeedWithinDescriptors) {
  reportOutcome(checkCartesianSpeedWithinDescriptors(robot()));
}

TEST_P(RobotMotion, CartesianAccelerationWithinDescriptors) {
  reportOutcome(checkCartesianAccelerationWithinDescriptors(robot()));
}

TEST_P(RobotMotion, ProgrammedSpeedHeld) { reportOutcome(checkProgrammedSpeedHeld(robot())); }

TEST_P(RobotMotion, PathFollowsProgrammedGeometry) { reportOutcome(checkPathFollowsProgrammedGeometry(robot())); }

TEST_P(RobotMotion, PassesThroughEveryLocation) { reportOutcome(checkPassesThroughEveryLocation(robot())); }

TEST_P(RobotMotion, EndsAtRestOnLastLocation) { reportOutcome(checkEndsAtRestOnLastLocation(robot())); }

TEST_P(RobotMotion, AppendingDuringMotion) { reportOutcome(checkAppendingDuringMotion(robot())); }

TEST_P(RobotMotion, StopDecelerates) { reportOutcome(checkStopDecelerates(robot())); }

TEST_P(RobotMotion, EmergencyStopDecelerates) { reportOutcome(checkEmergencyStopDecelerates(robot())); }

TEST_P(RobotMotion, MotionWithPowerOffRefused) { reportOutcome(checkMotionWithPowerOffRefused(robot())); }

TEST_P(RobotMotion, HostGoesSilent) { reportOutcome(checkHostGoesSilent(robot())); }

}  // namespace rlw::conformance

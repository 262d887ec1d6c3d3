// rlw/conformance/robot_motion_suite.hpp — the abstract googletest suite of the profile
// Robot.Motion: the fixture RobotMotion, parameterised by a NamedRobotFactory (googletest's
// "abstract tests" pattern; thesis 6.3–6.4). Its tests, one per check of robot_motion_checks.hpp,
// are compiled into rlw::conformance; an adapter is certified by instantiating them, in a file of
// its own, under the adapter's name:
//
//   using rlw::conformance::RobotMotion;
//   INSTANTIATE_TEST_SUITE_P(acme, RobotMotion,
//                            testing::Values(rlw::conformance::NamedRobotFactory{"rx90", &makeAcmeRobot}),
//                            rlw::conformance::robotFactoryName);
//
// Each test records its figures as test properties (name and "threshold_" name, in googletest's
// XML) and in the FigureRecorder, which the runner turns into the certificate.
#pragma once

#include <string>

#include <gtest/gtest.h>

#include "rlw/conformance/check_outcome.hpp"
#include "rlw/conformance/robot_under_test.hpp"

namespace rlw::conformance {

class RobotMotion : public testing::TestWithParam<NamedRobotFactory> {
 protected:
  /// A fresh robot from the factory; records the adapter the robot reports.
  void SetUp() override;
  const RobotUnderTest& robot() const noexcept { return robot_; }

 private:
  RobotUnderTest robot_;
};

/// Reports a check's outcome to googletest from inside a test: records every figure and series, fails
/// the test for every figure beyond its threshold and every problem, skips it when the check could
/// not run.
void reportOutcome(const CheckOutcome& outcome);

/// Names the tests after the factory: "<adapter>/RobotMotion.<Check>/<factory name>".
std::string robotFactoryName(const testing::TestParamInfo<NamedRobotFactory>& info);

}  // namespace rlw::conformance

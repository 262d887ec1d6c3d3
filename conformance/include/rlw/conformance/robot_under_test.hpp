// rlw/conformance/robot_under_test.hpp — RobotUnderTest and RobotFactory: how an abstract
// conformance suite gets a robot to test (docs/conformance.md: suites parameterised by a factory,
// googletest's "abstract tests" pattern; docs/conformance.md).
//
// Every check asks the factory for a fresh robot, so no check depends on what another left behind.
// The robot is reached through the interfaces only: the IRobot, and the IClock on which the suite
// lets the controller's time pass (for an emulated cell, sleeping on it runs the simulation).
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <ostream>
#include <string>

#include "rlw/core/result.hpp"
#include "rlw/interfaces/i_clock.hpp"
#include "rlw/conformance/workspace.hpp"
#include "rlw/interfaces/i_robot.hpp"
#include "rlw/motion/frame.hpp"

namespace rlw::conformance {

struct RobotUnderTest {
  IRobot* robot = nullptr;
  /// The robot controller's clock (docs/conventions.md, "Time"): the suite sleeps on it to let motion happen.
  IClock* clock = nullptr;
  /// Presses the cell's emergency-stop button. An emergency stop is hardware: an adapter provides
  /// this hook only where something can press it (the emulated cell can); without it the checks
  /// that need it are not verified, with the reason.
  std::function<Status()> press_emergency_stop;
  /// Keeps the adapter, and whatever robot and clock need, alive as long as the test runs.
  std::shared_ptr<void> owner;
  // Placing the motions (after `owner`: the aggregate initialisation of the four fields above stays valid).
  /// Where the Robot.Motion suite places its motions: the frame whose x-y plane holds the line, the
  /// corner and the random paths (all start at its origin, tool z along its z). Empty: the thesis'
  /// placement of the standard seams, scaled by the arm's reach (conformanceFrame), where an
  /// RX-series arm reaches them. A vendor's arm of another size or mounting gives its own.
  std::optional<Frame> work_frame;
  /// The box of the work frame the arm reaches with the tool as the paths hold it. A check whose
  /// motion leaves it is not verified, with the location named. Empty: not checked.
  std::optional<Workspace> workspace;
};

/// Makes a fresh robot at rest; called once per check.
using RobotFactory = std::function<Result<RobotUnderTest>()>;

/// The parameter of the abstract suites: a factory and the name of the robot it makes, which names
/// the tests: "<adapter>/RobotMotion.<Check>/<name>". The name is letters, digits and underscores.
struct NamedRobotFactory {
  std::string name;
  RobotFactory make;
};

/// For googletest's messages: the name.
inline void PrintTo(const NamedRobotFactory& factory, std::ostream* out) { *out << factory.name; }

}  // namespace rlw::conformance

// registered_adapters.cpp — the adapters this build certifies: the one file of conformance/ that
// names concrete adapters (GUIDE, "Layout": conformance depends on sdk and interfaces only, except
// in the registration file). Each instantiates the abstract suites under the adapter's name, which
// `rlw conformance --robot NAME` selects (docs/conformance.md, "Certifying an adapter").
#include <memory>

#include "rlw/conformance/robot_motion_suite.hpp"
#include "rlw/emulator/emulated_cell.hpp"

namespace rlw::conformance {
namespace {

// An emulated cell with its defaults — the nominal model, time_scale 0, seed 1 — for an arm.
Result<RobotUnderTest> makeEmulatedCell(const RobotSpec& arm) {
  EmulatedCellConfig config = EmulatedCellConfig::defaults();
  config.robot = arm;
  Result<std::unique_ptr<EmulatedCell>> made = EmulatedCell::create(config);
  if (!made.ok()) return made.error();
  const std::shared_ptr<EmulatedCell> cell(std::move(*made));
  RobotUnderTest robot;
  robot.robot = &cell->robot();
  robot.clock = cell.get();
  robot.press_emergency_stop = [c = cell.get()] {
    c->pressEmergencyStop();
    return Status{};
  };
  robot.owner = cell;
  return robot;
}

}  // namespace

INSTANTIATE_TEST_SUITE_P(
    emulator, RobotMotion,
    testing::Values(NamedRobotFactory{"rx90", [] { return makeEmulatedCell(RobotSpec::rx90()); }},
                    NamedRobotFactory{"rx130", [] { return makeEmulatedCell(RobotSpec::rx130()); }}),
    robotFactoryName);

}  // namespace rlw::conformance

// acme_adapter.cpp — the factory of a vendor's robot adapter, all that rlw_add_conformance() needs to
// certify it (docs/vendor-guide.md). A real vendor returns its own IRobot here, connected to its
// controller; this sample stands the emulated RX90 in for "the Acme arm", so it runs anywhere.
#include <memory>

#include "rlw/conformance/robot_under_test.hpp"
#include "rlw/emulator/emulated_cell.hpp"

rlw::Result<rlw::conformance::RobotUnderTest> makeAcmeRobot() {
  auto made = rlw::EmulatedCell::create(rlw::EmulatedCellConfig::defaults());
  if (!made.ok()) return made.error();
  const std::shared_ptr<rlw::EmulatedCell> cell(std::move(*made));
  rlw::conformance::RobotUnderTest robot;
  robot.robot = &cell->robot();  // the IRobot under test
  robot.clock = cell.get();      // the controller's clock the suite sleeps on
  robot.press_emergency_stop = [c = cell.get()] {
    c->pressEmergencyStop();  // only where something can press it; leave empty otherwise
    return rlw::Status{};
  };
  robot.owner = cell;  // keeps the adapter alive while a check runs
  return robot;
}

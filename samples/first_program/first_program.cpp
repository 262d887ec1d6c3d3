// first_program.cpp — an integrator's first program against the installed SDK
// (docs/integrator-guide.md): make the emulated cell, switch its robot's power on, move the arm
// with a joint move, wait on the cell's clock until it is at rest, and print where the flange is.
// Everything goes through IRobot and IClock, so the same code drives a real controller
// (rlw::remote::RemoteRobot) once the cell is not emulated.
#include <cstdio>
#include <numbers>

#include "rlw/emulator/emulated_cell.hpp"
#include "rlw/interfaces/i_clock.hpp"
#include "rlw/interfaces/i_robot.hpp"

namespace {

int fail(const char* what, const rlw::Error& error) {
  std::fprintf(stderr, "first_program: %s: %.*s\n", what, static_cast<int>(error.message().size()),
               error.message().data());
  return 1;
}

}  // namespace

int main() {
  auto cell = rlw::EmulatedCell::create(rlw::EmulatedCellConfig::defaults());
  if (!cell.ok()) return fail("cannot make the emulated cell", cell.error());
  rlw::IRobot& robot = (*cell)->robot();
  rlw::IClock& clock = **cell;

  if (const rlw::Status s = robot.enablePower(); !s) return fail("power", s.error());
  rlw::JointVector target;
  const double deg = std::numbers::pi / 180.0;
  target << 10 * deg, -20 * deg, 110 * deg, 0, 30 * deg, 0;
  if (const rlw::Status s = robot.moveJ(target, rlw::JointMotion{}); !s) return fail("moveJ", s.error());

  // Wait on the cell's clock, a 20 ms slice at a time, for at most a minute of its time.
  for (int slice = 0; slice < 3000; ++slice) {
    const rlw::Result<rlw::RobotStatus> status = robot.status();
    if (!status.ok()) return fail("status", status.error());
    if (!status->moving) break;
    if (const rlw::Status s = clock.sleepFor(20'000'000); !s) return fail("sleep", s.error());
  }
  const rlw::Result<rlw::Pose> flange = robot.here(rlw::Tool{}, rlw::Frame{});
  if (!flange.ok()) return fail("here", flange.error());
  std::printf("{\"flange_mm\":[%.3f,%.3f,%.3f],\"t_s\":%.3f}\n", flange->position().x(), flange->position().y(),
              flange->position().z(), static_cast<double>(clock.now()) * 1e-9);
  return 0;
}

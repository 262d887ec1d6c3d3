// rlw/remote/services.hpp — Services: what one port of a server offers (the robot with its laser,
// clock and camera on the robot controller's port; the sensor on the sensor's), and TimeMode, how
// a server's cell keeps time (docs/protocol.md, "Session").
#pragma once

#include <string>

namespace rlw::remote {

struct Services {
  bool robot = false;
  bool laser = false;
  bool clock = false;
  bool camera = false;
  bool sensor = false;
  /// The controls of a test cell: a fresh cell, the emergency-stop button, the truth
  /// (ServedCell's optional hooks; an emulated cell offers them).
  bool cell_control = false;

  /// The robot controller's port: robot, laser, clock, camera and the test-cell controls.
  static Services robotPort() noexcept { return {true, true, true, true, false, true}; }
  /// The sensor's port.
  static Services sensorPort() noexcept { return {false, false, false, false, true, false}; }
  /// The world port of the sensor PC's half of an emulated cell split over two processes: the
  /// test-cell controls only, which its robot's half owns (a fresh cell, the truth, WorldStep).
  static Services worldPort() noexcept { return {false, false, false, false, false, true}; }
  /// "robot, laser, clock", or "nothing".
  std::string describe() const;
};

enum class TimeMode {
  /// The cell's clock follows the wall clock; sleeping waits.
  kRealtime,
  /// The cell's simulated clock advances only when the owner of the robot sleeps on it (a
  /// sleepUntil over the wire advances the cell and answers when it has): deterministic, and as
  /// fast as the machine allows.
  kLockstep,
};

}  // namespace rlw::remote

// rlw/interfaces/i_laser.hpp — ILaser: the welding laser and its controller (thesis 2.2.5: station
// selection, safety interlocks; 2.3: laser on/off switched synchronously with the robot motion).
//
// During a weld the robot controller switches the laser as the tool passes path points
// (Equipment); these calls are for setting it up and for manual firing. Firing with an open
// interlock is refused with kRefused, and an interlock that opens while firing stops the laser at
// once. Errors every call may return: kDisconnected, kTimeout, kInternal.
#pragma once

#include <optional>

#include "rlw/core/result.hpp"

namespace rlw {

struct LaserStatus {
  int station = 0;             ///< the selected work station (fibre), 0 = none
  bool door_closed = false;    ///< interlock: the station's door
  bool emergency_stop = false; ///< interlock: the emergency stop is engaged
  bool pilot_on = false;       ///< the low-power pilot laser
  bool firing = false;         ///< emitting process light
  double power_setpoint_w = 0.0;
  double max_power_w = 0.0;
  std::optional<Error> last_error;  ///< why the last firing ended abnormally
};

class ILaser {
 public:
  virtual ~ILaser() = default;

  virtual Result<LaserStatus> status() = 0;
  /// Selects the work station (1 … stations). kInvalidArgument for an unknown station; kRefused
  /// while firing.
  virtual Status selectStation(int station) = 0;
  virtual Status setPilot(bool on) = 0;
  /// kInvalidArgument outside [0, max_power_w].
  virtual Status setPower(double watts) = 0;
  /// Manual firing. kRefused with an open interlock or no station selected. fire(false) switches
  /// the light off at once, also a path's: the path gets no light until its equipment switches the
  /// laser off and on again (as after an interlock).
  virtual Status fire(bool on) = 0;
};

}  // namespace rlw

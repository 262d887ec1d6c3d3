// rlw/emulator/emulated_laser.hpp — EmulatedLaser: the emulated cell's welding laser and its
// controller, an ILaser (thesis 2.2.5: a 4 kW Nd:YAG, Trumpf HL4006D, with four fibres to four work
// stations and a laser controller that keeps the light off unless the safety conditions hold;
// 2.3: laser on/off switched synchronously with the robot motion).
//
//   - power, pilot laser, station selection (1 … 4), manual firing;
//   - path firing: every cycle the robot hands over the Setpoint's Equipment; the laser fires while
//     the equipment says laser_on and the robot moves, at the equipment's power. A path that asks
//     for light that cannot be given (open interlock, no station, power out of range) gets none:
//     last_error says why, and the path must switch the laser off and on again;
//   - interlocks, the door and the emergency stop: firing with one open is refused with kRefused
//     naming it, and one that opens while firing stops the light at once, in the same call,
//     recording last_error;
//   - the weld record: every cycle in which the laser fires, the controller time, the actual focal
//     point and beam direction (EmulatedCell) and the power.
// Every call first catches the cell's simulation up to the wall clock (SimulatedClock).
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "rlw/emulator/weld_sample.hpp"
#include "rlw/interfaces/i_laser.hpp"
#include "rlw/motion/equipment.hpp"

namespace rlw {

class EmulatedCell;

class EmulatedLaser final : public ILaser {
 public:
  static constexpr double kMaxPowerW = 4000.0;  ///< Trumpf HL4006D
  static constexpr int kStationCount = 4;       ///< fibres to work stations

  Result<LaserStatus> status() override;
  Status selectStation(int station) override;
  Status setPilot(bool on) override;
  Status setPower(double watts) override;
  Status fire(bool on) override;

 private:
  friend class EmulatedCell;
  EmulatedLaser(EmulatedCell& cell, bool door_closed, std::size_t record_capacity);

  // The cell's side, once per cycle and from its test hooks.
  /// New interlock states; one that opens stops the light at once.
  void setInterlocks(bool door_closed, bool emergency_stop) noexcept;
  /// The equipment of this cycle's setpoint and whether the robot moves.
  void applyEquipment(const Equipment& equipment, bool robot_moving) noexcept;
  bool firing() const noexcept { return manual_firing_ || path_firing_; }
  /// Appends a weld sample for this cycle (the laser fires).
  void record(Nanoseconds t_ns, const Eigen::Vector3d& focal_point_mm,
              const Eigen::Vector3d& beam_direction) noexcept;
  /// kRefused naming the open interlock or the missing station; ok when light may be emitted.
  Status readyToFire() const noexcept;
  void stopFiring(const Error& why) noexcept;

  EmulatedCell* cell_;
  int station_ = 0;
  bool door_closed_;
  bool emergency_stop_ = false;
  bool pilot_on_ = false;
  bool manual_firing_ = false;
  bool path_firing_ = false;
  /// The path asked for light it could not get, or an interlock stopped it: no light until the
  /// equipment switches the laser off and on again.
  bool path_blocked_ = false;
  double power_setpoint_w_ = 0.0;
  double path_power_w_ = 0.0;
  std::optional<Error> last_error_;
  std::vector<WeldSample> record_;
  std::size_t record_capacity_;
  std::size_t record_dropped_ = 0;
};

}  // namespace rlw

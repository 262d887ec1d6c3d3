// emulated_laser.cpp — the emulated laser: stations, pilot, power, manual and path firing, the
// interlocks and the weld record (rlw/emulator/emulated_laser.hpp).
#include "rlw/emulator/emulated_laser.hpp"

#include <cmath>

#include "rlw/emulator/emulated_cell.hpp"

namespace rlw {

EmulatedLaser::EmulatedLaser(EmulatedCell& cell, bool door_closed, std::size_t record_capacity)
    : cell_(&cell), door_closed_(door_closed), record_capacity_(record_capacity) {
  record_.reserve(record_capacity);
}

Result<LaserStatus> EmulatedLaser::status() {
  cell_->catchUp();
  LaserStatus s;
  s.station = station_;
  s.door_closed = door_closed_;
  s.emergency_stop = emergency_stop_;
  s.pilot_on = pilot_on_;
  s.firing = firing();
  s.power_setpoint_w = path_firing_ ? path_power_w_ : power_setpoint_w_;
  s.max_power_w = kMaxPowerW;
  s.last_error = last_error_;
  return s;
}

Status EmulatedLaser::selectStation(int station) {
  cell_->catchUp();
  if (station < 1 || station > kStationCount) {
    return Error::format(ErrorKind::kInvalidArgument, "laser station {} does not exist; stations are 1 to {}",
                         station, kStationCount);
  }
  if (firing()) {
    return Error::format(ErrorKind::kRefused,
                         "cannot switch to station {} while the laser fires at station {}", station,
                         station_);
  }
  station_ = station;
  return {};
}

Status EmulatedLaser::setPilot(bool on) {
  cell_->catchUp();
  pilot_on_ = on;
  return {};
}

Status EmulatedLaser::setPower(double watts) {
  cell_->catchUp();
  if (!(watts >= 0.0 && watts <= kMaxPowerW)) {
    return Error::format(ErrorKind::kInvalidArgument, "laser power {} W is outside [0, {}] W", watts,
                         kMaxPowerW);
  }
  power_setpoint_w_ = watts;
  return {};
}

Status EmulatedLaser::fire(bool on) {
  cell_->catchUp();
  if (!on) {
    // Off means off: a path's light too, until its equipment switches the laser off and on again
    // (how a server stops the light at once when the robot's owner is lost).
    if (path_firing_) {
      path_blocked_ = true;
      path_firing_ = false;
      last_error_ = Error(ErrorKind::kRefused, "the laser was switched off (fire(false)) during the path");
    }
    manual_firing_ = false;
    return {};
  }
  if (Status ready = readyToFire(); !ready.ok()) return ready;
  if (!firing()) last_error_.reset();
  manual_firing_ = true;
  return {};
}

Status EmulatedLaser::readyToFire() const noexcept {
  if (!door_closed_ && emergency_stop_) {
    return Error(ErrorKind::kRefused,
                 "laser interlocks open: the station door is open and the emergency stop is "
                 "engaged");
  }
  if (!door_closed_) return Error(ErrorKind::kRefused, "laser interlock open: the station door is open");
  if (emergency_stop_)
    return Error(ErrorKind::kRefused, "laser interlock open: the emergency stop is engaged");
  if (station_ == 0) return Error(ErrorKind::kRefused, "no laser station selected (selectStation 1 to 4)");
  return {};
}

void EmulatedLaser::stopFiring(const Error& why) noexcept {
  if (path_firing_) path_blocked_ = true;
  manual_firing_ = false;
  path_firing_ = false;
  last_error_ = why;
}

void EmulatedLaser::setInterlocks(bool door_closed, bool emergency_stop) noexcept {
  door_closed_ = door_closed;
  emergency_stop_ = emergency_stop;
  if (firing()) {
    if (Status ready = readyToFire(); !ready.ok()) stopFiring(ready.error());
  }
}

void EmulatedLaser::applyEquipment(const Equipment& equipment, bool robot_moving) noexcept {
  if (!equipment.laser_on || !robot_moving) {
    path_firing_ = false;
    path_blocked_ = false;
    return;
  }
  if (path_blocked_) return;
  Status ready = readyToFire();
  if (ready.ok() && !(equipment.laser_power_w >= 0.0 && equipment.laser_power_w <= kMaxPowerW)) {
    ready = Error::format(ErrorKind::kInvalidArgument, "path laser power {} W is outside [0, {}] W",
                          equipment.laser_power_w, kMaxPowerW);
  }
  if (!ready.ok()) {
    path_firing_ = false;
    path_blocked_ = true;
    last_error_ = ready.error();
    return;
  }
  if (!firing()) last_error_.reset();
  path_firing_ = true;
  path_power_w_ = equipment.laser_power_w;
}

void EmulatedLaser::record(Nanoseconds t_ns, const Eigen::Vector3d& focal_point_mm,
                           const Eigen::Vector3d& beam_direction) noexcept {
  if (record_.size() == record_capacity_) {
    ++record_dropped_;
    return;
  }
  WeldSample s;
  s.t_ns = t_ns;
  s.focal_point_mm = focal_point_mm;
  s.beam_direction = beam_direction;
  s.power_w = path_firing_ ? path_power_w_ : power_setpoint_w_;
  s.station = station_;
  record_.push_back(s);
}

}  // namespace rlw

// rlw/calibration/calibration_cell.hpp — CalibrationCell: the devices a tool calibration runs
// against — the cell's interfaces, never an emulator (thesis ch. 4; docs/calibration.md): the
// robot, its controller's clock, and the sensor, coaxial camera and laser on its flange. A
// procedure needs the robot and the clock, and of the rest what it uses: the laser tool calibration
// the camera and the laser, the sensor tool calibration the sensor, the combined one the camera and
// the sensor. The cell owns the devices; these are borrowed for the run.
#pragma once

#include "rlw/interfaces/i_camera.hpp"
#include "rlw/interfaces/i_clock.hpp"
#include "rlw/interfaces/i_laser.hpp"
#include "rlw/interfaces/i_robot.hpp"
#include "rlw/interfaces/i_sensor.hpp"

namespace rlw {

struct CalibrationCell {
  IRobot* robot = nullptr;
  IClock* clock = nullptr;
  ISensor* sensor = nullptr;
  ICamera* camera = nullptr;
  ILaser* laser = nullptr;
};

}  // namespace rlw

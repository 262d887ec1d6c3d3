// cell_recording.hpp — what the cell profiles (Cell.Sync, Cell.Tracking) record about the cell of
// each test for the certificate: the robot and sensor adapters as they report themselves
// (private to conformance/src).
#pragma once

#include <string_view>

#include "rlw/core/result.hpp"
#include "rlw/interfaces/i_robot.hpp"
#include "rlw/interfaces/i_sensor.hpp"

namespace rlw::conformance {

/// Records, once per test, the robot (`robot_name` of the parameter) and the sensor adapter
/// (`sensor_name`) of a cell, from IRobot::info and ISensor::info. Their errors when they fail.
Status recordCellAdapters(std::string_view robot_name, std::string_view sensor_name, IRobot& robot, ISensor& sensor);

}  // namespace rlw::conformance

// rlw/teaching/measurement_at_rest.hpp — one seam-sensor measurement while the robot is at rest,
// the measurement of point-to-point teaching (thesis 5.2: "the sensor only measures when the robot
// is at rest"; 6.1: asynchronous, no synchronisation needed).
#pragma once

#include "rlw/core/result.hpp"
#include "rlw/core/units.hpp"
#include "rlw/interfaces/i_clock.hpp"
#include "rlw/interfaces/i_robot.hpp"
#include "rlw/interfaces/i_sensor.hpp"
#include "rlw/sensor/sensor_features.hpp"

namespace rlw {

struct MeasurementAtRestSettings {
  double trigger_rate_hz = 200.0;
  /// Give up when no result has come back after this long.
  Nanoseconds timeout_ns = 250'000'000;
  /// How often the streams are drained while waiting.
  Nanoseconds poll_ns = 4'000'000;
};

/// Switches the triggers on, takes the first result (not skipped) of a trigger sent after the
/// call began, and switches them off again. The sensor must be started in triggered mode. Errors:
/// those of the calls, kTimeout when no result came. The trigger schedule is off on every path.
Result<SensorFeatures> measureAtRest(IRobot& robot, ISensor& sensor, IClock& clock,
                                     const MeasurementAtRestSettings& settings = {});

/// Waits until the robot has stopped moving (RobotDrive::untilRest in ticks of 4 ms, the joint
/// stream drained) and then `settle_ns` more. kRefused with the robot's error when the motion did
/// not complete; kTimeout after `timeout_ns`.
Status waitUntilAtRest(IRobot& robot, IClock& clock, Nanoseconds settle_ns, Nanoseconds timeout_ns = 60'000'000'000);

}  // namespace rlw

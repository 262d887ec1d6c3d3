// rlw/teaching/reteaching.hpp — the re-teaching (replay) phase of point-to-point seam teaching
// (thesis 5.2.2, fig. 5.2; 5.6.1): a known trajectory — from teaching, a file or by hand — is
// replayed location by location with any tool, the robot at rest at each.
//
// With a sensor mounted at that tool (the thesis' dummy head, 5.5), each location is measured and
// the actual seam location T_F_G = T_F_T · T_S_G computed (eq. 5.1), which re-teaches the seam for
// this product. Replayed with the laser tool, the measurement is the deviation of the laser focal
// point from the seam (5.6.1); an emulator's truth can be sampled at each stop instead (at_rest).
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <span>
#include <vector>

#include "rlw/core/result.hpp"
#include "rlw/core/units.hpp"
#include "rlw/geometry/pose.hpp"
#include "rlw/interfaces/i_clock.hpp"
#include "rlw/interfaces/i_robot.hpp"
#include "rlw/interfaces/i_sensor.hpp"
#include "rlw/motion/frame.hpp"
#include "rlw/motion/joint_motion.hpp"
#include "rlw/motion/motion_descriptor.hpp"
#include "rlw/motion/tool.hpp"
#include "rlw/sensor/laser_line_sensor_spec.hpp"
#include "rlw/teaching/measurement_at_rest.hpp"

namespace rlw {

struct ReteachingJob {
  Tool tool;
  Frame frame;
  /// The locations T_F_T to replay, in order (at least one).
  std::vector<Pose> locations;
  MotionDescriptor step_motion{50.0, 1000.0, 1000.0, 1.0471975511965976, 10.471975511965976, 10.471975511965976};
  JointMotion approach{0.5, 0.5};
  Nanoseconds settle_ns = 200'000'000;
  /// A sensor mounted at `tool`, started in triggered mode by the caller; none: no measurement.
  ISensor* sensor = nullptr;
  LaserLineSensorSpec sensor_spec = LaserLineSensorSpec::falldorfS5A();
  MeasurementAtRestSettings measurement;
  /// Called at rest at each location, after the measurement (an emulator samples its truth here).
  std::function<void(std::size_t index)> at_rest;
};

struct ReteachPoint {
  Pose T_F_T;                             ///< the tool at rest (the robot's Here, nominal model)
  std::optional<SensorFeatures> features; ///< with a sensor
  std::optional<Pose> T_F_G;              ///< with a sensor that saw the seam: eq. 5.1
};

/// Replays the locations. Errors: kInvalidArgument for no locations, the errors of the calls,
/// kRefused when a move does not complete. An off-sheet measurement is not an error (its point
/// has features but no T_F_G).
Result<std::vector<ReteachPoint>> reteachSeam(IRobot& robot, IClock& clock, const ReteachingJob& job);

}  // namespace rlw

// rlw/teaching/point_to_point_teaching.hpp — the teaching phase of point-to-point seam teaching
// (thesis 5.2.1, fig. 5.1), on any robot with a seam sensor: IRobot, ISensor, IClock.
//
// The sensor tool starts over the seam's start. Every teach step p, with the robot at rest:
//   1. the sensor tool location T_F_S,p (the robot's Here, nominal model) goes into the Sensor
//      Trajectory Buffer and the measurement T_S_G,p (one result at rest, eq. 3.12) into the Sensor
//      Measurement Buffer: the seam location is T_F_G,p = T_F_S,p · T_S_G,p (eq. 5.1);
//   2. the safety check: the seam must be in view — an off-sheet measurement ends teaching with
//      kNotFound and the robot at rest where it measured;
//   3. the teaching algorithm (tractrix.hpp or polyfit.hpp) predicts T_F_S,p+1 and the sensor moves
//      there in a straight line (ToolMovel), then settles.
// Teaching ends when the seam locations span `length_mm` (the last step shortened to reach it).
#pragma once

#include <cstddef>
#include <functional>

#include "rlw/core/result.hpp"
#include "rlw/core/units.hpp"
#include "rlw/interfaces/i_clock.hpp"
#include "rlw/interfaces/i_robot.hpp"
#include "rlw/interfaces/i_sensor.hpp"
#include "rlw/motion/frame.hpp"
#include "rlw/motion/joint_motion.hpp"
#include "rlw/motion/motion_descriptor.hpp"
#include "rlw/motion/tool.hpp"
#include "rlw/sensor/laser_line_sensor_spec.hpp"
#include "rlw/teaching/measurement_at_rest.hpp"
#include "rlw/teaching/teaching_buffers.hpp"
#include "rlw/teaching/teaching_parameters.hpp"

namespace rlw {

struct TeachingJob {
  TeachingAlgorithm algorithm = TeachingAlgorithm::kPolyfit;
  TractrixParameters tractrix;
  PolyfitParameters polyfit;
  Tool sensor_tool;
  Frame frame;
  /// Where the sensor tool starts, in F: over the seam's start, x_S along the seam.
  Pose T_F_S_start;
  /// Teaching ends when the taught seam locations span this much (their chord length).
  double length_mm = 100.0;
  /// At most this many teach steps (a bound for a seam that never ends).
  std::size_t max_steps = 5000;
  /// The straight move between steps, and the joint move to the start.
  MotionDescriptor step_motion{50.0, 1000.0, 1000.0, 1.0471975511965976, 10.471975511965976, 10.471975511965976};
  JointMotion approach{0.5, 0.5};
  /// Rest after each move before measuring.
  Nanoseconds settle_ns = 200'000'000;
  MeasurementAtRestSettings measurement;
  /// Called after every step: the step and the chord length taught so far (progress reports).
  std::function<void(std::size_t step, double taught_mm)> on_step;

  Status validate() const noexcept;
};

struct TaughtSeam {
  TeachingBuffers buffers;
  double length_mm = 0.0;      ///< chord length of the seam locations
  Nanoseconds duration_ns = 0; ///< controller time from the start to the last measurement
  /// Teach steps that joint 4 or 6 would have taken past its limit, taken after unwinding the wrist
  /// at rest (rlw/teaching/wrist_unwinding.hpp).
  std::size_t wrist_unwindings = 0;
};

/// Teaches the seam (see the file comment). The sensor must be stopped; it is started, and stopped
/// again on every path. Errors: kNotFound when the seam leaves the field of view (the message says
/// at which step and after how much), kInvalidArgument for a bad job, the errors of the robot and
/// sensor calls, kRefused when a move does not complete. A step refused with kJointLimit (joint 4
/// or 6 at its limit) is taken again after unwindWrist; refused again, its error is returned.
Result<TaughtSeam> teachSeam(IRobot& robot, ISensor& sensor, IClock& clock, const LaserLineSensorSpec& spec,
                             const TeachingJob& job);

}  // namespace rlw

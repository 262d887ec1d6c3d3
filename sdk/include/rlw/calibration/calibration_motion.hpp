// rlw/calibration/calibration_motion.hpp — CalibrationMotion: how a tool calibration moves the
// robot between its measurements (thesis 4.2.3, 4.3.3): a joint move to the first pose, straight
// tool moves (ToolMovel) between the measuring poses, and a wait at rest before each measurement.
#pragma once

#include "rlw/core/result.hpp"
#include "rlw/core/units.hpp"
#include "rlw/motion/joint_motion.hpp"
#include "rlw/motion/motion_descriptor.hpp"

namespace rlw {

struct CalibrationMotion {
  /// The joint move (ToolMovej) to the first pose over an object.
  JointMotion approach{0.3, 0.3};
  /// The straight moves between the measuring poses.
  MotionDescriptor between{100.0, 1000.0, 1000.0, degToRad(90.0), degToRad(900.0), degToRad(900.0)};
  /// At rest this long before measuring: the servo and the links settle (s, in [0, 10]).
  double settle_s = 0.1;
  /// A move that has not ended after this long fails (s, in (0, 600]).
  double move_timeout_s = 60.0;

  Status validate() const noexcept;
};

}  // namespace rlw

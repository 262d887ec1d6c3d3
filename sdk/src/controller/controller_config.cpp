// controller_config.cpp — validation of the controller runtime's configuration
// (rlw/controller/controller_config.hpp).
#include "rlw/controller/controller_config.hpp"

#include "rlw/interfaces/robot_info.hpp"

namespace rlw {

Status ControllerConfig::validate() const noexcept {
  if (Status s = robot.validate(); !s.ok()) return s;
  if (motion.cycle_ns <= 0) {
    return Error::format(ErrorKind::kInvalidArgument, "controller cycle {} ns must be positive", motion.cycle_ns);
  }
  if (!(encoder_resolution_rad > 0.0 && encoder_resolution_rad <= kMaxEncoderResolutionRad)) {
    return Error::format(ErrorKind::kInvalidArgument,
                         "encoder resolution {} rad is out of range; allowed above 0 up to {} rad (RobotInfo's bound)",
                         encoder_resolution_rad, kMaxEncoderResolutionRad);
  }
  if (sample_capacity == 0 || trigger_capacity == 0) {
    return Error::format(ErrorKind::kInvalidArgument,
                         "stream capacities (joint samples {}, trigger events {}) must be positive",
                         sample_capacity, trigger_capacity);
  }
  return {};
}

}  // namespace rlw

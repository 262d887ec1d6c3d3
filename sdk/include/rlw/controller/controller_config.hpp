// rlw/controller/controller_config.hpp — ControllerConfig: what makes one controller runtime: the
// arm's nominal model and limits, the setpoint generator and its cycle, the optional IGM correction
// (thesis 7.2), the encoders' step and the sizes of the controller's streams (6.5.1).
#pragma once

#include <cstddef>
#include <optional>
#include <string>

#include "rlw/core/result.hpp"
#include "rlw/kinematics/actual_robot_model.hpp"
#include "rlw/kinematics/robot_spec.hpp"
#include "rlw/motion/motion_controller.hpp"

namespace rlw {

struct ControllerConfig {
  /// What RobotInfo names: the adapter and its version.
  std::string adapter_name = "controller-runtime";
  std::string adapter_version;
  /// The nominal model the setpoint generator uses, and the joint limits.
  RobotSpec robot = RobotSpec::rx90();
  /// The setpoint generator; its cycle_ns is the controller cycle.
  MotionControllerConfig motion;
  /// When set, every setpoint of the generator is corrected to first order with this identified
  /// model (rlw/kinematics/first_order_igm_correction.hpp), joint targets of moveJ are mapped into
  /// the generator's nominal joints, and here(tool, frame) computes with this model's DGM.
  std::optional<ActualRobotModel> identified_model;
  /// The encoders' step, reported in RobotInfo; (0, kMaxEncoderResolutionRad].
  double encoder_resolution_rad = 1e-6;
  std::size_t sample_capacity = 2500;   ///< joint samples kept (10 s at 4 ms)
  std::size_t trigger_capacity = 2000;  ///< trigger events kept (10 s at 200 Hz)

  /// kInvalidArgument naming the first value out of range.
  Status validate() const noexcept;
};

}  // namespace rlw

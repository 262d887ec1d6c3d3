// calibration_session.hpp — what the reference calibration procedures share while they run
// (internal to the calibration area): the cell and the control, the result being built, the robot
// moves with their cancellation point and wait at rest, Here, camera images, sensor profiles, and
// the failures as CalibrationError values.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "rlw/calibration/calibration_motion.hpp"
#include "rlw/calibration/i_calibration.hpp"
#include "rlw/motion/tool.hpp"

namespace rlw::calibration_detail {

/// nullopt: the step goes on; otherwise why it stopped.
using StepStatus = std::optional<CalibrationError>;

class Session {
 public:
  Session(const CalibrationCell& cell, const CalibrationControl& control, const CalibrationMotion& motion,
          CalibrationResult& result)
      : cell_(cell), control_(control), motion_(motion), result_(result) {}

  static CalibrationError failure(CalibrationStep step, CalibrationFailure failure, const Error& detail) {
    return CalibrationError{step, failure, detail};
  }

  /// The robot and clock are there, the robot reports its cycle, power is on.
  StepStatus start(CalibrationStep step);
  /// A joint move (ToolMovej) of the tool to T_B_T, then at rest and settled. Cancellation point.
  StepStatus approach(CalibrationStep step, const Tool& tool, const Pose& T_B_T);
  /// A straight move (ToolMovel) of the tool to T_B_T, then at rest and settled. Cancellation point.
  StepStatus moveTo(CalibrationStep step, const Tool& tool, const Pose& T_B_T);
  /// Sleeps on the controller's clock.
  StepStatus wait(CalibrationStep step, double seconds);
  /// T_B_T from the measured joints and the controller's nominal model.
  StepStatus here(CalibrationStep step, const Tool& tool, Pose& T_B_T);
  /// One camera image, handed to the control's on_image with `label`.
  StepStatus capture(CalibrationStep step, const std::string& label, Image& image);
  /// `count` laser-line profiles (non-empty), free-running or, where the sensor does not run free,
  /// triggered by the robot.
  StepStatus profiles(CalibrationStep step, int count, std::vector<std::vector<Eigen::Vector2d>>& out);

  /// Records an iteration and hands it to the control.
  void report(const CalibrationIteration& iteration);
  /// Hands an image to the control.
  void show(const std::string& label, const Image& image) const;

  const CalibrationCell& cell() const noexcept { return cell_; }
  CalibrationResult& result() noexcept { return result_; }

 private:
  StepStatus waitForRest(CalibrationStep step, std::string_view what);
  StepStatus cancelPoint(CalibrationStep step) const;

  CalibrationCell cell_;
  const CalibrationControl& control_;
  CalibrationMotion motion_;
  CalibrationResult& result_;
  Nanoseconds cycle_ns_ = 4'000'000;
};

/// A device's error as the failure of a step: "what: the device's message".
CalibrationError deviceFailure(CalibrationStep step, std::string_view what, const Error& error);

}  // namespace rlw::calibration_detail

// calibration_session.cpp — robot moves, images, profiles and failures of the reference
// calibration procedures (calibration_session.hpp).
#include "calibration_session.hpp"

#include <array>
#include <cmath>

#include <fmt/format.h>

#include "rlw/experiments/robot_drive.hpp"
#include "rlw/motion/frame.hpp"

namespace rlw::calibration_detail {
namespace {

Nanoseconds secondsToNs(double s) noexcept { return static_cast<Nanoseconds>(std::llround(s * 1e9)); }

}  // namespace

CalibrationError deviceFailure(CalibrationStep step, std::string_view what, const Error& error) {
  return CalibrationError{step, CalibrationFailure::kDevice,
                          Error::format(error.kind(), "{}: {}", what, error.message())};
}

StepStatus Session::start(CalibrationStep step) {
  if (cell_.robot == nullptr || cell_.clock == nullptr) {
    return failure(step, CalibrationFailure::kInvalidConfig,
                   Error(ErrorKind::kInvalidArgument, "the calibration cell has no robot or no clock"));
  }
  const Result<RobotInfo> info = cell_.robot->info();
  if (!info.ok()) return deviceFailure(step, "IRobot::info", info.error());
  cycle_ns_ = info->cycle_time_ns > 0 ? info->cycle_time_ns : 4'000'000;
  const Result<RobotStatus> status = cell_.robot->status();
  if (!status.ok()) return deviceFailure(step, "IRobot::status", status.error());
  if (!status->powered) {
    if (const Status powered = cell_.robot->enablePower(); !powered) {
      return deviceFailure(step, "IRobot::enablePower", powered.error());
    }
  }
  return std::nullopt;
}

StepStatus Session::cancelPoint(CalibrationStep step) const {
  if (control_.cancel_requested && control_.cancel_requested()) {
    return failure(step, CalibrationFailure::kCancelled,
                   Error(ErrorKind::kRefused, "cancelled before the next robot move; the robot is at rest"));
  }
  return std::nullopt;
}

StepStatus Session::approach(CalibrationStep step, const Tool& tool, const Pose& T_B_T) {
  if (StepStatus cancelled = cancelPoint(step)) return cancelled;
  if (const Status moved = cell_.robot->moveJ(T_B_T, tool, Frame{}, motion_.approach); !moved) {
    return deviceFailure(step, fmt::format("ToolMovej of the {} tool", tool.name), moved.error());
  }
  return waitForRest(step, "ToolMovej");
}

StepStatus Session::moveTo(CalibrationStep step, const Tool& tool, const Pose& T_B_T) {
  if (StepStatus cancelled = cancelPoint(step)) return cancelled;
  if (const Status moved = cell_.robot->moveL(T_B_T, tool, Frame{}, motion_.between); !moved) {
    // A controller may refuse a move to where the tool already is: then there is nothing to do.
    if (moved.error().kind() == ErrorKind::kInvalidArgument) {
      const Result<Pose> now = cell_.robot->here(tool, Frame{});
      if (now.ok() && now->distanceTo(T_B_T) < 0.01 && now->angleTo(T_B_T) < 1e-4) return std::nullopt;
    }
    return deviceFailure(step, fmt::format("ToolMovel of the {} tool", tool.name), moved.error());
  }
  return waitForRest(step, "ToolMovel");
}

StepStatus Session::waitForRest(CalibrationStep step, std::string_view what) {
  // The SDK's one drive loop (rlw/experiments/robot_drive.hpp), in ticks of two cycles.
  RobotDrive drive(*cell_.robot, *cell_.clock, cycle_ns_, 2);
  const Result<RobotStatus> status = drive.untilRest(secondsToNs(motion_.move_timeout_s), nullptr);
  if (!status.ok()) {
    if (status.error().kind() == ErrorKind::kTimeout) (void)cell_.robot->stop();
    return deviceFailure(step, fmt::format("{}, waiting for rest", what), status.error());
  }
  if (status->last_stop != StopReason::kCompleted) {
    const Error why = status->last_error.value_or(
        Error::format(ErrorKind::kRefused, "the move ended with '{}'", toString(status->last_stop)));
    return deviceFailure(step, what, why);
  }
  return wait(step, motion_.settle_s);
}

StepStatus Session::wait(CalibrationStep step, double seconds) {
  if (seconds <= 0.0) return std::nullopt;
  if (const Status slept = cell_.clock->sleepFor(secondsToNs(seconds)); !slept) {
    return deviceFailure(step, "IClock::sleepFor", slept.error());
  }
  return std::nullopt;
}

StepStatus Session::here(CalibrationStep step, const Tool& tool, Pose& T_B_T) {
  const Result<Pose> pose = cell_.robot->here(tool, Frame{});
  if (!pose.ok()) return deviceFailure(step, "IRobot::here", pose.error());
  T_B_T = *pose;
  return std::nullopt;
}

StepStatus Session::capture(CalibrationStep step, const std::string& label, Image& image) {
  if (cell_.camera == nullptr) {
    return failure(step, CalibrationFailure::kInvalidConfig,
                   Error(ErrorKind::kInvalidArgument, "the calibration cell has no coaxial camera"));
  }
  Result<Image> captured = cell_.camera->capture();
  if (!captured.ok()) return deviceFailure(step, "ICamera::capture", captured.error());
  if (captured->width_px <= 0 || captured->height_px <= 0 ||
      captured->pixels.size() !=
          static_cast<std::size_t>(captured->width_px) * static_cast<std::size_t>(captured->height_px)) {
    return deviceFailure(step, "ICamera::capture",
                         Error::format(ErrorKind::kInternal, "an image of {} x {} pixels came with {} bytes",
                                       captured->width_px, captured->height_px, captured->pixels.size()));
  }
  image = std::move(*captured);
  show(label, image);
  return std::nullopt;
}

StepStatus Session::profiles(CalibrationStep step, int count, std::vector<std::vector<Eigen::Vector2d>>& out) {
  if (cell_.sensor == nullptr) {
    return failure(step, CalibrationFailure::kInvalidConfig,
                   Error(ErrorKind::kInvalidArgument, "the calibration cell has no sensor"));
  }
  ISensor& sensor = *cell_.sensor;
  (void)sensor.stop();  // whatever ran before; stopping a stopped sensor is not an error
  std::array<SensorResult, 32> batch;
  const auto drain = [&](bool keep) -> StepStatus {
    for (;;) {
      const Result<std::size_t> n = sensor.drainResults(batch);
      if (!n.ok()) return deviceFailure(step, "ISensor::drainResults", n.error());
      for (std::size_t i = 0; i < *n && keep; ++i) {
        if (!batch[i].skipped && !batch[i].profile_mm.empty() && out.size() < static_cast<std::size_t>(count)) {
          out.push_back(std::move(batch[i].profile_mm));
        }
      }
      if (*n < batch.size()) return std::nullopt;
    }
  };
  if (StepStatus drained = drain(false)) return drained;  // old results belong to other poses
  bool triggered = false;
  Status started = sensor.start(SensorMode::kFreeRunning);
  if (!started && started.error().kind() == ErrorKind::kUnsupported) {
    TriggerSchedule schedule;
    schedule.enabled = true;
    schedule.rate_hz = 50.0;
    if (const Status set = cell_.robot->setTriggerSchedule(schedule); !set) {
      return deviceFailure(step, "IRobot::setTriggerSchedule", set.error());
    }
    triggered = true;
    started = sensor.start(SensorMode::kTriggered);
  }
  if (!started) return deviceFailure(step, "ISensor::start", started.error());
  out.clear();
  StepStatus outcome;
  const Nanoseconds poll_ns = 20'000'000;
  const Nanoseconds timeout_ns = 2'000'000'000 + static_cast<Nanoseconds>(count) * 100'000'000;
  for (Nanoseconds waited = 0; out.size() < static_cast<std::size_t>(count); waited += poll_ns) {
    if (waited > timeout_ns) {
      outcome = failure(step, CalibrationFailure::kObjectNotInView,
                        Error::format(ErrorKind::kTimeout,
                                      "the sensor sent {} profiles in {:.1f} s; {} were asked for: is the "
                                      "object in view and does the sensor send profiles?",
                                      out.size(), nsToSeconds(waited), count));
      break;
    }
    if (const Status slept = cell_.clock->sleepFor(poll_ns); !slept) {
      outcome = deviceFailure(step, "IClock::sleepFor", slept.error());
      break;
    }
    if ((outcome = drain(true))) break;
  }
  (void)sensor.stop();
  if (triggered) (void)cell_.robot->setTriggerSchedule(TriggerSchedule{});
  return outcome;
}

void Session::report(const CalibrationIteration& iteration) {
  result_.iterations.push_back(iteration);
  if (control_.on_iteration) control_.on_iteration(iteration);
}

void Session::show(const std::string& label, const Image& image) const {
  if (control_.on_image) control_.on_image(label, image);
}

}  // namespace rlw::calibration_detail

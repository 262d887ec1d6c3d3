// controller_runtime.cpp — the controller runtime: the cycle (setpoint generator, drives, encoders,
// streams, process outputs, triggers), power and emergency stop, and the IRobot calls
// (rlw/controller/controller_runtime.hpp).
#include "rlw/controller/controller_runtime.hpp"

#include <cmath>
#include <utility>

#include "rlw/kinematics/dgm.hpp"

namespace rlw {

Result<std::unique_ptr<ControllerRuntime>> ControllerRuntime::create(const ControllerConfig& config,
                                                                     IJointPort& port, ITriggerOutput& triggers) {
  if (Status valid = config.validate(); !valid.ok()) return valid.error();
  const JointVector q_held = port.heldPosition();
  // With the IGM correction the generator works in the nominal model's joints: it starts where it
  // must believe the arm at q_held to be.
  JointVector q_generator = q_held;
  std::optional<FirstOrderIgmCorrection> correction;
  if (config.identified_model) {
    Result<FirstOrderIgmCorrection> made = FirstOrderIgmCorrection::create(config.robot, *config.identified_model);
    if (!made.ok()) return made.error();
    const Result<JointVector> q = made->uncorrect(q_held);
    if (!q.ok()) return q.error();
    q_generator = *q;
    correction.emplace(std::move(*made));
  }
  Result<std::unique_ptr<MotionController>> motion = MotionController::create(config.robot, config.motion, q_generator);
  if (!motion.ok()) return motion.error();
  return std::unique_ptr<ControllerRuntime>(
      new ControllerRuntime(config, port, triggers, std::move(*motion), std::move(correction), q_held));
}

ControllerRuntime::ControllerRuntime(const ControllerConfig& config, IJointPort& port, ITriggerOutput& triggers,
                                     std::unique_ptr<MotionController> motion,
                                     std::optional<FirstOrderIgmCorrection> correction, const JointVector& q_held_rad)
    : config_(config),
      port_(&port),
      trigger_output_(&triggers),
      motion_(std::move(motion)),
      correction_(std::move(correction)),
      samples_(config.sample_capacity),
      triggers_(config.trigger_capacity) {
  if (correction_) correction_delta_ = q_held_rad - motion_->desiredJoints();
  measured_.q_rad = port_->readEncoders().q_rad;  // at rest: no velocity yet
  JointSample first;
  first.q_desired_rad = q_held_rad;
  first.q_measured_rad = measured_.q_rad;
  samples_.push(first);
}

ControllerRuntime::~ControllerRuntime() = default;

// ---- the cycle ----

void ControllerRuntime::correct(Setpoint& setpoint) noexcept {
  const Result<JointVector> corrected = correction_->correct(setpoint.q_rad);
  const JointVector delta = corrected.ok() ? JointVector(*corrected - setpoint.q_rad) : correction_delta_;
  setpoint.q_rad += delta;
  setpoint.qd_rad_s += (delta - correction_delta_) / nsToSeconds(config_.motion.cycle_ns);
  correction_delta_ = delta;
}

Setpoint ControllerRuntime::cycle(Nanoseconds t_end_ns) noexcept {
  pollInputs();
  Setpoint setpoint = motion_->cycle();
  if (correction_) correct(setpoint);
  port_->writeSetpoint(setpoint.q_rad, setpoint.qd_rad_s);
  ++cycle_;
  now_ns_ = t_end_ns;
  measured_ = port_->readEncoders();
  JointSample sample;
  sample.t_ns = t_end_ns;
  sample.cycle = cycle_;
  sample.q_desired_rad = setpoint.q_rad;
  sample.qd_desired_rad_s = setpoint.qd_rad_s;
  sample.q_measured_rad = measured_.q_rad;
  sample.qd_measured_rad_s = measured_.qd_rad_s;
  samples_.push(sample);
  port_->writeProcessOutputs(ProcessOutputs{setpoint.equipment, setpoint.moving});
  emitTriggers(t_end_ns);
  finishPowerDown();
  return setpoint;
}

void ControllerRuntime::emitTriggers(Nanoseconds t_end_ns) noexcept {
  if (!schedule_.enabled) return;
  // At most kMaxTriggerRateHz (TriggerSchedule::validate): a bounded number per cycle.
  while (next_trigger_ns_ < t_end_ns) {
    const TriggerEvent event{next_trigger_index_++, next_trigger_ns_};
    triggers_.push(event);
    trigger_output_->send(event);
    ++schedule_count_;
    next_trigger_ns_ =
        schedule_start_ns_ + std::llround(static_cast<double>(schedule_count_) * 1e9 / schedule_.rate_hz);
  }
}

void ControllerRuntime::finishPowerDown() noexcept {
  if (!power_down_pending_ || motion_->moving()) return;
  if (port_->switchPowerOff()) {
    powered_ = false;
    power_down_pending_ = false;
  }
}

void ControllerRuntime::pollInputs() noexcept {
  const bool engaged = port_->emergencyStopEngaged();
  if (!engaged) {
    emergency_stop_ = false;
    return;
  }
  if (emergency_stop_) return;
  emergency_stop_ = true;
  if (!powered_) return;
  motion_->stop(StopReason::kEmergencyStop, true);
  power_down_pending_ = true;
  finishPowerDown();
}

Status ControllerRuntime::readyToMove() const noexcept {
  if (emergency_stop_) {
    return Error(ErrorKind::kRefused, "the emergency stop is engaged: release it, then enablePower()");
  }
  if (power_down_pending_) {
    return Error(ErrorKind::kRefused, "the arm is stopping because its power is being switched off");
  }
  if (!powered_) return Error(ErrorKind::kRefused, "arm power is off: call enablePower() first");
  return {};
}

// ---- IRobot ----

Result<RobotInfo> ControllerRuntime::info() {
  pollInputs();
  RobotInfo info;
  info.adapter_name = config_.adapter_name;
  info.adapter_version = config_.adapter_version;
  info.spec = config_.robot;
  info.cycle_time_ns = config_.motion.cycle_ns;
  info.trajectory_capacity = config_.motion.trajectory_capacity;
  info.encoder_resolution_rad = config_.encoder_resolution_rad;
  return info;
}

Result<RobotStatus> ControllerRuntime::status() {
  pollInputs();
  RobotStatus s;
  s.time_ns = now_ns_;
  s.powered = powered_;
  s.emergency_stop = emergency_stop_;
  s.moving = motion_->moving();
  s.decelerating_to_end = motion_->deceleratingToEnd();
  s.buffer_room = motion_->bufferRoom();
  s.samples_dropped = samples_.dropped();
  s.last_stop = motion_->lastStop();
  s.last_error = motion_->lastError();
  return s;
}

Result<JointVector> ControllerRuntime::here() {
  pollInputs();
  return measured_.q_rad;
}

Result<Pose> ControllerRuntime::here(const Tool& tool, const Frame& frame) {
  pollInputs();
  // Eq. 3.33: T_F_T = T_B_F⁻¹ · T_B_N(q_m) · T_N_T, with the controller's model.
  const Pose T_B_N =
      correction_ ? correction_->model().dgm(measured_.q_rad) : dgm(config_.robot.geometry, measured_.q_rad);
  return frame.T_B_F.inverse() * T_B_N * tool.T_N_T;
}

Status ControllerRuntime::enablePower() {
  pollInputs();
  if (emergency_stop_) {
    return Error(ErrorKind::kRefused, "cannot enable power while the emergency stop is engaged; release it first");
  }
  if (power_down_pending_) {
    return Error(ErrorKind::kRefused, "cannot enable power while the arm stops after its power was disabled");
  }
  if (powered_) return {};
  if (Status on = port_->switchPowerOn(); !on.ok()) return on;
  powered_ = true;
  return {};
}

Status ControllerRuntime::disablePower() {
  pollInputs();
  if (!powered_ || power_down_pending_) return {};
  if (motion_->moving()) motion_->stop(StopReason::kPowerLost, true);
  power_down_pending_ = true;
  finishPowerDown();
  return {};
}

Status ControllerRuntime::moveJ(const JointVector& target_rad, const JointMotion& motion) {
  pollInputs();
  if (Status ready = readyToMove(); !ready.ok()) return ready;
  if (correction_) {  // the generator's joints whose correction is the target
    const Result<JointVector> target = correction_->uncorrect(target_rad);
    if (!target.ok()) return target.error();
    return motion_->moveJ(*target, motion);
  }
  return motion_->moveJ(target_rad, motion);
}

Status ControllerRuntime::moveJ(const Pose& T_F_T, const Tool& tool, const Frame& frame, const JointMotion& motion) {
  pollInputs();
  if (Status ready = readyToMove(); !ready.ok()) return ready;
  return motion_->moveJ(T_F_T, tool, frame, motion);
}

Status ControllerRuntime::moveL(const Pose& T_F_T, const Tool& tool, const Frame& frame,
                                const MotionDescriptor& motion) {
  pollInputs();
  if (Status ready = readyToMove(); !ready.ok()) return ready;
  return motion_->moveL(T_F_T, tool, frame, motion);
}

Status ControllerRuntime::startTrajectory(const Tool& tool, const Frame& frame, std::span<const PathPoint> points) {
  pollInputs();
  if (Status ready = readyToMove(); !ready.ok()) return ready;
  return motion_->startTrajectory(tool, frame, points);
}

Status ControllerRuntime::appendTrajectory(std::span<const PathPoint> points) {
  pollInputs();
  return motion_->appendTrajectory(points);
}

Status ControllerRuntime::oscillate(const Tool& tool, const Frame& frame, const OscillationMove& move) {
  pollInputs();
  if (Status ready = readyToMove(); !ready.ok()) return ready;
  return motion_->oscillate(tool, frame, move);
}

Status ControllerRuntime::stop() {
  pollInputs();
  // An emergency stop or a power-down already stops the arm, on the steeper ramp: keep it so.
  if (!power_down_pending_) motion_->stop(StopReason::kStopRequested, false);
  return {};
}

Result<std::size_t> ControllerRuntime::drainJointSamples(std::span<JointSample> out) {
  pollInputs();
  return samples_.drain(out);
}

Status ControllerRuntime::setTriggerSchedule(const TriggerSchedule& schedule) {
  pollInputs();
  // validate() bounds the rate to kMaxTriggerRateHz: a bounded number of triggers per cycle.
  if (Status valid = schedule.validate(); !valid.ok()) return valid;
  schedule_ = schedule;
  schedule_start_ns_ = now_ns_ + schedule.phase_ns;
  schedule_count_ = 0;
  next_trigger_ns_ = schedule_start_ns_;
  return {};
}

Result<std::size_t> ControllerRuntime::drainTriggerEvents(std::span<TriggerEvent> out) {
  pollInputs();
  return triggers_.drain(out);
}

}  // namespace rlw

// emulated_robot.cpp — the emulated robot controller: the cycle (setpoint generator, joint
// controller, encoders, streams), power and emergency stop, and the IRobot calls
// (rlw/emulator/emulated_robot.hpp).
#include "rlw/emulator/emulated_robot.hpp"

#include <cmath>

#include "fixed_ring.hpp"
#include "rlw/emulator/emulated_cell.hpp"
#include "rlw/kinematics/dgm.hpp"

namespace rlw {

using emulator_detail::FixedRing;

EmulatedRobot::EmulatedRobot(EmulatedCell& cell, const EmulatedCellConfig& config,
                             std::unique_ptr<MotionController> motion)
    : cell_(&cell),
      spec_(config.robot),
      cycle_ns_(config.motion.cycle_ns),
      trajectory_capacity_(config.motion.trajectory_capacity),
      encoder_resolution_rad_(config.encoder_resolution_rad),
      motion_(std::move(motion)),
      servo_(config.joint_controller, config.elasticity, config.motion.cycle_ns, config.q_initial_rad),
      noise_(config.seed),
      q_setpoint_(config.q_initial_rad),
      q_measured_rad_(config.q_initial_rad),
      qd_measured_rad_s_(JointVector::Zero()),
      samples_(std::make_unique<FixedRing<JointSample>>(config.sample_capacity)),
      triggers_(std::make_unique<FixedRing<TriggerEvent>>(config.trigger_capacity)) {
  if (config.identified_model) {
    Result<FirstOrderIgmCorrection> correction = FirstOrderIgmCorrection::create(config.robot, *config.identified_model);
    if (correction.ok()) {  // the cell validated it before making the robot
      correction_.emplace(std::move(*correction));
      correction_delta_ = config.q_initial_rad - motion_->desiredJoints();
    }
  }
  cycle_triggers_.reserve(
      static_cast<std::size_t>(std::ceil(kMaxTriggerRateHz * nsToSeconds(config.motion.cycle_ns))) + 2);
  measure();
  qd_measured_rad_s_.setZero();
  JointSample first;
  first.q_desired_rad = q_setpoint_;
  first.q_measured_rad = q_measured_rad_;
  samples_->push(first);
}

EmulatedRobot::~EmulatedRobot() = default;

// ---- the cycle ----

void EmulatedRobot::correct(Setpoint& setpoint) noexcept {
  const Result<JointVector> corrected = correction_->correct(setpoint.q_rad);
  const JointVector delta = corrected.ok() ? JointVector(*corrected - setpoint.q_rad) : correction_delta_;
  setpoint.q_rad += delta;
  setpoint.qd_rad_s += (delta - correction_delta_) / nsToSeconds(cycle_ns_);
  correction_delta_ = delta;
}

Setpoint EmulatedRobot::step(Nanoseconds t_end_ns) noexcept {
  Setpoint setpoint = motion_->cycle();
  if (correction_) correct(setpoint);
  q_setpoint_ = setpoint.q_rad;
  if (powered_) {
    servo_.follow(setpoint.q_rad, setpoint.qd_rad_s);
  } else {
    servo_.hold();
  }
  ++cycle_;
  measure();
  JointSample sample;
  sample.t_ns = t_end_ns;
  sample.cycle = cycle_;
  sample.q_desired_rad = setpoint.q_rad;
  sample.qd_desired_rad_s = setpoint.qd_rad_s;
  sample.q_measured_rad = q_measured_rad_;
  sample.qd_measured_rad_s = qd_measured_rad_s_;
  samples_->push(sample);
  emitTriggers(t_end_ns);
  finishPowerDown();
  return setpoint;
}

void EmulatedRobot::measure() noexcept {
  const double step = encoder_resolution_rad_;
  const JointVector previous = q_measured_rad_;
  for (int j = 0; j < kJointCount; ++j) {
    const double noisy = servo_.position()[j] + noise_.symmetric(step);
    q_measured_rad_[j] = std::round(noisy / step) * step;
  }
  qd_measured_rad_s_ = (q_measured_rad_ - previous) / nsToSeconds(cycle_ns_);
}

void EmulatedRobot::emitTriggers(Nanoseconds t_end_ns) noexcept {
  cycle_triggers_.clear();
  if (!schedule_.enabled) return;
  while (next_trigger_ns_ < t_end_ns) {
    const TriggerEvent event{next_trigger_index_++, next_trigger_ns_};
    triggers_->push(event);
    // Never more than the reserve (the schedule is at most kMaxTriggerRateHz): no allocation.
    if (cycle_triggers_.size() < cycle_triggers_.capacity()) cycle_triggers_.push_back(event);
    ++schedule_count_;
    next_trigger_ns_ =
        schedule_start_ns_ + std::llround(static_cast<double>(schedule_count_) * 1e9 / schedule_.rate_hz);
  }
}

void EmulatedRobot::finishPowerDown() noexcept {
  if (!power_down_pending_ || motion_->moving()) return;
  const double step = encoder_resolution_rad_;
  const bool settled = (q_setpoint_ - servo_.position()).cwiseAbs().maxCoeff() <= step &&
                       servo_.velocity().cwiseAbs().maxCoeff() * nsToSeconds(cycle_ns_) <= step;
  const int max_wait_cycles = static_cast<int>(1'000'000'000 / cycle_ns_);
  if (settled || ++power_down_wait_cycles_ >= max_wait_cycles) {
    powered_ = false;
    power_down_pending_ = false;
    power_down_wait_cycles_ = 0;
    servo_.brake();
  }
}

void EmulatedRobot::pressEmergencyStop() noexcept {
  emergency_stop_ = true;
  if (!powered_) return;
  motion_->stop(StopReason::kEmergencyStop, true);
  power_down_pending_ = true;
  finishPowerDown();
}

void EmulatedRobot::releaseEmergencyStop() noexcept { emergency_stop_ = false; }

Status EmulatedRobot::readyToMove() const noexcept {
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

Result<RobotInfo> EmulatedRobot::info() {
  cell_->catchUp();
  RobotInfo info;
  info.adapter_name = "emulator";
  info.adapter_version = RLW_EMULATOR_VERSION;
  info.spec = spec_;
  info.cycle_time_ns = cycle_ns_;
  info.trajectory_capacity = trajectory_capacity_;
  info.encoder_resolution_rad = encoder_resolution_rad_;
  return info;
}

Result<RobotStatus> EmulatedRobot::status() {
  cell_->catchUp();
  RobotStatus s;
  s.time_ns = cell_->clock_.now();
  s.powered = powered_;
  s.emergency_stop = emergency_stop_;
  s.moving = motion_->moving();
  s.decelerating_to_end = motion_->deceleratingToEnd();
  s.buffer_room = motion_->bufferRoom();
  s.samples_dropped = samples_->dropped();
  s.last_stop = motion_->lastStop();
  s.last_error = motion_->lastError();
  return s;
}

Result<JointVector> EmulatedRobot::here() {
  cell_->catchUp();
  return q_measured_rad_;
}

Result<Pose> EmulatedRobot::here(const Tool& tool, const Frame& frame) {
  cell_->catchUp();
  // Eq. 3.33: T_F_T = T_B_F⁻¹ · T_B_N(q_m) · T_N_T, with the controller's model.
  const Pose T_B_N = correction_ ? correction_->model().dgm(q_measured_rad_) : dgm(spec_.geometry, q_measured_rad_);
  return frame.T_B_F.inverse() * T_B_N * tool.T_N_T;
}

Status EmulatedRobot::enablePower() {
  cell_->catchUp();
  if (emergency_stop_) {
    return Error(ErrorKind::kRefused,
                 "cannot enable power while the emergency stop is engaged; release it first");
  }
  if (power_down_pending_) {
    return Error(ErrorKind::kRefused, "cannot enable power while the arm stops after its power was disabled");
  }
  powered_ = true;
  return {};
}

Status EmulatedRobot::disablePower() {
  cell_->catchUp();
  if (!powered_ || power_down_pending_) return {};
  if (motion_->moving()) motion_->stop(StopReason::kPowerLost, true);
  power_down_pending_ = true;
  finishPowerDown();
  return {};
}

Status EmulatedRobot::moveJ(const JointVector& target_rad, const JointMotion& motion) {
  cell_->catchUp();
  if (Status ready = readyToMove(); !ready.ok()) return ready;
  if (correction_) {  // the generator's joints whose correction is the target
    const Result<JointVector> target = correction_->uncorrect(target_rad);
    if (!target.ok()) return target.error();
    return motion_->moveJ(*target, motion);
  }
  return motion_->moveJ(target_rad, motion);
}

Status EmulatedRobot::moveJ(const Pose& T_F_T, const Tool& tool, const Frame& frame,
                            const JointMotion& motion) {
  cell_->catchUp();
  if (Status ready = readyToMove(); !ready.ok()) return ready;
  return motion_->moveJ(T_F_T, tool, frame, motion);
}

Status EmulatedRobot::moveL(const Pose& T_F_T, const Tool& tool, const Frame& frame,
                            const MotionDescriptor& motion) {
  cell_->catchUp();
  if (Status ready = readyToMove(); !ready.ok()) return ready;
  return motion_->moveL(T_F_T, tool, frame, motion);
}

Status EmulatedRobot::startTrajectory(const Tool& tool, const Frame& frame,
                                      std::span<const PathPoint> points) {
  cell_->catchUp();
  if (Status ready = readyToMove(); !ready.ok()) return ready;
  return motion_->startTrajectory(tool, frame, points);
}

Status EmulatedRobot::appendTrajectory(std::span<const PathPoint> points) {
  cell_->catchUp();
  return motion_->appendTrajectory(points);
}

Status EmulatedRobot::oscillate(const Tool& tool, const Frame& frame, const OscillationMove& move) {
  cell_->catchUp();
  if (Status ready = readyToMove(); !ready.ok()) return ready;
  return motion_->oscillate(tool, frame, move);
}

Status EmulatedRobot::stop() {
  cell_->catchUp();
  // An emergency stop or a power-down already stops the arm, on the steeper ramp: keep it so.
  if (!power_down_pending_) motion_->stop(StopReason::kStopRequested, false);
  return {};
}

Result<std::size_t> EmulatedRobot::drainJointSamples(std::span<JointSample> out) {
  cell_->catchUp();
  return samples_->drain(out);
}

Status EmulatedRobot::setTriggerSchedule(const TriggerSchedule& schedule) {
  cell_->catchUp();
  // validate() bounds the rate to kMaxTriggerRateHz, which the cycle's trigger reserve is sized for.
  if (Status valid = schedule.validate(); !valid.ok()) return valid;
  schedule_ = schedule;
  schedule_start_ns_ = cell_->clock_.now() + schedule.phase_ns;
  schedule_count_ = 0;
  next_trigger_ns_ = schedule_start_ns_;
  return {};
}

Result<std::size_t> EmulatedRobot::drainTriggerEvents(std::span<TriggerEvent> out) {
  cell_->catchUp();
  return triggers_->drain(out);
}

}  // namespace rlw

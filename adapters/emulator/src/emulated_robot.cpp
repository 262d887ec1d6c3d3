// emulated_robot.cpp — the emulated robot: the controller runtime over the emulated joint level,
// its calls after the cell's catch-up (rlw/emulator/emulated_robot.hpp).
#include "rlw/emulator/emulated_robot.hpp"

#include "in_process_trigger_line.hpp"
#include "rlw/emulator/emulated_cell.hpp"

namespace rlw {

ControllerConfig emulatedControllerConfig(const EmulatedCellConfig& config) {
  ControllerConfig c;
  c.adapter_name = "emulator";
  c.adapter_version = RLW_EMULATOR_VERSION;
  c.robot = config.robot;
  c.motion = config.motion;
  c.identified_model = config.identified_model;
  c.encoder_resolution_rad = config.encoder_resolution_rad;
  c.sample_capacity = config.sample_capacity;
  c.trigger_capacity = config.trigger_capacity;
  return c;
}

Result<std::unique_ptr<EmulatedRobot>> EmulatedRobot::create(EmulatedCell& cell, const EmulatedCellConfig& config) {
  std::unique_ptr<EmulatedRobot> robot(new EmulatedRobot(cell, config));
  Result<std::unique_ptr<ControllerRuntime>> runtime =
      ControllerRuntime::create(emulatedControllerConfig(config), robot->port_, *robot->trigger_line_);
  if (!runtime.ok()) return runtime.error();
  robot->runtime_ = std::move(*runtime);
  return robot;
}

EmulatedRobot::EmulatedRobot(EmulatedCell& cell, const EmulatedCellConfig& config)
    : cell_(&cell),
      port_(config),
      trigger_line_(std::make_unique<emulator_detail::InProcessTriggerLine>(config.motion.cycle_ns)) {}

EmulatedRobot::~EmulatedRobot() = default;

Setpoint EmulatedRobot::step(Nanoseconds t_end_ns) noexcept {
  trigger_line_->clear();
  return runtime_->cycle(t_end_ns);
}

void EmulatedRobot::setEmergencyStop(bool engaged) noexcept {
  port_.setEmergencyStop(engaged);
  runtime_->pollInputs();
}

std::span<const TriggerEvent> EmulatedRobot::cycleTriggers() const noexcept { return trigger_line_->cycleTriggers(); }

Result<RobotInfo> EmulatedRobot::info() {
  cell_->catchUp();
  return runtime_->info();
}

Result<RobotStatus> EmulatedRobot::status() {
  cell_->catchUp();
  return runtime_->status();
}

Result<JointVector> EmulatedRobot::here() {
  cell_->catchUp();
  return runtime_->here();
}

Result<Pose> EmulatedRobot::here(const Tool& tool, const Frame& frame) {
  cell_->catchUp();
  return runtime_->here(tool, frame);
}

Status EmulatedRobot::enablePower() {
  cell_->catchUp();
  return runtime_->enablePower();
}

Status EmulatedRobot::disablePower() {
  cell_->catchUp();
  return runtime_->disablePower();
}

Status EmulatedRobot::moveJ(const JointVector& target_rad, const JointMotion& motion) {
  cell_->catchUp();
  return runtime_->moveJ(target_rad, motion);
}

Status EmulatedRobot::moveJ(const Pose& T_F_T, const Tool& tool, const Frame& frame, const JointMotion& motion) {
  cell_->catchUp();
  return runtime_->moveJ(T_F_T, tool, frame, motion);
}

Status EmulatedRobot::moveL(const Pose& T_F_T, const Tool& tool, const Frame& frame, const MotionDescriptor& motion) {
  cell_->catchUp();
  return runtime_->moveL(T_F_T, tool, frame, motion);
}

Status EmulatedRobot::startTrajectory(const Tool& tool, const Frame& frame, std::span<const PathPoint> points) {
  cell_->catchUp();
  return runtime_->startTrajectory(tool, frame, points);
}

Status EmulatedRobot::appendTrajectory(std::span<const PathPoint> points) {
  cell_->catchUp();
  return runtime_->appendTrajectory(points);
}

Status EmulatedRobot::oscillate(const Tool& tool, const Frame& frame, const OscillationMove& move) {
  cell_->catchUp();
  return runtime_->oscillate(tool, frame, move);
}

Status EmulatedRobot::stop() {
  cell_->catchUp();
  return runtime_->stop();
}

Result<std::size_t> EmulatedRobot::drainJointSamples(std::span<JointSample> out) {
  cell_->catchUp();
  return runtime_->drainJointSamples(out);
}

Status EmulatedRobot::setTriggerSchedule(const TriggerSchedule& schedule) {
  cell_->catchUp();
  return runtime_->setTriggerSchedule(schedule);
}

Result<std::size_t> EmulatedRobot::drainTriggerEvents(std::span<TriggerEvent> out) {
  cell_->catchUp();
  return runtime_->drainTriggerEvents(out);
}

}  // namespace rlw

// motion_controller.cpp — the controller-side state machine over the trajectory generator and the
// point-to-point moves (rlw/motion/motion_controller.hpp).
#include "rlw/motion/motion_controller.hpp"

#include <optional>

#include "rlw/kinematics/configuration.hpp"
#include "rlw/kinematics/dgm.hpp"
#include "rlw/kinematics/igm.hpp"
#include "rlw/motion/joint_move.hpp"
#include "rlw/motion/trajectory_generator.hpp"

namespace rlw {

class MotionController::Impl {
 public:
  Impl(const RobotSpec& spec, const MotionControllerConfig& config, std::unique_ptr<TrajectoryGenerator> generator,
       const JointVector& q)
      : spec_(spec), config_(config), generator_(std::move(generator)), q_(q) {}

  Status refuseWhileMoving() const {
    if (state_ == State::kIdle) return {};
    return Error(ErrorKind::kRefused, "a motion is running; wait until it ends, or stop it");
  }

  Status startTrajectory(const Tool& tool, const Frame& frame, std::span<const PathPoint> points) {
    if (Status busy = refuseWhileMoving(); !busy) return busy;
    const Status started =
        generator_->start(tool, frame, configurationOf(spec_.geometry, q_), q_, points);
    if (!started) return started;
    beginMotion(State::kTrajectory);
    return {};
  }

  Status appendTrajectory(std::span<const PathPoint> points) {
    if (state_ != State::kTrajectory) {
      return Error(ErrorKind::kRefused, "no trajectory is running; start one with startTrajectory");
    }
    return generator_->append(points);
  }

  Status moveL(const Pose& T_F_T, const Tool& tool, const Frame& frame, const MotionDescriptor& motion) {
    const PathPoint target{T_F_T, motion, equipment_};
    return startTrajectory(tool, frame, std::span<const PathPoint>(&target, 1));
  }

  Status moveJ(const JointVector& target, const JointMotion& motion) {
    if (Status busy = refuseWhileMoving(); !busy) return busy;
    Result<JointMove> move = JointMove::plan(spec_, q_, target, motion, config_.cycle_ns);
    if (!move.ok()) return move.error();
    joint_move_ = std::move(*move);
    beginMotion(State::kJointMove);
    return {};
  }

  Status moveJ(const Pose& T_F_T, const Tool& tool, const Frame& frame, const JointMotion& motion) {
    if (Status busy = refuseWhileMoving(); !busy) return busy;
    const Result<JointVector> q =
        igm(spec_, frame.T_B_F * T_F_T * tool.T_N_T.inverse(), configurationOf(spec_.geometry, q_), q_);
    if (!q.ok()) return q.error();
    return moveJ(*q, motion);
  }

  Status oscillate(const Tool& tool, const Frame& frame, const OscillationMove& move) {
    if (Status busy = refuseWhileMoving(); !busy) return busy;
    Result<Oscillation> planned = Oscillation::plan(spec_, tool, frame, q_, move, config_.cycle_ns);
    if (!planned.ok()) return planned.error();
    oscillation_ = std::move(*planned);
    beginMotion(State::kOscillation);
    return {};
  }

  void stop(StopReason reason, bool emergency) noexcept {
    if (state_ == State::kIdle) return;
    stop_reason_ = reason;
    if (state_ == State::kTrajectory) generator_->stop(emergency);
    if (state_ == State::kJointMove) joint_move_->stop(emergency ? config_.emergency_deceleration_scale : 1.0);
    if (state_ == State::kOscillation) oscillation_->stop(emergency ? 0.1 / config_.emergency_deceleration_scale : 0.1);
  }

  Setpoint cycle() noexcept {
    Setpoint sp;
    switch (state_) {
      case State::kIdle:
        sp.q_rad = q_;
        sp.equipment = equipment_;
        return sp;
      case State::kJointMove: {
        JointVector qd;
        q_ = joint_move_->next(qd);
        sp.q_rad = q_;
        sp.qd_rad_s = qd;
        sp.T_F_T = dgm(spec_.geometry, q_);  // joint moves have no tool: the flange in the base frame
        sp.equipment = equipment_;
        sp.moving = !joint_move_->done();
        if (joint_move_->done()) endMotion(std::nullopt);
        return sp;
      }
      case State::kOscillation: {
        sp = oscillation_->next();
        q_ = sp.q_rad;
        sp.equipment = equipment_;
        if (oscillation_->done()) endMotion(std::nullopt);
        return sp;
      }
      case State::kTrajectory: {
        generator_->cycle(sp);
        q_ = sp.q_rad;
        equipment_ = sp.equipment;
        if (!generator_->active()) endMotion(generator_->error());
        return sp;
      }
    }
    return sp;
  }

  bool moving() const noexcept { return state_ != State::kIdle; }
  bool deceleratingToEnd() const noexcept { return state_ == State::kTrajectory && generator_->deceleratingToEnd(); }
  std::size_t bufferRoom() const noexcept {
    return state_ == State::kTrajectory ? generator_->room() : config_.trajectory_capacity - 1;
  }
  StopReason lastStop() const noexcept { return last_stop_; }
  const std::optional<Error>& lastError() const noexcept { return last_error_; }
  const JointVector& desiredJoints() const noexcept { return q_; }
  const RobotSpec& spec() const noexcept { return spec_; }

 private:
  enum class State { kIdle, kJointMove, kTrajectory, kOscillation };


  void beginMotion(State state) {
    state_ = state;
    stop_reason_ = StopReason::kNone;
    last_stop_ = StopReason::kNone;
    last_error_.reset();
  }

  void endMotion(const std::optional<Error>& error) noexcept {
    state_ = State::kIdle;
    joint_move_.reset();
    oscillation_.reset();
    last_error_ = error;
    if (stop_reason_ != StopReason::kNone) {
      last_stop_ = stop_reason_;
    } else {
      last_stop_ = error ? StopReason::kMotionError : StopReason::kCompleted;
    }
  }

  RobotSpec spec_;
  MotionControllerConfig config_;
  std::unique_ptr<TrajectoryGenerator> generator_;
  std::optional<JointMove> joint_move_;
  std::optional<Oscillation> oscillation_;
  State state_ = State::kIdle;
  JointVector q_;
  Equipment equipment_;
  StopReason stop_reason_ = StopReason::kNone;
  StopReason last_stop_ = StopReason::kNone;
  std::optional<Error> last_error_;
};

Result<std::unique_ptr<MotionController>> MotionController::create(const RobotSpec& spec,
                                                                  const MotionControllerConfig& config,
                                                                  const JointVector& q_initial) {
  if (const Status range = spec.limits.checkPosition(q_initial); !range) {
    return Error::format(ErrorKind::kJointLimit, "initial joints: {}", range.error().message());
  }
  TrajectoryGeneratorConfig generator_config;
  generator_config.cycle_ns = config.cycle_ns;
  generator_config.capacity = config.trajectory_capacity;
  generator_config.emergency_deceleration_scale = config.emergency_deceleration_scale;
  Result<std::unique_ptr<TrajectoryGenerator>> generator = TrajectoryGenerator::create(spec, generator_config);
  if (!generator.ok()) return generator.error();
  return std::unique_ptr<MotionController>(
      new MotionController(std::make_unique<Impl>(spec, config, std::move(*generator), q_initial)));
}

MotionController::MotionController(std::unique_ptr<Impl> impl) noexcept : impl_(std::move(impl)) {}
MotionController::~MotionController() = default;

Status MotionController::startTrajectory(const Tool& tool, const Frame& frame, std::span<const PathPoint> points) {
  return impl_->startTrajectory(tool, frame, points);
}
Status MotionController::appendTrajectory(std::span<const PathPoint> points) { return impl_->appendTrajectory(points); }
Status MotionController::moveL(const Pose& T_F_T, const Tool& tool, const Frame& frame, const MotionDescriptor& motion) {
  return impl_->moveL(T_F_T, tool, frame, motion);
}
Status MotionController::moveJ(const JointVector& target_rad, const JointMotion& motion) {
  return impl_->moveJ(target_rad, motion);
}
Status MotionController::moveJ(const Pose& T_F_T, const Tool& tool, const Frame& frame, const JointMotion& motion) {
  return impl_->moveJ(T_F_T, tool, frame, motion);
}
Status MotionController::oscillate(const Tool& tool, const Frame& frame, const OscillationMove& move) {
  return impl_->oscillate(tool, frame, move);
}
void MotionController::stop(StopReason reason, bool emergency) noexcept { impl_->stop(reason, emergency); }
Setpoint MotionController::cycle() noexcept { return impl_->cycle(); }
bool MotionController::moving() const noexcept { return impl_->moving(); }
bool MotionController::deceleratingToEnd() const noexcept { return impl_->deceleratingToEnd(); }
std::size_t MotionController::bufferRoom() const noexcept { return impl_->bufferRoom(); }
StopReason MotionController::lastStop() const noexcept { return impl_->lastStop(); }
const std::optional<Error>& MotionController::lastError() const noexcept { return impl_->lastError(); }
const JointVector& MotionController::desiredJoints() const noexcept { return impl_->desiredJoints(); }
const RobotSpec& MotionController::spec() const noexcept { return impl_->spec(); }

}  // namespace rlw

// robot_drive.cpp — driving a robot through the interfaces (rlw/experiments/robot_drive.hpp).
#include "rlw/experiments/robot_drive.hpp"

#include <algorithm>
#include <array>
#include <string>

#include <fmt/format.h>

#include "rlw/kinematics/igm.hpp"
#include "rlw/motion/joint_motion.hpp"

namespace rlw {

Result<std::size_t> drainJointStream(IRobot& robot, std::vector<JointSample>* into, JointSample* last) {
  std::array<JointSample, 64> batch;
  std::size_t total = 0;
  for (;;) {
    const Result<std::size_t> n = robot.drainJointSamples(batch);
    if (!n.ok()) return n.error();
    if (into != nullptr) into->insert(into->end(), batch.begin(), batch.begin() + static_cast<std::ptrdiff_t>(*n));
    if (last != nullptr && *n > 0) *last = batch[*n - 1];
    total += *n;
    if (*n < batch.size()) return total;
  }
}

Status completedAtRest(const RobotStatus& status, std::string_view what) {
  if (status.last_stop == StopReason::kCompleted && !status.last_error) return {};
  return Error::format(ErrorKind::kInternal, "{} ended with {}{}", what, toString(status.last_stop),
                       status.last_error ? ": " + status.last_error->describe() : std::string());
}

Result<RobotStatus> RobotDrive::tick(std::vector<JointSample>* into) {
  if (tick_ns_ <= 0) {
    return Error::format(ErrorKind::kInvalidArgument, "ticks of {} ns: the robot reports no positive cycle time",
                         tick_ns_);
  }
  next_tick_ns_ = std::max(next_tick_ns_, clock_->now()) + tick_ns_;
  if (const Status slept = clock_->sleepUntil(next_tick_ns_); !slept.ok()) return slept.error();
  if (const Result<std::size_t> drained = drainJointStream(*robot_, into); !drained.ok()) return drained.error();
  return robot_->status();
}

Result<RobotStatus> RobotDrive::untilRest(Nanoseconds limit_ns, std::vector<JointSample>* into) {
  const Nanoseconds deadline = clock_->now() + limit_ns;
  for (;;) {
    Result<RobotStatus> status = tick(into);
    if (!status.ok() || !status->moving) return status;
    if (clock_->now() >= deadline) {
      return Error::format(ErrorKind::kTimeout, "the robot is still moving {:.1f} s after the motion began",
                           nsToSeconds(limit_ns));
    }
  }
}

Status RobotDrive::moveToRest(const RobotSpec& spec, const Pose& T_B_N, Nanoseconds limit_ns, std::string_view what) {
  if (const Status powered = robot_->enablePower(); !powered.ok()) return powered;
  const Result<JointVector> here = robot_->here();
  if (!here.ok()) return here.error();
  // Configuration{}: lefty, above, positive — where the experiments and the suite's trajectories
  // are placed (docs/seam.md, standard seams).
  const Result<JointVector> q = igm(spec, T_B_N, Configuration{}, *here);
  if (!q.ok()) {
    return Error::format(q.error().kind(), "{} does not suit this robot: {}", what, q.error().message());
  }
  if (const Status moved = robot_->moveJ(*q, JointMotion{}); !moved.ok()) return moved;
  const Result<RobotStatus> rest = untilRest(limit_ns, nullptr);
  if (!rest.ok()) return rest.error();
  if (const Status completed = completedAtRest(*rest, fmt::format("the joint move to {}", what)); !completed.ok()) {
    return completed;
  }
  const Result<std::size_t> drained = drainJointStream(*robot_, nullptr);
  if (!drained.ok()) return drained.error();
  return {};
}

}  // namespace rlw

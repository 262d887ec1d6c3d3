// motion_session.cpp — driving a robot under test (motion_session.hpp).
#include "motion_session.hpp"

#include <algorithm>
#include <array>
#include <string>

#include <fmt/format.h>

#include "rlw/conformance/rest_figures.hpp"
#include "rlw/kinematics/igm.hpp"

namespace rlw::conformance {
namespace {

constexpr int kCyclesPerTick = 5;

// The configuration the suite's trajectories are placed for (docs/seam.md, standard seams).
constexpr Configuration kConfiguration{Shoulder::kLefty, Elbow::kAbove, Wrist::kPositive};

}  // namespace

MotionSession::MotionSession(const RobotUnderTest& robot, const RobotInfo& info) noexcept
    : robot_(robot.robot), clock_(robot.clock), info_(info), work_frame_(robot.work_frame), workspace_(robot.workspace) {}

Result<MotionSession> MotionSession::open(const RobotUnderTest& robot) {
  if (robot.robot == nullptr || robot.clock == nullptr) {
    return Error(ErrorKind::kInvalidArgument, "the robot factory gave no robot or no clock");
  }
  const Result<RobotInfo> info = robot.robot->info();
  if (!info.ok()) return info.error();
  if (info->cycle_time_ns <= 0) {
    return Error::format(ErrorKind::kInvalidArgument, "the robot reports a cycle time of {} ns",
                         info->cycle_time_ns);
  }
  return MotionSession(robot, *info);
}

TestTrajectory MotionSession::place(const TestTrajectory& trajectory) const {
  if (!work_frame_ || trajectory.in_work_frame) return trajectory;
  TestTrajectory placed = trajectory;
  // The trajectory's own frame F relative to the suite's frame H (the experiments' T_H_F), kept.
  const Pose T_H_F = conformanceFrame(info_.spec).T_B_F.inverse() * trajectory.frame.T_B_F;
  placed.frame = Frame{work_frame_->name, work_frame_->T_B_F * T_H_F};
  placed.in_work_frame = true;
  return placed;
}

Status MotionSession::withinWorkspace(const TestTrajectory& trajectory) const {
  if (!workspace_) return {};
  // F in the work frame (H until it is placed; the locations, not the blends between them, which
  // stay within a few millimetres of them).
  const Pose T_B_W = trajectory.in_work_frame ? work_frame_->T_B_F : conformanceFrame(info_.spec).T_B_F;
  const Pose T_H_F = T_B_W.inverse() * trajectory.frame.T_B_F;
  const auto outside = [&](const Pose& T_F_T, const std::string& which) -> Status {
    const Eigen::Vector3d p = T_H_F.transformPoint(T_F_T.position());
    if (workspace_->contains(p)) return {};
    return Error::format(ErrorKind::kUnsupported,
                         "the {} trajectory's {} lies at ({:.1f}, {:.1f}, {:.1f}) mm in the work frame, outside "
                         "the robot's workspace {}",
                         trajectory.name, which, p.x(), p.y(), p.z(), workspace_->describe());
  };
  if (const Status s = outside(trajectory.T_F_T_start, "start"); !s) return s;
  for (std::size_t i = 0; i < trajectory.points.size(); ++i) {
    if (const Status s = outside(trajectory.points[i].T_F_T, fmt::format("location {}", i + 1)); !s) return s;
  }
  return {};
}

Status MotionSession::drain(bool keep) {
  std::array<JointSample, 64> buffer;
  for (;;) {
    const Result<std::size_t> n = robot_->drainJointSamples(buffer);
    if (!n.ok()) return n.error();
    if (keep)
      record_.samples.insert(record_.samples.end(), buffer.begin(),
                             buffer.begin() + static_cast<std::ptrdiff_t>(*n));
    if (*n < buffer.size()) return {};
  }
}

Result<RobotStatus> MotionSession::tick() {
  next_tick_ns_ = std::max(next_tick_ns_, clock_->now()) + kCyclesPerTick * info_.cycle_time_ns;
  if (const Status slept = clock_->sleepUntil(next_tick_ns_); !slept.ok()) return slept.error();
  if (const Status drained = drain(true); !drained.ok()) return drained.error();
  return robot_->status();
}

Status MotionSession::restTicks(Nanoseconds limit_ns, RobotStatus& status) {
  const Nanoseconds deadline = clock_->now() + limit_ns;
  for (;;) {
    Result<RobotStatus> s = tick();
    if (!s.ok()) return s.error();
    status = *s;
    if (!status.moving) return {};
    if (clock_->now() >= deadline) {
      return Error::format(ErrorKind::kTimeout, "still moving {:.1f} s after the motion began",
                           nsToSeconds(limit_ns));
    }
  }
}

Result<RobotStatus> MotionSession::waitForRest(Nanoseconds limit_ns) {
  RobotStatus status;
  if (const Status rested = restTicks(limit_ns, status); !rested.ok()) return rested.error();
  const Nanoseconds settled = clock_->now() + kSettleNs;
  while (clock_->now() < settled) {
    Result<RobotStatus> s = tick();
    if (!s.ok()) return s.error();
    status = *s;
  }
  return status;
}

Status MotionSession::moveToStart(const TestTrajectory& unplaced) {
  if (const Status inside = withinWorkspace(unplaced); !inside.ok()) return inside;
  const TestTrajectory trajectory = place(unplaced);
  if (const Status powered = robot_->enablePower(); !powered.ok()) return powered;
  const Result<JointVector> here = robot_->here();
  if (!here.ok()) return here.error();
  const Pose T_B_N = trajectory.frame.T_B_F * trajectory.T_F_T_start * trajectory.tool.T_N_T.inverse();
  const Result<JointVector> q_start = igm(info_.spec, T_B_N, kConfiguration, *here);
  if (!q_start.ok()) {
    return Error::format(q_start.error().kind(),
                         "the start of the {} trajectory does not suit this robot: {}", trajectory.name,
                         q_start.error().message());
  }
  if (const Status moved = robot_->moveJ(*q_start, JointMotion{0.5, 0.5}); !moved.ok()) return moved;
  RobotStatus status;
  if (const Status rested = restTicks(30'000'000'000, status); !rested.ok()) return rested;
  if (status.last_stop != StopReason::kCompleted || status.last_error) {
    return Error::format(ErrorKind::kInternal,
                         "the joint move to the start of the {} trajectory ended with {}{}", trajectory.name,
                         toString(status.last_stop),
                         status.last_error ? ": " + status.last_error->describe() : std::string());
  }
  return drain(false);
}

Status MotionSession::beginRecord(const TestTrajectory& unplaced) {
  const TestTrajectory trajectory = place(unplaced);
  if (const Status drained = drain(false); !drained.ok()) return drained;
  record_ = MotionRecord{};
  record_.motion = trajectory.name;
  record_.spec = info_.spec;
  record_.cycle_ns = info_.cycle_time_ns;
  record_.encoder_resolution_rad = info_.encoder_resolution_rad;
  record_.tool = trajectory.tool;
  record_.frame = trajectory.frame;
  record_.T_F_T_start = trajectory.T_F_T_start;
  record_.t_start_ns = clock_->now();
  next_tick_ns_ = record_.t_start_ns;
  return {};
}

Status MotionSession::start(const TestTrajectory& trajectory, std::size_t count) {
  if (const Status begun = beginRecord(trajectory); !begun.ok()) return begun;
  const std::span<const PathPoint> points(trajectory.points.data(),
                                          std::min(count, trajectory.points.size()));
  if (const Status started = robot_->startTrajectory(trajectory.tool, place(trajectory).frame, points);
      !started.ok()) {
    return started;
  }
  record_.points.assign(points.begin(), points.end());
  return {};
}

Status MotionSession::append(std::span<const PathPoint> points) {
  if (const Status appended = robot_->appendTrajectory(points); !appended.ok()) return appended;
  record_.points.insert(record_.points.end(), points.begin(), points.end());
  return {};
}

}  // namespace rlw::conformance

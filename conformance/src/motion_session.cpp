// motion_session.cpp — driving a robot under test (motion_session.hpp).
#include "motion_session.hpp"

#include <algorithm>
#include <string>

#include <fmt/format.h>

#include "rlw/conformance/rest_figures.hpp"

namespace rlw::conformance {
namespace {

constexpr int kCyclesPerTick = 5;

}  // namespace

MotionSession::MotionSession(const RobotUnderTest& robot, const RobotInfo& info) noexcept
    : drive_(*robot.robot, *robot.clock, info.cycle_time_ns, kCyclesPerTick),
      info_(info),
      work_frame_(robot.work_frame),
      workspace_(robot.workspace) {}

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

Result<RobotStatus> MotionSession::tick() { return drive_.tick(&record_.samples); }

Result<RobotStatus> MotionSession::waitForRest(Nanoseconds limit_ns) {
  Result<RobotStatus> status = drive_.untilRest(limit_ns, &record_.samples);
  if (!status.ok()) return status;
  const Nanoseconds settled = drive_.clock().now() + kSettleNs;
  while (drive_.clock().now() < settled) {
    status = tick();
    if (!status.ok()) return status;
  }
  return status;
}

Status MotionSession::moveToStart(const TestTrajectory& unplaced) {
  if (const Status inside = withinWorkspace(unplaced); !inside.ok()) return inside;
  const TestTrajectory trajectory = place(unplaced);
  const Pose T_B_N = trajectory.frame.T_B_F * trajectory.T_F_T_start * trajectory.tool.T_N_T.inverse();
  return drive_.moveToRest(info_.spec, T_B_N, 30'000'000'000,
                           fmt::format("the start of the {} trajectory", trajectory.name));
}

Status MotionSession::beginRecord(const TestTrajectory& unplaced) {
  const TestTrajectory trajectory = place(unplaced);
  if (const Result<std::size_t> drained = drainJointStream(drive_.robot(), nullptr); !drained.ok()) {
    return drained.error();
  }
  record_ = MotionRecord{};
  record_.motion = trajectory.name;
  record_.spec = info_.spec;
  record_.cycle_ns = info_.cycle_time_ns;
  record_.encoder_resolution_rad = info_.encoder_resolution_rad;
  record_.tool = trajectory.tool;
  record_.frame = trajectory.frame;
  record_.T_F_T_start = trajectory.T_F_T_start;
  drive_.restartTicks();
  record_.t_start_ns = drive_.clock().now();
  return {};
}

Status MotionSession::start(const TestTrajectory& trajectory, std::size_t count) {
  if (const Status begun = beginRecord(trajectory); !begun.ok()) return begun;
  const std::span<const PathPoint> points(trajectory.points.data(),
                                          std::min(count, trajectory.points.size()));
  if (const Status started = drive_.robot().startTrajectory(trajectory.tool, place(trajectory).frame, points);
      !started.ok()) {
    return started;
  }
  record_.points.assign(points.begin(), points.end());
  return {};
}

Status MotionSession::append(std::span<const PathPoint> points) {
  if (const Status appended = drive_.robot().appendTrajectory(points); !appended.ok()) return appended;
  record_.points.insert(record_.points.end(), points.begin(), points.end());
  return {};
}

}  // namespace rlw::conformance

// remote_robot.cpp — IRobot over the RLW wire protocol (rlw/remote/remote_robot.hpp).
#include "rlw/remote/remote_robot.hpp"

#include <algorithm>
#include <limits>

#include "remote_call.hpp"

namespace rlw::remote {

using namespace detail;

RemoteRobot::RemoteRobot(std::shared_ptr<Connection> connection) noexcept : connection_(std::move(connection)) {}

Result<std::unique_ptr<RemoteRobot>> RemoteRobot::connect(std::string_view address, const ConnectOptions& options) {
  ConnectOptions first = options;
  first.role = Role::kObserver;  // the service is checked before ownership is asked for
  Result<std::shared_ptr<Connection>> connection = Connection::open(address, first);
  if (!connection.ok()) return connection.error();
  if (!(*connection)->session().services.robot) {
    return Error::format(ErrorKind::kUnsupported, "{} offers no robot; it offers: {}", (*connection)->describe(),
                         (*connection)->session().services.describe());
  }
  if (options.role == Role::kOwner) {
    if (const Status owned = (*connection)->acquireOwnership(); !owned.ok()) return owned.error();
  }
  return std::make_unique<RemoteRobot>(std::move(*connection));
}

Result<RobotInfo> RemoteRobot::info() {
  wire::Request rq;
  rq.mutable_robot_info();
  const Result<wire::Reply> reply = call(*connection_, rq);
  if (!reply.ok()) return reply.error();
  RobotInfo info;
  if (const Status s = fromReply(*connection_, read(reply->robot_info().info(), info, "info")); !s.ok()) {
    return s.error();
  }
  return info;
}

Result<RobotStatus> RemoteRobot::status() {
  wire::Request rq;
  rq.mutable_robot_status();
  const Result<wire::Reply> reply = call(*connection_, rq);
  if (!reply.ok()) return reply.error();
  RobotStatus status;
  if (const Status s = fromReply(*connection_, read(reply->robot_status().status(), status, "status")); !s.ok()) {
    return s.error();
  }
  return status;
}

Result<JointVector> RemoteRobot::here() {
  wire::Request rq;
  rq.mutable_robot_here_joints();
  const Result<wire::Reply> reply = call(*connection_, rq);
  if (!reply.ok()) return reply.error();
  JointVector q;
  if (const Status s = fromReply(*connection_, read(reply->robot_here_joints().q_rad(), q, "q_rad")); !s.ok()) {
    return s.error();
  }
  return q;
}

Result<Pose> RemoteRobot::here(const Tool& tool, const Frame& frame) {
  wire::Request rq;
  write(tool, *rq.mutable_robot_here_tool()->mutable_tool());
  write(frame, *rq.mutable_robot_here_tool()->mutable_frame());
  const Result<wire::Reply> reply = call(*connection_, rq);
  if (!reply.ok()) return reply.error();
  Pose pose;
  if (const Status s = fromReply(*connection_, read(reply->robot_here_tool().t_f_t(), pose, "T_F_T")); !s.ok()) {
    return s.error();
  }
  return pose;
}

Status RemoteRobot::enablePower() {
  wire::Request rq;
  rq.mutable_robot_enable_power();
  return callStatus(*connection_, rq);
}

Status RemoteRobot::disablePower() {
  wire::Request rq;
  rq.mutable_robot_disable_power();
  return callStatus(*connection_, rq);
}

Status RemoteRobot::moveJ(const JointVector& target_rad, const JointMotion& motion) {
  wire::Request rq;
  write(target_rad, *rq.mutable_robot_move_joints()->mutable_target_rad());
  write(motion, *rq.mutable_robot_move_joints()->mutable_motion());
  return callStatus(*connection_, rq);
}

Status RemoteRobot::moveJ(const Pose& T_F_T, const Tool& tool, const Frame& frame, const JointMotion& motion) {
  wire::Request rq;
  wire::RobotMoveToolJointsRequest& m = *rq.mutable_robot_move_tool_joints();
  write(T_F_T, *m.mutable_t_f_t());
  write(tool, *m.mutable_tool());
  write(frame, *m.mutable_frame());
  write(motion, *m.mutable_motion());
  return callStatus(*connection_, rq);
}

Status RemoteRobot::moveL(const Pose& T_F_T, const Tool& tool, const Frame& frame, const MotionDescriptor& motion) {
  wire::Request rq;
  wire::RobotMoveLinearRequest& m = *rq.mutable_robot_move_linear();
  write(T_F_T, *m.mutable_t_f_t());
  write(tool, *m.mutable_tool());
  write(frame, *m.mutable_frame());
  write(motion, *m.mutable_motion());
  return callStatus(*connection_, rq);
}

Status RemoteRobot::startTrajectory(const Tool& tool, const Frame& frame, std::span<const PathPoint> points) {
  wire::Request rq;
  wire::RobotStartTrajectoryRequest& m = *rq.mutable_robot_start_trajectory();
  write(tool, *m.mutable_tool());
  write(frame, *m.mutable_frame());
  m.mutable_points()->Reserve(static_cast<int>(points.size()));
  for (const PathPoint& p : points) write(p, *m.add_points());
  return callStatus(*connection_, rq);
}

Status RemoteRobot::appendTrajectory(std::span<const PathPoint> points) {
  wire::Request rq;
  wire::RobotAppendTrajectoryRequest& m = *rq.mutable_robot_append_trajectory();
  m.mutable_points()->Reserve(static_cast<int>(points.size()));
  for (const PathPoint& p : points) write(p, *m.add_points());
  return callStatus(*connection_, rq);
}

Status RemoteRobot::oscillate(const Tool& tool, const Frame& frame, const OscillationMove& move) {
  wire::Request rq;
  wire::RobotOscillateRequest& m = *rq.mutable_robot_oscillate();
  write(tool, *m.mutable_tool());
  write(frame, *m.mutable_frame());
  write(move, *m.mutable_move());
  return callStatus(*connection_, rq);
}

Status RemoteRobot::stop() {
  wire::Request rq;
  rq.mutable_robot_stop();
  return callStatus(*connection_, rq);
}

Result<std::size_t> RemoteRobot::drainJointSamples(std::span<JointSample> out) {
  if (out.empty()) return std::size_t{0};
  wire::Request rq;
  rq.mutable_robot_drain_joint_samples()->set_max_samples(
      static_cast<std::uint32_t>(std::min<std::size_t>(out.size(), std::numeric_limits<std::uint32_t>::max())));
  const Result<wire::Reply> reply = call(*connection_, rq);
  if (!reply.ok()) return reply.error();
  const auto& samples = reply->robot_drain_joint_samples().samples();
  if (static_cast<std::size_t>(samples.size()) > out.size()) {
    return fromServer(*connection_, Error::format(ErrorKind::kInvalidArgument, "{} joint samples where {} were asked for",
                                                  samples.size(), out.size()));
  }
  for (int i = 0; i < samples.size(); ++i) {
    if (const Status s = fromReply(*connection_, read(samples.Get(i), out[static_cast<std::size_t>(i)], "samples"));
        !s.ok()) {
      return s.error();
    }
  }
  return static_cast<std::size_t>(samples.size());
}

Status RemoteRobot::setTriggerSchedule(const TriggerSchedule& schedule) {
  wire::Request rq;
  write(schedule, *rq.mutable_robot_set_trigger_schedule()->mutable_schedule());
  return callStatus(*connection_, rq);
}

Result<std::size_t> RemoteRobot::drainTriggerEvents(std::span<TriggerEvent> out) {
  if (out.empty()) return std::size_t{0};
  wire::Request rq;
  rq.mutable_robot_drain_trigger_events()->set_max_events(
      static_cast<std::uint32_t>(std::min<std::size_t>(out.size(), std::numeric_limits<std::uint32_t>::max())));
  const Result<wire::Reply> reply = call(*connection_, rq);
  if (!reply.ok()) return reply.error();
  const auto& events = reply->robot_drain_trigger_events().events();
  if (static_cast<std::size_t>(events.size()) > out.size()) {
    return fromServer(*connection_, Error::format(ErrorKind::kInvalidArgument, "{} trigger events where {} were asked for",
                                                  events.size(), out.size()));
  }
  for (int i = 0; i < events.size(); ++i) read(events.Get(i), out[static_cast<std::size_t>(i)]);
  return static_cast<std::size_t>(events.size());
}

}  // namespace rlw::remote

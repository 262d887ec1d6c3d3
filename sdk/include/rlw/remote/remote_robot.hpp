// rlw/remote/remote_robot.hpp — RemoteRobot: an IRobot served by a server of the RLW wire
// protocol, tcp://HOST:PORT (thesis 2.4.3: RobotSocket, port 4000 on the robot controller). The
// host side of any robot adapter: nothing vendor-specific is in it (docs/protocol.md).
//
// Every call is one request and its reply; the errors are the server's implementation's, kind and
// message unchanged, and besides: kDisconnected (the connection is gone), kTimeout (no reply in
// time; the connection is then closed), kRefused for power, motion and trigger calls on a
// connection that does not own the robot (the message names the owner), kUnsupported when the
// server offers no robot. The streams are this connection's own copies: draining them takes
// nothing from other connections, and samples this connection does not drain are dropped and
// counted in its RobotStatus::samples_dropped.
#pragma once

#include <memory>
#include <string_view>

#include "rlw/interfaces/i_robot.hpp"
#include "rlw/remote/connection.hpp"

namespace rlw::remote {

class RemoteRobot final : public IRobot {
 public:
  /// The robot of an open connection (which may also carry a RemoteLaser and a RemoteClock).
  explicit RemoteRobot(std::shared_ptr<Connection> connection) noexcept;
  /// Connects (Connection::open) and checks that the server offers a robot (kUnsupported
  /// otherwise).
  static Result<std::unique_ptr<RemoteRobot>> connect(std::string_view address, const ConnectOptions& options = {});

  const std::shared_ptr<Connection>& connection() const noexcept { return connection_; }

  Result<RobotInfo> info() override;
  Result<RobotStatus> status() override;
  Result<JointVector> here() override;
  Result<Pose> here(const Tool& tool, const Frame& frame) override;
  Status enablePower() override;
  Status disablePower() override;
  Status moveJ(const JointVector& target_rad, const JointMotion& motion) override;
  Status moveJ(const Pose& T_F_T, const Tool& tool, const Frame& frame, const JointMotion& motion) override;
  Status moveL(const Pose& T_F_T, const Tool& tool, const Frame& frame, const MotionDescriptor& motion) override;
  Status startTrajectory(const Tool& tool, const Frame& frame, std::span<const PathPoint> points) override;
  Status appendTrajectory(std::span<const PathPoint> points) override;
  Status oscillate(const Tool& tool, const Frame& frame, const OscillationMove& move) override;
  Status stop() override;
  Result<std::size_t> drainJointSamples(std::span<JointSample> out) override;
  Status setTriggerSchedule(const TriggerSchedule& schedule) override;
  Result<std::size_t> drainTriggerEvents(std::span<TriggerEvent> out) override;

 private:
  std::shared_ptr<Connection> connection_;
};

}  // namespace rlw::remote

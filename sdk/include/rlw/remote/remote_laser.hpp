// rlw/remote/remote_laser.hpp — RemoteLaser: an ILaser served by a server of the RLW wire
// protocol, on the robot controller's connection (thesis 2.2.5, 2.3: the laser is switched with
// the robot's motion, so only the robot's owner may switch it: kRefused naming the owner
// otherwise). When the owner's connection is lost the server switches the light off at once.
#pragma once

#include <memory>

#include "rlw/interfaces/i_laser.hpp"
#include "rlw/remote/connection.hpp"

namespace rlw::remote {

class RemoteLaser final : public ILaser {
 public:
  /// The laser of an open connection (normally the RemoteRobot's: RemoteRobot::connection()).
  explicit RemoteLaser(std::shared_ptr<Connection> connection) noexcept;

  Result<LaserStatus> status() override;
  Status selectStation(int station) override;
  Status setPilot(bool on) override;
  Status setPower(double watts) override;
  Status fire(bool on) override;

 private:
  std::shared_ptr<Connection> connection_;
};

}  // namespace rlw::remote

// rlw/remote/remote_sensor.hpp — RemoteSensor: an ISensor served by a server of the RLW wire
// protocol, tcp://HOST:PORT (thesis 2.4.5: SensorSocket, port 2000 on the sensor PC). Errors as
// RemoteRobot's: the implementation's, plus kDisconnected, kTimeout, kRefused for start and stop
// on a connection that does not own the sensor, kUnsupported when the server offers no sensor.
// The result stream is this connection's own copy (docs/protocol.md).
#pragma once

#include <memory>
#include <string_view>

#include "rlw/interfaces/i_sensor.hpp"
#include "rlw/remote/connection.hpp"

namespace rlw::remote {

class RemoteSensor final : public ISensor {
 public:
  explicit RemoteSensor(std::shared_ptr<Connection> connection) noexcept;
  /// Connects and checks that the server offers a sensor.
  static Result<std::unique_ptr<RemoteSensor>> connect(std::string_view address, const ConnectOptions& options = {});

  const std::shared_ptr<Connection>& connection() const noexcept { return connection_; }

  Result<SensorInfo> info() override;
  Status start(SensorMode mode) override;
  Status stop() override;
  Result<std::size_t> drainResults(std::span<SensorResult> out) override;

 private:
  std::shared_ptr<Connection> connection_;
};

}  // namespace rlw::remote

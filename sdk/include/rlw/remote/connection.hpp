// rlw/remote/connection.hpp — Connection: one session with a server of the RLW wire protocol,
// over TCP (or TLS): the handshake, ownership, heartbeats, and the synchronous request/reply calls
// the Remote* interfaces make (docs/protocol.md). One connection may carry several of them: a
// RemoteRobot, its RemoteLaser and RemoteClock share the robot controller's connection, so that
// the owner of the robot is also the one who fires the laser and drives the clock.
//
// Calls are serialised by a mutex; any thread may make them. Every write and read has a timeout
// (ConnectOptions::call_timeout); a call that times out, or a server that breaks the protocol,
// closes the connection, and every later call fails with kDisconnected. No call throws.
#pragma once

#include <memory>
#include <string>
#include <string_view>

#include "rlw/core/result.hpp"
#include "rlw/remote/address.hpp"
#include "rlw/remote/connect_options.hpp"
#include "rlw/remote/session_info.hpp"

namespace rlw::remote {

class Connection {
 public:
  /// Connects to "tcp://HOST:PORT" (or "tls://…"), says Hello and, for Role::kOwner, asks for
  /// ownership. kInvalidArgument for a bad address; kDisconnected when nothing answers or the
  /// server closes; kTimeout; kUnsupported for a server of another major version (the message
  /// names both); kRefused for a wrong or missing token, or when another connection owns the
  /// device (the message names it).
  static Result<std::shared_ptr<Connection>> open(std::string_view address, const ConnectOptions& options = {});

  ~Connection();
  Connection(const Connection&) = delete;
  Connection& operator=(const Connection&) = delete;

  const SessionInfo& session() const noexcept;
  const Address& address() const noexcept;
  /// "tcp://127.0.0.1:4000 (emulator, connection 3)", for messages.
  std::string describe() const;

  /// Becomes the owner of the port's device; kRefused naming the owner when another connection
  /// is. Owning it already is not an error.
  Status acquireOwnership();
  /// Gives ownership up (the robot runs to the end of its buffer, the laser goes off).
  Status releaseOwnership();
  /// Whether this connection owns the port's device, as far as it knows.
  bool ownsDevice() const noexcept;
  /// Tells the server this client is alive (any call does): an owner that is idle for longer
  /// than SessionInfo::heartbeat_timeout must call it. Returns the controller time.
  Result<std::int64_t> heartbeat();
  /// Says goodbye and closes (also done by the destructor). Later calls fail with kDisconnected.
  void close();
  /// False once closed, by either side.
  bool isOpen() const noexcept;

  struct Impl;
  /// The implementation, for the Remote* interfaces (sdk/src/remote/).
  Impl& impl() noexcept { return *impl_; }

 private:
  explicit Connection(std::unique_ptr<Impl> impl) noexcept;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rlw::remote

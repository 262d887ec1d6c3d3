// connection_impl.hpp — Connection::Impl: the client's side of one session of the RLW wire
// protocol (rlw/remote/connection.hpp): the socket (TCP or TLS) on an io_context of its own that
// runs only inside a call, with a deadline on every write and read; the request numbers; the
// replies checked against their requests. For the Remote* interfaces of sdk/src/remote/.
#pragma once

#include <atomic>
#include <chrono>
#include <memory>
#include <mutex>
#include <string>

#include "rlw/core/result.hpp"
#include "rlw/protocol/v1/session.pb.h"
#include "rlw/remote/connection.hpp"

namespace rlw::remote {

namespace wire = ::rlw::protocol::v1;

class ClientTransport;

struct Connection::Impl {
  Impl(Address address, ConnectOptions options);
  ~Impl();

  /// Connects, says Hello, checks the version; the session's info.
  Status handshake();
  /// One call: numbers the request, writes it, waits for its reply at most call_timeout + `extra`.
  /// The reply's error, or kDisconnected, kTimeout, or kInternal for a reply that breaks the
  /// protocol (the connection is then closed). The reply's result is the request's call.
  Result<wire::Reply> call(wire::Request& request, std::chrono::nanoseconds extra = std::chrono::nanoseconds(0));
  void close(bool say_goodbye);
  bool isOpen();

  Address address;
  ConnectOptions options;
  SessionInfo session;
  std::atomic<bool> owner{false};

 private:
  Result<wire::Reply> callLocked(wire::Request& request, std::chrono::nanoseconds extra);
  void closeLocked(std::string reason);

  std::mutex mutex_;
  std::unique_ptr<ClientTransport> transport_;
  std::uint64_t next_id_ = 1;
  bool open_ = false;
  std::string closed_because_ = "it was never opened";
};

/// An error in the reply a server sent (a value the client could not read): kInternal.
Error fromServer(const Connection& connection, const Error& error);

}  // namespace rlw::remote

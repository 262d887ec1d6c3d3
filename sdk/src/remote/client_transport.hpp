// client_transport.hpp — ClientTransport: the bytes of a client's connection to a server of the
// RLW wire protocol, over TCP or TLS (asio), synchronous with deadlines: every operation runs the
// transport's own io_context until it completes or its deadline passes (then it is cancelled and
// kTimeout returned). asio stays in client_transport.cpp.
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <span>
#include <string>

#include "rlw/core/result.hpp"
#include "rlw/remote/address.hpp"
#include "rlw/remote/connect_options.hpp"

namespace rlw::remote {

class ClientTransport {
 public:
  using Deadline = std::chrono::steady_clock::time_point;

  /// Resolves, connects (and for tls:// makes the TLS handshake, checking the server's
  /// certificate as the options say). kDisconnected when nothing answers, kTimeout.
  static Result<std::unique_ptr<ClientTransport>> connect(const Address& address, const ConnectOptions& options);
  ~ClientTransport();

  /// Writes all of `bytes`. kDisconnected, kTimeout.
  Status write(const std::string& bytes, Deadline deadline);
  /// Reads what has arrived (at least one byte) into `buffer`; returns how many. kDisconnected
  /// when the server closed (the message says so), kTimeout.
  Result<std::size_t> readSome(std::span<std::uint8_t> buffer, Deadline deadline);
  void close() noexcept;

  struct Impl;

 private:
  explicit ClientTransport(std::unique_ptr<Impl> impl) noexcept;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rlw::remote

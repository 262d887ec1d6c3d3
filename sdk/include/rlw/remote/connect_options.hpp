// rlw/remote/connect_options.hpp — ConnectOptions: how a client connects to a server of the RLW
// wire protocol: its name, the token, the role it asks for, the timeouts of every read and
// write, the largest frame, TLS (docs/protocol.md, "Session", "Security").
#pragma once

#include <chrono>
#include <cstddef>
#include <string>

#include "rlw/remote/protocol_version.hpp"

namespace rlw::remote {

enum class Role {
  /// Asks for ownership after the handshake: connecting fails with kRefused, naming the owner,
  /// when another connection has it.
  kOwner,
  /// Status and streams only; Connection::acquireOwnership() may ask later.
  kObserver,
};

struct ConnectOptions {
  std::string client_name = "rlw";
  Role role = Role::kOwner;
  /// The shared secret of the server's token file; needed by a server that listens beyond
  /// loopback. Sent in the handshake (use TLS where the network is not trusted).
  std::string token;
  /// Connecting, and the TLS handshake.
  std::chrono::milliseconds connect_timeout{5000};
  /// Every write of a request and every read of its reply. A sleepUntil waits this long past the
  /// time it sleeps for. A call that times out fails with kTimeout and closes the connection.
  std::chrono::milliseconds call_timeout{5000};
  std::size_t max_frame_bytes = kDefaultMaxFrameBytes;
  /// For "tls://" addresses: the certificate (PEM) the server's must be, or be signed by; empty:
  /// the system's certificate authorities.
  std::string tls_ca_file;
  /// For "tls://" addresses: check the server's certificate (and its name against the host).
  bool tls_verify = true;
};

}  // namespace rlw::remote

// rlw/remote/session_info.hpp — SessionInfo: what a server said about itself in the handshake
// (docs/protocol.md, "Session").
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <string>

#include "rlw/remote/protocol_version.hpp"
#include "rlw/remote/services.hpp"

namespace rlw::remote {

struct SessionInfo {
  ProtocolVersion server_version;
  std::string server_name;      ///< the cell: "emulator", a vendor runtime
  std::uint64_t connection_id = 0;
  TimeMode time_mode = TimeMode::kRealtime;
  Services services;
  /// A connection silent for longer is closed by the server (and an owner loses its robot).
  std::chrono::milliseconds heartbeat_timeout{0};
  std::size_t max_frame_bytes = 0;
  /// Who owned the port's device when this connection was made; empty when nobody did.
  std::string owner_at_connect;
};

}  // namespace rlw::remote

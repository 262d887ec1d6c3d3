// rlw/remote/address.hpp — Address: where a server of the RLW wire protocol listens,
// "tcp://HOST:PORT" (or "tls://HOST:PORT" for TLS), the host side of thesis 2.4's RobotSocket
// (port 4000) and SensorSocket (port 2000). docs/protocol.md.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "rlw/core/result.hpp"

namespace rlw::remote {

struct Address {
  enum class Scheme { kTcp, kTls };

  Scheme scheme = Scheme::kTcp;
  std::string host;         ///< a name or an IPv4/IPv6 address ("[::1]" is written without brackets here)
  std::uint16_t port = 0;

  /// "tcp://127.0.0.1:4000", "tls://cell-7:4000", "tcp://[::1]:2000". kInvalidArgument naming what
  /// is wrong: another scheme, no host, a port outside 1 … 65535.
  static Result<Address> parse(std::string_view text);
  /// True for text that names a server ("tcp://…" or "tls://…"), as opposed to an adapter name.
  static bool looksLikeAddress(std::string_view text) noexcept;
  /// Back to "tcp://HOST:PORT".
  std::string toString() const;
};

/// The robot controller's port of thesis 2.4 (RobotSocket) and the sensor's (SensorSocket).
inline constexpr std::uint16_t kDefaultRobotPort = 4000;
inline constexpr std::uint16_t kDefaultSensorPort = 2000;

}  // namespace rlw::remote

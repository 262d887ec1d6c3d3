// rlw/remote/server_options.hpp — ServerOptions and ListenerOptions: how a server of the RLW wire
// protocol keeps time, which timeouts and limits it applies, its token and TLS, and which ports it
// opens with which services (docs/protocol.md, "Session", "Faults", "Security").
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>

#include "rlw/remote/address.hpp"
#include "rlw/remote/protocol_version.hpp"
#include "rlw/remote/services.hpp"

namespace rlw::remote {

struct ServerOptions {
  TimeMode time_mode = TimeMode::kRealtime;
  /// A connection that sends nothing for longer is closed; when it owned the robot, the robot
  /// runs to the end of its buffer and stops there, and the laser goes off at once.
  std::chrono::milliseconds heartbeat_timeout{5000};
  /// A frame that has begun must be complete within this time (a truncated frame otherwise).
  std::chrono::milliseconds read_timeout{5000};
  /// A reply must be taken by the client within this time, or the connection is closed.
  std::chrono::milliseconds write_timeout{5000};
  std::size_t max_frame_bytes = kDefaultMaxFrameBytes;
  /// Connections beyond this many are refused (PROTOCOL_ERROR_SERVER_FULL).
  std::size_t max_connections = 256;
  /// The shared secret a client must send in its Hello; empty: none. A port beyond loopback
  /// needs one (see readTokenFile, rlw/remote/token.hpp).
  std::string token;
  /// TLS on every port: the server's certificate chain and private key (PEM). Both or neither.
  std::string tls_certificate_file;
  std::string tls_private_key_file;
  /// How far back the server keeps each stream for its connections: a connection that drains
  /// less often loses the oldest, counted (joint samples: 60 s at 4 ms; triggers and results:
  /// 60 s at 200 Hz).
  std::size_t joint_sample_history = 15000;
  std::size_t trigger_history = 12000;
  std::size_t result_history = 12000;
  /// Realtime: how often the server drains the streams and answers the sleeps that are due.
  std::chrono::microseconds realtime_tick{1000};
  /// Lockstep: the simulated time a sleep advances in one turn of the I/O loop (other
  /// connections are served between turns).
  std::chrono::milliseconds lockstep_slice{100};
  /// When stopping, or when the owner is lost in lockstep: how long (controller time) the robot
  /// may take to come to rest.
  std::chrono::milliseconds rest_limit{120000};
  /// Writes every connection's received bytes to DIR/connection-N.bin (a seed corpus for the
  /// fuzzer); empty: off.
  std::string record_directory;
  /// Sends every trigger event of the robot as a UDP datagram (trigger.proto, thesis 6.5.1) to
  /// "HOST:PORT"; empty: off.
  std::string trigger_destination;
  /// Stops on SIGINT and SIGTERM (bringing the robot to rest first), as `rlw serve` does.
  bool stop_on_signals = false;
  /// One line per connection, handshake and fault; nullptr: silent.
  std::function<void(std::string_view line)> log;
};

struct ListenerOptions {
  /// The address to listen on: "127.0.0.1" (the default), "::1", "0.0.0.0", a host's address.
  /// Anything but loopback needs ServerOptions::token.
  std::string host = "127.0.0.1";
  /// 0: any free port (Server::listen returns the one chosen).
  std::uint16_t port = kDefaultRobotPort;
  Services services = Services::robotPort();
};

}  // namespace rlw::remote

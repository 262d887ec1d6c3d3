// rlw/remote/server.hpp — Server: serves any in-process implementation of the interfaces (a
// ServedCell) over the RLW wire protocol, on one or more ports, from one asio io_context on one
// thread: no thread per connection (docs/protocol.md).
//
// What a client sends never crashes the server: a malformed, truncated, oversized or out-of-order
// frame, an unknown message or a request before the handshake is answered with a protocol error
// and closes that connection only. A client that does not read never stalls the others nor the
// cell: its copy of each stream drops its oldest entries, counted. One connection per port owns
// the device (the first to ask); when it is lost the robot runs to the end of its buffer and stops
// smoothly there, and the laser goes off at once.
#pragma once

#include <cstdint>
#include <memory>

#include "rlw/core/result.hpp"
#include "rlw/core/units.hpp"
#include "rlw/remote/served_cell.hpp"
#include "rlw/remote/server_options.hpp"

namespace rlw::remote {

/// What a server has done so far.
struct ServerStats {
  std::uint64_t connections_accepted = 0;
  std::uint64_t connections_open = 0;
  std::uint64_t requests = 0;
  std::uint64_t protocol_errors = 0;
  /// Stream entries (joint samples, trigger events, sensor results) that connections lost because
  /// they did not drain them.
  std::uint64_t stream_entries_dropped = 0;
  /// The most bytes one connection has had waiting to be written (its replies not yet taken), and
  /// received but not yet decoded: the server's queues, bounded by design (one reply at a time,
  /// at most a frame and a read buffered).
  std::uint64_t output_bytes_peak = 0;
  std::uint64_t input_bytes_peak = 0;
  /// CPU time the server's I/O thread has used, ns (the cell's simulation included).
  Nanoseconds cpu_time_ns = 0;
};

class Server {
 public:
  /// A server of `cell`, which must outlive it. kInvalidArgument for inconsistent options (TLS
  /// with a certificate but no key, a zero limit); kIo for a certificate or key that cannot be
  /// read.
  static Result<std::unique_ptr<Server>> create(ServedCell& cell, const ServerOptions& options);
  ~Server();
  Server(const Server&) = delete;
  Server& operator=(const Server&) = delete;

  /// Opens a port with its services and returns its number (the one chosen for port 0).
  /// kInvalidArgument for a host beyond loopback without a token; kIo when it cannot listen.
  /// Call before run() or start().
  Result<std::uint16_t> listen(const ListenerOptions& listener);

  /// Serves on the calling thread until stop() (or a signal with stop_on_signals).
  void run();
  /// Serves on a thread of its own; stop() or the destructor ends it.
  Status start();
  /// Brings the robot to rest (laser off, stop, wait for rest, power off), closes every
  /// connection and ends run(). Any thread; returns at once (the destructor waits).
  void stop();

  /// Thread-safe.
  ServerStats stats() const;

  struct Impl;

 private:
  explicit Server(std::unique_ptr<Impl> impl) noexcept;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rlw::remote

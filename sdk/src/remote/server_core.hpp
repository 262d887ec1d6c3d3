// server_core.hpp — ServerCore: everything a server of the RLW wire protocol decides, without any
// I/O (docs/protocol.md): the sessions (handshake, token, version, request numbers), the roles (one
// owner per port), the dispatch of every call to the served implementations, the streams kept for
// every connection, the time modes, the faults and the shutdown. The asio driver (server.cpp)
// moves bytes and timers; the fuzzer and the tests drive the core directly with bytes.
//
// Every entry point takes the wall time (steady clock, ns), so that timeouts are decided here and
// can be tested without waiting. Not thread-safe: one thread (the server's I/O thread) calls it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "frame_codec.hpp"
#include "rlw/protocol/v1/session.pb.h"
#include "rlw/remote/served_cell.hpp"
#include "rlw/remote/server.hpp"
#include "stream_history.hpp"

namespace rlw::remote::detail {

namespace wire = ::rlw::protocol::v1;

using ConnectionId = std::uint64_t;
using WallNs = std::int64_t;

struct CoreConfig {
  TimeMode time_mode = TimeMode::kRealtime;
  WallNs heartbeat_timeout_ns = 5'000'000'000;
  WallNs read_timeout_ns = 5'000'000'000;
  std::size_t max_frame_bytes = kDefaultMaxFrameBytes;
  std::size_t max_connections = 256;
  std::string token;
  std::size_t joint_sample_history = 15000;
  std::size_t trigger_history = 12000;
  std::size_t result_history = 12000;
  Nanoseconds lockstep_slice_ns = 100'000'000;
  Nanoseconds rest_limit_ns = 120'000'000'000;
  bool collect_triggers = false;  ///< keep new trigger events for takeNewTriggers() (UDP)
  std::function<void(std::string_view)> log;

  static CoreConfig from(const ServerOptions& options);
};

/// Frames a connection may send before its Hello is accepted: a Hello is small, and a client that
/// has not shown its token gets no large buffer.
inline constexpr std::size_t kHandshakeMaxFrameBytes = 4096;

class ServerCore {
 public:
  ServerCore(ServedCell& cell, CoreConfig config);
  ~ServerCore();
  ServerCore(const ServerCore&) = delete;
  ServerCore& operator=(const ServerCore&) = delete;

  /// A port with its services; `name` for the log ("robot port 4000"). Returns its index.
  std::size_t addListener(const Services& services, std::string name);

  // ---- connections ------------------------------------------------------------------------
  /// A new connection from `peer` on a listener. When the server is full, or stopping, the
  /// connection gets a protocol error and is finished() at once.
  ConnectionId open(std::size_t listener, std::string peer, WallNs now);
  /// Bytes received.
  void receive(ConnectionId id, std::span<const std::uint8_t> bytes, WallNs now);
  /// The peer ended its stream (it may still read what is sent).
  void peerEnded(ConnectionId id, WallNs now);
  /// The transport failed in a way the core cannot see (a write that timed out): the connection
  /// is finished, with the reason logged.
  void transportFault(ConnectionId id, std::string_view what, WallNs now);
  /// The connection is gone: its state is dropped, what it owned released; `why` for the log
  /// (empty: the reason the core finished it for). Idempotent.
  void close(ConnectionId id, std::string_view why, WallNs now);

  /// Appends the bytes to write to `out`; false when there are none.
  bool takeOutput(ConnectionId id, std::string& out);
  /// The driver has written what it took: the connection may be read again.
  void outputWritten(ConnectionId id, WallNs now);
  /// Whether the driver should read from the connection now: not while a request is being
  /// answered, a reply is being written, or enough is buffered.
  bool wantsInput(ConnectionId id) const;
  /// Whether the connection is to be closed once its output is written.
  bool finished(ConnectionId id) const;
  bool exists(ConnectionId id) const { return connections_.count(id) != 0; }

  /// Connections whose output or state changed since the last call.
  std::vector<ConnectionId> takeDirty();

  // ---- time -------------------------------------------------------------------------------
  /// Realtime: drains the streams and answers the sleeps that are due. Both modes: timeouts,
  /// and the progress of a shutdown.
  void tick(WallNs now);
  /// Whether advance() has lockstep work: an owner's sleep, a robot coming to rest.
  bool hasWork() const;
  /// One slice of lockstep work.
  void advance(WallNs now);

  /// Answers every waiting sleep with an error, switches the laser off, stops the robot and,
  /// once it rests (or the rest limit passed), switches its power off and finishes every
  /// connection.
  void beginShutdown(WallNs now);
  bool shuttingDown() const noexcept { return shutdown_.has_value(); }
  /// True once the robot is at rest and every connection finished.
  bool shutdownDone() const noexcept { return shutdown_ && shutdown_->done; }

  /// New trigger events since the last call (CoreConfig::collect_triggers).
  std::vector<TriggerEvent> takeNewTriggers();

  ServerStats stats() const;

 private:
  struct Listener {
    Services services;
    std::string name;
    ConnectionId owner = 0;
  };
  struct PendingSleep {
    std::uint64_t request_id = 0;
    Nanoseconds target_ns = 0;
  };
  struct Connection {
    ConnectionId id = 0;
    std::size_t listener = 0;
    std::string peer;
    std::string client_name;
    bool greeted = false;
    bool finished = false;
    std::string finish_reason;  ///< why it is to be closed, for the log
    bool writing = false;
    std::uint64_t last_request_id = 0;
    std::uint64_t requests = 0;
    FrameDecoder decoder{kHandshakeMaxFrameBytes};
    std::string output;
    WallNs last_input_ns = 0;
    WallNs partial_since_ns = 0;
    std::optional<PendingSleep> sleep;
    std::uint64_t joint_cursor = 0, trigger_cursor = 0, result_cursor = 0;
    std::uint64_t joints_dropped = 0, triggers_dropped = 0, results_dropped = 0;
  };
  struct Resting {
    std::size_t listener = 0;
    Nanoseconds deadline_ns = 0;
  };
  struct Shutdown {
    WallNs started_ns = 0;
    Nanoseconds deadline_ns = 0;  ///< controller time (lockstep)
    bool done = false;
  };

  // Sessions (server_core.cpp).
  void process(Connection& c, WallNs now);
  void handle(Connection& c, const wire::Request& request, WallNs now);
  void handleHello(Connection& c, const wire::Request& request);
  void protocolError(Connection& c, wire::ProtocolErrorCode code, std::string_view message);
  void finish(Connection& c, std::string reason);
  void send(Connection& c, wire::Reply& reply);
  void sendError(Connection& c, std::uint64_t id, const Error& error);
  void markDirty(Connection& c);
  void log(std::string_view line) const;
  std::string who(const Connection& c) const;
  std::string deviceName(const Listener& l) const;
  void releaseOwnership(Listener& listener, std::string_view why);
  void checkTimeouts(WallNs now);

  // Time (server_core.cpp).
  void pump();
  void completeSleeps();
  void finishShutdown();
  bool robotAtRest();

  // Calls (server_dispatch.cpp).
  void dispatch(Connection& c, const wire::Request& request, wire::Reply& reply);
  Status requireOwner(const Connection& c, std::string_view call) const;
  IRobot* robot(const Connection& c) const;
  ILaser* laser(const Connection& c) const;
  IClock* clock(const Connection& c) const;
  ICamera* camera(const Connection& c) const;
  ISensor* sensor(const Connection& c) const;
  Status unsupported(const Connection& c, std::string_view what) const;
  void beginSleep(Connection& c, const wire::Request& request, wire::Reply& reply);
  Status resetCell(const Connection& c, const wire::CellResetRequest& request);
  Status resetCalibrationCell(const Connection& c, const wire::CellResetCalibrationRequest& request);
  Status resetTrackingCell(const Connection& c, const wire::CellResetTrackingRequest& request);
  /// `make` replaces the cell; on success the stream histories and every cursor start afresh.
  Status afterReset(const Connection& c, const Status& made);
  /// The test-cell calls of protocol 1.1 (the calibration and tracking cells).
  void dispatchTestCell(Connection& c, const wire::Request& rq, wire::Reply& reply);
  std::size_t drainLimit(std::size_t per_entry_bytes) const;

  ServedCell* cell_;
  CoreConfig config_;
  std::vector<Listener> listeners_;
  std::map<ConnectionId, std::unique_ptr<Connection>> connections_;
  ConnectionId next_id_ = 1;
  std::vector<ConnectionId> dirty_;
  StreamHistory<JointSample> joints_;
  StreamHistory<TriggerEvent> triggers_;
  StreamHistory<SensorResult> results_;
  std::vector<JointSample> joint_scratch_;
  std::vector<TriggerEvent> trigger_scratch_;
  std::vector<SensorResult> result_scratch_;
  std::vector<TriggerEvent> new_triggers_;
  std::optional<Resting> resting_;
  std::optional<Shutdown> shutdown_;
  ServerStats stats_;
};

}  // namespace rlw::remote::detail

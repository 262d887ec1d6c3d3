// remote_test_support.hpp — what the wire protocol's tests share: the emulated cell served over
// loopback (ServedEmulator), the server's core driven with bytes (CoreClient), and a raw socket
// that sends whatever bytes a test wants (RawClient).
#pragma once

#include <arpa/inet.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "frame_codec.hpp"
#include "rlw/emulator/emulated_cell.hpp"
#include "rlw/protocol/v1/session.pb.h"
#include "rlw/remote/protocol_version.hpp"
#include "rlw/remote/server.hpp"
#include "server_core.hpp"

namespace rlw::remote::test {

namespace wire = ::rlw::protocol::v1;

/// Equal to the last bit (NaN included).
inline bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
inline bool sameBits(const JointVector& a, const JointVector& b) {
  for (int j = 0; j < kJointCount; ++j) {
    if (!sameBits(a[j], b[j])) return false;
  }
  return true;
}

inline ServerOptions lockstepOptions() {
  ServerOptions o;
  o.time_mode = TimeMode::kLockstep;
  return o;
}

/// The emulated cell of EmulatedCellConfig (lockstep by default), served on two free loopback
/// ports: the robot's (robot, laser, clock) and the sensor's. The test must not touch the cell
/// while the server runs: it is the server's thread's.
struct ServedEmulator {
  std::unique_ptr<EmulatedCell> cell;
  std::unique_ptr<InterfaceCell> served;
  std::unique_ptr<Server> server;
  std::uint16_t robot_port = 0;
  std::uint16_t sensor_port = 0;
  std::mutex log_mutex;
  std::vector<std::string> log;

  ~ServedEmulator() { server.reset(); }  // the server's thread logs into `log` until it stops

  std::string robotAddress() const { return "tcp://127.0.0.1:" + std::to_string(robot_port); }
  std::string sensorAddress() const { return "tcp://127.0.0.1:" + std::to_string(sensor_port); }
  /// Whether a line of the log holds `words`.
  bool logged(std::string_view words) {
    const std::lock_guard lock(log_mutex);
    for (const std::string& line : log) {
      if (line.find(words) != std::string::npos) return true;
    }
    return false;
  }
  /// Waits (at most 10 s) until a line of the log holds `words`.
  bool waitForLog(std::string_view words) {
    for (int i = 0; i < 1000; ++i) {
      if (logged(words)) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return false;
  }
};

inline std::unique_ptr<ServedEmulator> serveEmulator(ServerOptions options = lockstepOptions(),
                                                     EmulatedCellConfig config = EmulatedCellConfig::defaults()) {
  auto s = std::make_unique<ServedEmulator>();
  config.time_scale = options.time_mode == TimeMode::kLockstep ? 0.0 : 1.0;
  Result<std::unique_ptr<EmulatedCell>> cell = EmulatedCell::create(config);
  EXPECT_TRUE(cell.ok());
  if (!cell.ok()) return nullptr;
  s->cell = std::move(*cell);
  s->served = std::make_unique<InterfaceCell>(
      "emulator", InterfaceCell::Parts{&s->cell->robot(), &s->cell->laser(), s->cell.get(), nullptr, &s->cell->sensor()});
  // scripts/fuzz-protocol.sh --record: the tests' sessions as seeds for the fuzzer.
  if (const char* record = std::getenv("RLW_REMOTE_RECORD_DIR"); record != nullptr && options.tls_certificate_file.empty()) {
    options.record_directory = record;
  }
  ServedEmulator* raw = s.get();
  options.log = [raw](std::string_view line) {
    const std::lock_guard lock(raw->log_mutex);
    raw->log.emplace_back(line);
  };
  Result<std::unique_ptr<Server>> server = Server::create(*s->served, options);
  EXPECT_TRUE(server.ok()) << (server.ok() ? "" : server.error().describe());
  if (!server.ok()) return nullptr;
  s->server = std::move(*server);
  Result<std::uint16_t> robot = s->server->listen({"127.0.0.1", 0, Services::robotPort()});
  Result<std::uint16_t> sensor = s->server->listen({"127.0.0.1", 0, Services::sensorPort()});
  EXPECT_TRUE(robot.ok() && sensor.ok());
  if (!robot.ok() || !sensor.ok()) return nullptr;
  s->robot_port = *robot;
  s->sensor_port = *sensor;
  EXPECT_TRUE(s->server->start().ok());
  return s;
}

/// A Request for a call, without its number.
template <typename Set>
wire::Request request(Set&& set) {
  wire::Request r;
  set(r);
  return r;
}

inline wire::Request helloRequest(std::string token = "", std::uint32_t major = kProtocolVersion.major) {
  return request([&](wire::Request& r) {
    r.mutable_hello()->set_protocol_major(major);
    r.mutable_hello()->set_protocol_minor(kProtocolVersion.minor);
    r.mutable_hello()->set_client_name("test");
    r.mutable_hello()->set_token(token);
  });
}

inline std::string frameOf(const wire::Request& r) {
  std::string bytes;
  detail::appendFrame(r, bytes);
  return bytes;
}

/// The server's core, driven with bytes and a wall time of the test's choosing: one connection
/// per CoreClient, its requests numbered, its replies decoded, lockstep work run to the end.
class CoreClient {
 public:
  CoreClient(detail::ServerCore& core, std::size_t listener = 0, detail::WallNs now = 0)
      : core_(&core), id_(core.open(listener, "test:1", now)) {}

  detail::ConnectionId id() const { return id_; }
  /// Sends raw bytes and returns the replies that came back.
  std::vector<wire::Reply> sendBytes(std::string_view bytes, detail::WallNs now = 0) {
    core_->receive(id_, std::span<const std::uint8_t>(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()),
                   now);
    return collect(now);
  }
  /// Numbers and sends a request; its one reply.
  wire::Reply call(wire::Request r, detail::WallNs now = 0) {
    r.set_id(++last_id_);
    const std::vector<wire::Reply> replies = sendBytes(frameOf(r), now);
    EXPECT_EQ(replies.size(), 1U);
    return replies.empty() ? wire::Reply() : replies.front();
  }
  wire::Reply hello(std::string token = "") { return call(helloRequest(std::move(token))); }
  /// Runs lockstep work and writes every output, as the driver would; the replies in them.
  std::vector<wire::Reply> collect(detail::WallNs now = 0) {
    std::vector<wire::Reply> replies;
    for (int guard = 0; guard < 1'000'000; ++guard) {
      while (run_work && core_->hasWork()) core_->advance(now);
      std::string out;
      if (!core_->takeOutput(id_, out)) break;
      decoder_.append(std::span<const std::uint8_t>(reinterpret_cast<const std::uint8_t*>(out.data()), out.size()));
      core_->outputWritten(id_, now);
    }
    wire::Reply reply;
    while (decoder_.next(reply) == detail::FrameDecoder::Outcome::kFrame) replies.push_back(reply);
    return replies;
  }
  void setLastId(std::uint64_t id) { last_id_ = id; }
  /// Whether collect() runs the lockstep work (as the driver does between I/O).
  bool run_work = true;

 private:
  detail::ServerCore* core_;
  detail::ConnectionId id_;
  std::uint64_t last_id_ = 0;
  detail::FrameDecoder decoder_{std::size_t{64} << 20};
};

/// A plain TCP socket for bytes no client would send.
class RawClient {
 public:
  explicit RawClient(std::uint16_t port) {
    fd_ = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(port);
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    connected_ = ::connect(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0;
    const int one = 1;
    ::setsockopt(fd_, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
  }
  ~RawClient() {
    if (fd_ >= 0) ::close(fd_);
  }
  RawClient(const RawClient&) = delete;
  RawClient& operator=(const RawClient&) = delete;

  bool connected() const { return connected_; }
  void send(std::string_view bytes) {
    std::size_t done = 0;
    while (done < bytes.size()) {
      const ssize_t n = ::send(fd_, bytes.data() + done, bytes.size() - done, MSG_NOSIGNAL);
      if (n <= 0) return;
      done += static_cast<std::size_t>(n);
    }
  }
  void send(wire::Request r) {
    r.set_id(++last_id_);
    send(frameOf(r));
  }
  void shutdownWrite() { ::shutdown(fd_, SHUT_WR); }
  void setReceiveBuffer(int bytes) { ::setsockopt(fd_, SOL_SOCKET, SO_RCVBUF, &bytes, sizeof bytes); }

  /// The next reply, waiting at most `timeout`; nullopt when the server closed or nothing came.
  std::optional<wire::Reply> read(std::chrono::milliseconds timeout = std::chrono::milliseconds(10000)) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    for (;;) {
      wire::Reply reply;
      if (decoder_.next(reply) == detail::FrameDecoder::Outcome::kFrame) return reply;
      if (!fill(deadline)) return std::nullopt;
    }
  }
  /// Whether the server closes the connection within `timeout` (reading and dropping what comes).
  bool closedByServer(std::chrono::milliseconds timeout = std::chrono::milliseconds(10000)) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (fill(deadline)) {
    }
    return eof_;
  }
  wire::Reply hello(std::string token = "") {
    send(helloRequest(std::move(token)));
    return read().value_or(wire::Reply());
  }

 private:
  bool fill(std::chrono::steady_clock::time_point deadline) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) return false;
    pollfd p{fd_, POLLIN, 0};
    if (::poll(&p, 1, static_cast<int>(left.count())) <= 0) return false;
    char buffer[65536];
    const ssize_t n = ::recv(fd_, buffer, sizeof buffer, 0);
    if (n <= 0) {
      eof_ = true;
      return false;
    }
    decoder_.append(std::span<const std::uint8_t>(reinterpret_cast<const std::uint8_t*>(buffer), static_cast<std::size_t>(n)));
    return true;
  }

  int fd_ = -1;
  bool connected_ = false;
  bool eof_ = false;
  std::uint64_t last_id_ = 0;
  detail::FrameDecoder decoder_{std::size_t{64} << 20};
};

}  // namespace rlw::remote::test

// server.cpp — the asio side of a server of the RLW wire protocol (rlw/remote/server.hpp): one
// io_context on one thread, acceptors, one session per connection moving bytes between its socket
// (plain TCP or TLS) and the ServerCore, timers for the realtime tick, the lockstep work, write
// timeouts and the shutdown, and the trigger datagrams. Every decision is the core's.
#include "rlw/remote/server.hpp"

#include <time.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <optional>
#include <thread>
#include <variant>

#include <asio.hpp>
#include <asio/ssl.hpp>
#include <fmt/format.h>

#include "rlw/remote/trigger_link.hpp"
#include "server_core.hpp"

namespace rlw::remote {
namespace {

using detail::ConnectionId;
using detail::WallNs;
using asio::ip::tcp;

WallNs wallNow() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

Nanoseconds threadCpuNs() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<Nanoseconds>(t.tv_sec) * 1'000'000'000 + t.tv_nsec;
}

int nextInstance() {
  static std::atomic<int> next{0};
  return ++next;
}

constexpr std::size_t kReadBufferBytes = 64 * 1024;
constexpr auto kLockstepTick = std::chrono::milliseconds(20);
constexpr auto kShutdownGrace = std::chrono::seconds(2);

}  // namespace

class ServerSession;

struct Server::Impl {
  Impl(ServedCell& cell, const ServerOptions& options)
      : options_(options),
        core_(cell, detail::CoreConfig::from(options)),
        tick_timer_(io_),
        signals_(io_) {}

  void afterCoreCall();
  void onTick();
  void armTick();
  void beginStop();
  void accept(std::size_t listener);
  void checkStopped();
  void updateStats();

  ServerOptions options_;
  asio::io_context io_;
  std::optional<asio::ssl::context> tls_;
  detail::ServerCore core_;
  std::vector<std::unique_ptr<tcp::acceptor>> acceptors_;
  std::vector<std::string> listener_kinds_;  ///< "robot", "sensor", "cell", per acceptor
  int instance_ = nextInstance();             ///< this server's number in the process (for records)
  std::map<ConnectionId, std::shared_ptr<ServerSession>> sessions_;
  asio::steady_timer tick_timer_;
  asio::signal_set signals_;
  std::unique_ptr<TriggerSender> trigger_sender_;
  bool work_posted_ = false;
  bool stopping_ = false;
  WallNs shutdown_done_ns_ = 0;
  std::thread thread_;
  std::atomic<bool> running_{false};
  mutable std::mutex stats_mutex_;
  ServerStats stats_;
};

// One connection: its socket (plain or TLS), a read buffer, the bytes being written, the write
// timer. It asks the core what to do whenever something happened.
class ServerSession : public std::enable_shared_from_this<ServerSession> {
 public:
  ServerSession(Server::Impl& server, ConnectionId id, std::string_view kind, tcp::socket socket)
      : server_(&server), id_(id), stream_(std::move(socket)), write_timer_(server.io_) {
    openRecord(kind);
  }
  ServerSession(Server::Impl& server, ConnectionId id, std::string_view kind, tcp::socket socket, asio::ssl::context& tls)
      : server_(&server),
        id_(id),
        stream_(std::in_place_type<asio::ssl::stream<tcp::socket>>, std::move(socket), tls),
        write_timer_(server.io_) {
    openRecord(kind);
  }

  void start() {
    if (auto* tls = std::get_if<asio::ssl::stream<tcp::socket>>(&stream_)) {
      armTimer(server_->options_.read_timeout, "the TLS handshake did not finish");
      tls->async_handshake(asio::ssl::stream_base::server,
                           [self = shared_from_this()](const asio::error_code& ec) {
                             self->write_timer_.cancel();
                             if (ec) {
                               self->server_->core_.transportFault(self->id_, "TLS handshake failed: " + ec.message(),
                                                                   wallNow());
                               self->closeNow("the TLS handshake failed");
                             } else {
                               self->handshaken_ = true;
                               self->service();
                             }
                             self->server_->afterCoreCall();
                           });
      return;
    }
    handshaken_ = true;
    service();
  }

  // Writes what the core has, reads when it wants, closes when it is finished.
  void service() {
    if (closed_ || !handshaken_) return;
    detail::ServerCore& core = server_->core_;
    if (!writing_) {
      out_.clear();
      if (core.takeOutput(id_, out_)) startWrite();
    }
    if (!writing_ && core.finished(id_)) {
      closeNow("");
      return;
    }
    if (!reading_ && !writing_ && core.wantsInput(id_)) startRead();
  }

  void closeNow(std::string_view why) {
    if (closed_) return;
    closed_ = true;
    asio::error_code ignored;
    write_timer_.cancel();
    lowest().shutdown(tcp::socket::shutdown_both, ignored);
    lowest().close(ignored);
    server_->core_.close(id_, why, wallNow());
    server_->sessions_.erase(id_);  // may destroy this session once the last handler returns
  }

 private:
  tcp::socket& lowest() {
    if (auto* tls = std::get_if<asio::ssl::stream<tcp::socket>>(&stream_)) return tls->next_layer();
    return std::get<tcp::socket>(stream_);
  }

  // The bytes of a session for a seed corpus: DIR/P-S-connection-N-robot.bin (or -sensor), P the
  // process, S the server in it, N the connection.
  void openRecord(std::string_view kind) {
    const std::string& dir = server_->options_.record_directory;
    if (dir.empty()) return;
    record_.open(std::filesystem::path(dir) /
                     fmt::format("{}-{}-connection-{}-{}.bin", ::getpid(), server_->instance_, id_, kind),
                 std::ios::binary);
  }

  void armTimer(std::chrono::milliseconds timeout, std::string what) {
    write_timer_.expires_after(timeout);
    write_timer_.async_wait([self = shared_from_this(), what = std::move(what)](const asio::error_code& ec) {
      if (ec || self->closed_) return;  // cancelled
      self->server_->core_.transportFault(self->id_, what, wallNow());
      self->closeNow("timed out");
      self->server_->afterCoreCall();
    });
  }

  template <typename Handler>
  void asyncWrite(Handler&& handler) {
    std::visit([&](auto& s) { asio::async_write(s, asio::buffer(out_), std::forward<Handler>(handler)); }, stream_);
  }
  template <typename Handler>
  void asyncRead(Handler&& handler) {
    std::visit([&](auto& s) { s.async_read_some(asio::buffer(buffer_), std::forward<Handler>(handler)); }, stream_);
  }

  void startWrite() {
    writing_ = true;
    armTimer(server_->options_.write_timeout,
             fmt::format("a reply of {} bytes was not taken by the client within the write timeout", out_.size()));
    asyncWrite([self = shared_from_this()](const asio::error_code& ec, std::size_t) {
      self->writing_ = false;
      if (self->closed_) return;
      self->write_timer_.cancel();
      if (ec) {
        self->closeNow("write failed: " + ec.message());
      } else {
        self->server_->core_.outputWritten(self->id_, wallNow());
        self->service();
      }
      self->server_->afterCoreCall();
    });
  }

  void startRead() {
    reading_ = true;
    asyncRead([self = shared_from_this()](const asio::error_code& ec, std::size_t n) {
      self->reading_ = false;
      if (self->closed_) return;
      detail::ServerCore& core = self->server_->core_;
      if (ec) {
        if (ec == asio::error::eof || ec == asio::ssl::error::stream_truncated) {
          core.peerEnded(self->id_, wallNow());
        } else {
          self->closeNow("read failed: " + ec.message());
          self->server_->afterCoreCall();
          return;
        }
      } else {
        if (self->record_.is_open()) self->record_.write(self->buffer_.data(), static_cast<std::streamsize>(n));
        core.receive(self->id_,
                     std::span<const std::uint8_t>(reinterpret_cast<const std::uint8_t*>(self->buffer_.data()), n),
                     wallNow());
      }
      self->service();
      self->server_->afterCoreCall();
    });
  }

  Server::Impl* server_;
  ConnectionId id_;
  std::variant<tcp::socket, asio::ssl::stream<tcp::socket>> stream_;
  asio::steady_timer write_timer_;
  std::array<char, kReadBufferBytes> buffer_{};
  std::string out_;
  std::ofstream record_;
  bool reading_ = false;
  bool writing_ = false;
  bool closed_ = false;
  bool handshaken_ = false;
};

void Server::Impl::afterCoreCall() {
  for (const ConnectionId id : core_.takeDirty()) {
    const auto it = sessions_.find(id);
    if (it == sessions_.end()) continue;
    const std::shared_ptr<ServerSession> keep = it->second;
    keep->service();
  }
  if (trigger_sender_) {
    for (const TriggerEvent& t : core_.takeNewTriggers()) (void)trigger_sender_->send(t);
  }
  if (core_.hasWork() && !work_posted_) {
    work_posted_ = true;
    asio::post(io_, [this] {
      work_posted_ = false;
      core_.advance(wallNow());
      afterCoreCall();
    });
  }
  updateStats();
  checkStopped();
}

void Server::Impl::checkStopped() {
  if (!stopping_ || !core_.shutdownDone()) return;
  const WallNs now = wallNow();
  if (shutdown_done_ns_ == 0) shutdown_done_ns_ = now;
  const bool grace_over = now - shutdown_done_ns_ >
                          std::chrono::duration_cast<std::chrono::nanoseconds>(kShutdownGrace).count();
  if (!sessions_.empty() && grace_over) {
    const auto left = sessions_;
    for (const auto& [id, s] : left) s->closeNow("the server stopped");
  }
  if (sessions_.empty()) {
    tick_timer_.cancel();
    asio::error_code ignored;
    signals_.cancel(ignored);
    updateStats();
    io_.stop();
  }
}

void Server::Impl::armTick() {
  const auto period = options_.time_mode == TimeMode::kRealtime
                          ? std::chrono::duration_cast<std::chrono::steady_clock::duration>(options_.realtime_tick)
                          : std::chrono::duration_cast<std::chrono::steady_clock::duration>(kLockstepTick);
  tick_timer_.expires_after(period);
  tick_timer_.async_wait([this](const asio::error_code& ec) {
    if (ec) return;
    onTick();
  });
}

void Server::Impl::onTick() {
  core_.tick(wallNow());
  afterCoreCall();
  if (!io_.stopped()) armTick();
}

void Server::Impl::updateStats() {
  ServerStats s = core_.stats();
  s.cpu_time_ns = threadCpuNs();
  const std::lock_guard lock(stats_mutex_);
  stats_ = s;
}

void Server::Impl::beginStop() {
  if (stopping_) return;
  stopping_ = true;
  for (auto& a : acceptors_) {
    asio::error_code ignored;
    a->close(ignored);
  }
  core_.beginShutdown(wallNow());
  afterCoreCall();
}

void Server::Impl::accept(std::size_t listener) {
  tcp::acceptor& acceptor = *acceptors_[listener];
  acceptor.async_accept([this, listener](const asio::error_code& ec, tcp::socket socket) {
    if (ec) {
      if (ec != asio::error::operation_aborted && !stopping_) accept(listener);
      return;
    }
    asio::error_code ignored;
    socket.set_option(tcp::no_delay(true), ignored);
    const tcp::endpoint peer = socket.remote_endpoint(ignored);
    const std::string peer_text =
        peer.address().is_v6() ? fmt::format("[{}]:{}", peer.address().to_string(), peer.port())
                               : fmt::format("{}:{}", peer.address().to_string(), peer.port());
    const ConnectionId id = core_.open(listener, peer_text, wallNow());
    const std::string_view kind = listener_kinds_[listener];
    std::shared_ptr<ServerSession> session = tls_ ? std::make_shared<ServerSession>(*this, id, kind, std::move(socket), *tls_)
                                            : std::make_shared<ServerSession>(*this, id, kind, std::move(socket));
    sessions_[id] = session;
    session->start();
    afterCoreCall();
    if (!stopping_) accept(listener);
  });
}

Server::Server(std::unique_ptr<Impl> impl) noexcept : impl_(std::move(impl)) {}

Server::~Server() {
  if (impl_->thread_.joinable()) {
    stop();
    impl_->thread_.join();
  }
}

Result<std::unique_ptr<Server>> Server::create(ServedCell& cell, const ServerOptions& options) {
  if (options.max_frame_bytes < detail::kHandshakeMaxFrameBytes) {
    return Error::format(ErrorKind::kInvalidArgument, "a maximum frame of {} bytes: at least {} are needed",
                         options.max_frame_bytes, detail::kHandshakeMaxFrameBytes);
  }
  if (options.max_connections == 0 || options.joint_sample_history == 0 || options.trigger_history == 0 ||
      options.result_history == 0) {
    return Error(ErrorKind::kInvalidArgument, "the connection limit and the stream histories must be positive");
  }
  if (options.heartbeat_timeout.count() <= 0 || options.read_timeout.count() <= 0 ||
      options.write_timeout.count() <= 0 || options.realtime_tick.count() <= 0 || options.lockstep_slice.count() <= 0) {
    return Error(ErrorKind::kInvalidArgument, "timeouts, the realtime tick and the lockstep slice must be positive");
  }
  if (options.tls_certificate_file.empty() != options.tls_private_key_file.empty()) {
    return Error(ErrorKind::kInvalidArgument, "TLS needs both a certificate and a private key file");
  }
  auto impl = std::make_unique<Impl>(cell, options);
  if (!options.tls_certificate_file.empty()) {
    try {
      impl->tls_.emplace(asio::ssl::context::tls_server);
    } catch (const std::exception& e) {
      return Error::format(ErrorKind::kInternal, "cannot make a TLS context: {}", e.what());
    }
    asio::ssl::context& tls = *impl->tls_;
    asio::error_code ec;
    tls.set_options(asio::ssl::context::default_workarounds | asio::ssl::context::no_sslv2 |
                        asio::ssl::context::no_sslv3 | asio::ssl::context::no_tlsv1 | asio::ssl::context::no_tlsv1_1,
                    ec);
    tls.use_certificate_chain_file(options.tls_certificate_file, ec);
    if (ec) {
      return Error::format(ErrorKind::kIo, "cannot read the TLS certificate '{}': {}", options.tls_certificate_file,
                           ec.message());
    }
    tls.use_private_key_file(options.tls_private_key_file, asio::ssl::context::pem, ec);
    if (ec) {
      return Error::format(ErrorKind::kIo, "cannot read the TLS private key '{}': {}", options.tls_private_key_file,
                           ec.message());
    }
  }
  if (!options.trigger_destination.empty()) {
    Result<std::unique_ptr<TriggerSender>> sender = TriggerSender::open(options.trigger_destination);
    if (!sender.ok()) return sender.error();
    impl->trigger_sender_ = std::move(*sender);
  }
  if (!options.record_directory.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(options.record_directory, ec);
    if (ec) {
      return Error::format(ErrorKind::kIo, "cannot make the record directory '{}': {}", options.record_directory,
                           ec.message());
    }
  }
  return std::unique_ptr<Server>(new Server(std::move(impl)));
}

Result<std::uint16_t> Server::listen(const ListenerOptions& listener) {
  Impl& impl = *impl_;
  asio::error_code ec;
  const asio::ip::address address = asio::ip::make_address(listener.host, ec);
  if (ec) {
    return Error::format(ErrorKind::kInvalidArgument, "'{}' is not an address to listen on (e.g. 127.0.0.1, ::1, 0.0.0.0)",
                         listener.host);
  }
  if (!address.is_loopback() && impl.options_.token.empty()) {
    return Error::format(ErrorKind::kInvalidArgument,
                         "listening on {} reaches beyond loopback: a token is needed (a token file)", listener.host);
  }
  auto acceptor = std::make_unique<tcp::acceptor>(impl.io_);
  const tcp::endpoint endpoint(address, listener.port);
  acceptor->open(endpoint.protocol(), ec);
  if (!ec) acceptor->set_option(tcp::acceptor::reuse_address(true), ec);
  if (!ec) acceptor->bind(endpoint, ec);
  if (!ec) acceptor->listen(asio::socket_base::max_listen_connections, ec);
  if (ec) return Error::format(ErrorKind::kIo, "cannot listen on {} port {}: {}", listener.host, listener.port, ec.message());
  const std::uint16_t port = acceptor->local_endpoint(ec).port();
  std::string what = listener.services.robot ? "robot" : listener.services.sensor ? "sensor" : "cell";
  const std::string name = fmt::format("{} port {}{}", what, port, impl.tls_ ? " (TLS)" : "");
  impl.core_.addListener(listener.services, name);
  impl.acceptors_.push_back(std::move(acceptor));
  impl.listener_kinds_.push_back(what);
  if (impl.options_.log) impl.options_.log(fmt::format("listening on {} {}", listener.host, name));
  impl.accept(impl.acceptors_.size() - 1);
  return port;
}

void Server::run() {
  Impl& impl = *impl_;
  impl.running_ = true;
  if (impl.options_.stop_on_signals) {
    impl.signals_.add(SIGINT);
    impl.signals_.add(SIGTERM);
    impl.signals_.async_wait([&impl](const asio::error_code& ec, int signal) {
      if (ec) return;
      if (impl.options_.log) impl.options_.log(fmt::format("signal {} received", signal));
      impl.beginStop();
    });
  }
  impl.armTick();
  impl.io_.run();
  impl.running_ = false;
}

Status Server::start() {
  if (impl_->thread_.joinable()) return Error(ErrorKind::kRefused, "the server runs already");
  impl_->thread_ = std::thread([this] { run(); });
  return {};
}

void Server::stop() {
  asio::post(impl_->io_, [impl = impl_.get()] { impl->beginStop(); });
}

ServerStats Server::stats() const {
  const std::lock_guard lock(impl_->stats_mutex_);
  return impl_->stats_;
}

}  // namespace rlw::remote

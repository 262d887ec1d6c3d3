// trigger_link.cpp — the trigger datagram of thesis 6.5.1 over UDP (rlw/remote/trigger_link.hpp).
#include "rlw/remote/trigger_link.hpp"

#include <sys/socket.h>
#include <sys/uio.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include <array>
#include <charconv>

#include <asio.hpp>
#include <fmt/format.h>

#include "rlw/protocol/v1/trigger.pb.h"
#include "rlw/remote/protocol_version.hpp"

namespace rlw::remote {

using asio::ip::udp;
namespace wire = ::rlw::protocol::v1;

std::string encodeTriggerDatagram(const TriggerEvent& trigger) {
  wire::TriggerDatagram d;
  d.set_protocol_major(kProtocolVersion.major);
  d.set_index(trigger.index);
  d.set_t_ns(trigger.t_ns);
  return d.SerializeAsString();
}

namespace {

// The datagram's trigger, without allocating (its fields are scalars); nullopt for bytes that are
// not one or for another major version (`major` then holds it).
std::optional<TriggerEvent> parseTrigger(std::span<const std::uint8_t> datagram, std::uint32_t& major) noexcept {
  wire::TriggerDatagram d;
  major = kProtocolVersion.major;
  if (datagram.empty() || !d.ParseFromArray(datagram.data(), static_cast<int>(datagram.size()))) return std::nullopt;
  major = d.protocol_major();
  if (major != kProtocolVersion.major) return std::nullopt;
  return TriggerEvent{d.index(), d.t_ns()};
}

}  // namespace

Result<TriggerEvent> decodeTriggerDatagram(std::span<const std::uint8_t> datagram) {
  std::uint32_t major = 0;
  if (const std::optional<TriggerEvent> t = parseTrigger(datagram, major)) return *t;
  if (major == kProtocolVersion.major) {
    return Error::format(ErrorKind::kParse, "a datagram of {} bytes that is not a trigger", datagram.size());
  }
  return Error::format(ErrorKind::kUnsupported, "a trigger of RLW protocol {}, this receiver speaks {}", major,
                       kProtocolVersion.toString());
}

struct TriggerSender::Impl {
  asio::io_context io;
  udp::socket socket{io};
  udp::endpoint destination;
};

TriggerSender::TriggerSender(std::unique_ptr<Impl> impl) noexcept : impl_(std::move(impl)) {}
TriggerSender::~TriggerSender() = default;

Result<std::unique_ptr<TriggerSender>> TriggerSender::open(std::string_view destination) {
  const std::size_t colon = destination.rfind(':');
  unsigned port = 0;
  const char* const end = destination.data() + destination.size();
  if (colon == std::string_view::npos || colon == 0 ||
      std::from_chars(destination.data() + colon + 1, end, port).ptr != end || port == 0 || port > 65535) {
    return Error::format(ErrorKind::kInvalidArgument, "'{}' is not a trigger destination: write HOST:PORT", destination);
  }
  std::string host(destination.substr(0, colon));
  if (host.size() > 2 && host.front() == '[' && host.back() == ']') host = host.substr(1, host.size() - 2);
  auto impl = std::make_unique<Impl>();
  asio::error_code ec;
  udp::resolver resolver(impl->io);
  const udp::resolver::results_type found = resolver.resolve(host, std::to_string(port), ec);
  if (ec || found.empty()) return Error::format(ErrorKind::kIo, "cannot resolve '{}': {}", host, ec.message());
  impl->destination = *found.begin();
  impl->socket.open(impl->destination.protocol(), ec);
  if (!ec) impl->socket.non_blocking(true, ec);
  if (ec) return Error::format(ErrorKind::kIo, "cannot open a UDP socket: {}", ec.message());
  return std::unique_ptr<TriggerSender>(new TriggerSender(std::move(impl)));
}

Status TriggerSender::send(const TriggerEvent& trigger) {
  // Encoded into a buffer on the stack: a controller's cycle sends without allocating.
  wire::TriggerDatagram d;
  d.set_protocol_major(kProtocolVersion.major);
  d.set_index(trigger.index);
  d.set_t_ns(trigger.t_ns);
  std::array<std::uint8_t, 64> bytes{};
  const std::size_t size = d.ByteSizeLong();
  if (size > bytes.size() || !d.SerializeToArray(bytes.data(), static_cast<int>(size))) {
    return Error::format(ErrorKind::kInternal, "trigger {} does not fit its datagram", trigger.index);
  }
  asio::error_code ec;
  impl_->socket.send_to(asio::buffer(bytes.data(), size), impl_->destination, 0, ec);
  if (ec) return Error::format(ErrorKind::kIo, "trigger {} not sent: {}", trigger.index, ec.message());
  return {};
}

struct TriggerReceiver::Impl {
  asio::io_context io;
  udp::socket socket{io};
  std::uint64_t malformed = 0;
  std::uint64_t errors = 0;
  std::array<std::uint8_t, 2048> buffer{};
  bool timestamps = false;  ///< the socket gives each datagram's receive time
  std::optional<Nanoseconds> last_arrival_steady_ns;
};

TriggerReceiver::TriggerReceiver(std::unique_ptr<Impl> impl) noexcept : impl_(std::move(impl)) {}
TriggerReceiver::~TriggerReceiver() = default;

Result<std::unique_ptr<TriggerReceiver>> TriggerReceiver::open(std::string_view host, std::uint16_t port) {
  auto impl = std::make_unique<Impl>();
  asio::error_code ec;
  const asio::ip::address address = asio::ip::make_address(std::string(host), ec);
  if (ec) return Error::format(ErrorKind::kInvalidArgument, "'{}' is not an address to listen on", host);
  const udp::endpoint endpoint(address, port);
  impl->socket.open(endpoint.protocol(), ec);
  if (!ec) impl->socket.bind(endpoint, ec);
  // Synchronous reads (poll) return at once; the asynchronous ones of receive() are not affected.
  if (!ec) impl->socket.non_blocking(true, ec);
  if (ec) return Error::format(ErrorKind::kIo, "cannot listen for triggers on {} port {}: {}", host, port, ec.message());
  // The kernel's receive time of every datagram: when a trigger arrived, not when it was read.
  const int on = 1;
  impl->timestamps = ::setsockopt(impl->socket.native_handle(), SOL_SOCKET, SO_TIMESTAMPNS, &on, sizeof on) == 0;
  return std::unique_ptr<TriggerReceiver>(new TriggerReceiver(std::move(impl)));
}

std::uint16_t TriggerReceiver::port() const noexcept {
  asio::error_code ec;
  return impl_->socket.local_endpoint(ec).port();
}

std::uint64_t TriggerReceiver::malformed() const noexcept { return impl_->malformed; }
std::uint64_t TriggerReceiver::errors() const noexcept { return impl_->errors; }

std::optional<Nanoseconds> TriggerReceiver::lastArrivalSteadyNs() const noexcept {
  return impl_->last_arrival_steady_ns;
}

std::optional<TriggerEvent> TriggerReceiver::poll() noexcept {
  Impl& impl = *impl_;
  for (;;) {
    iovec data{impl.buffer.data(), impl.buffer.size()};
    alignas(cmsghdr) std::array<char, CMSG_SPACE(sizeof(timespec))> control{};
    msghdr message{};
    message.msg_iov = &data;
    message.msg_iovlen = 1;
    message.msg_control = control.data();
    message.msg_controllen = control.size();
    const ssize_t size = ::recvmsg(impl.socket.native_handle(), &message, MSG_DONTWAIT);
    if (size < 0) {
      if (errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR) ++impl.errors;
      return std::nullopt;
    }
    std::uint32_t major = 0;
    const std::optional<TriggerEvent> t =
        parseTrigger(std::span<const std::uint8_t>(impl.buffer.data(), static_cast<std::size_t>(size)), major);
    if (!t) {
      ++impl.malformed;
      continue;
    }
    impl.last_arrival_steady_ns.reset();
    for (cmsghdr* c = CMSG_FIRSTHDR(&message); impl.timestamps && c != nullptr; c = CMSG_NXTHDR(&message, c)) {
      if (c->cmsg_level != SOL_SOCKET || c->cmsg_type != SCM_TIMESTAMPNS) continue;
      timespec at{};
      std::memcpy(&at, CMSG_DATA(c), sizeof at);
      // The receive time is on the real-time clock: carried over to the steady clock by how long ago it was.
      const auto realtime_now = std::chrono::system_clock::now().time_since_epoch();
      const auto steady_now = std::chrono::steady_clock::now().time_since_epoch();
      const Nanoseconds ago_ns =
          std::chrono::duration_cast<std::chrono::nanoseconds>(realtime_now).count() -
          (static_cast<Nanoseconds>(at.tv_sec) * 1'000'000'000 + static_cast<Nanoseconds>(at.tv_nsec));
      impl.last_arrival_steady_ns =
          std::chrono::duration_cast<std::chrono::nanoseconds>(steady_now).count() - std::max<Nanoseconds>(0, ago_ns);
    }
    return t;
  }
}

Result<std::optional<TriggerEvent>> TriggerReceiver::receive(std::chrono::milliseconds timeout) {
  Impl& impl = *impl_;
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    bool done = false;
    asio::error_code result;
    std::size_t size = 0;
    udp::endpoint from;
    impl.socket.async_receive_from(asio::buffer(impl.buffer), from, [&](const asio::error_code& ec, std::size_t n) {
      done = true;
      result = ec;
      size = n;
    });
    impl.io.restart();
    while (!done && impl.io.run_one_until(deadline) != 0) {
    }
    if (!done) {
      asio::error_code ignored;
      impl.socket.cancel(ignored);
      impl.io.restart();
      while (!done && impl.io.run_one() != 0) {
      }
      return std::optional<TriggerEvent>();
    }
    if (result) return Error::format(ErrorKind::kIo, "receiving a trigger failed: {}", result.message());
    std::uint32_t major = 0;
    const std::optional<TriggerEvent> trigger = parseTrigger(std::span<const std::uint8_t>(impl.buffer.data(), size), major);
    if (trigger) return trigger;
    ++impl.malformed;
  }
}

}  // namespace rlw::remote

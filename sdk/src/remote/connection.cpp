// connection.cpp — the client's session (rlw/remote/connection.hpp, connection_impl.hpp): the
// handshake, ownership, heartbeats, goodbye, and every call's request and reply.
#include <array>

#include <fmt/format.h>

#include "client_transport.hpp"
#include "connection_impl.hpp"
#include "frame_codec.hpp"
#include "wire_convert.hpp"

namespace rlw::remote {
namespace {

std::string callName(const wire::Request& request) {
  const google::protobuf::FieldDescriptor* field =
      wire::Request::descriptor()->FindFieldByNumber(static_cast<int>(request.call_case()));
  return field != nullptr ? field->name() : std::string("a request");
}

std::string codeName(wire::ProtocolErrorCode code) {
  const google::protobuf::EnumValueDescriptor* value = wire::ProtocolErrorCode_descriptor()->FindValueByNumber(code);
  return value != nullptr ? value->name() : std::to_string(static_cast<int>(code));
}

}  // namespace

Error fromServer(const Connection& connection, const Error& error) {
  return Error::format(ErrorKind::kInternal, "{} sent a reply this client cannot read: {}", connection.address().toString(),
                       error.message());
}

Connection::Impl::Impl(Address a, ConnectOptions o) : address(std::move(a)), options(std::move(o)) {}

Connection::Impl::~Impl() = default;

void Connection::Impl::closeLocked(std::string reason) {
  if (transport_) transport_->close();
  transport_.reset();
  if (open_) closed_because_ = std::move(reason);
  open_ = false;
  owner = false;
}

void Connection::Impl::close(bool say_goodbye) {
  const std::lock_guard lock(mutex_);
  if (!open_) return;
  if (say_goodbye) {
    wire::Request goodbye;
    goodbye.mutable_goodbye();
    (void)callLocked(goodbye, std::chrono::nanoseconds(0));
  }
  closeLocked("it was closed");
}

bool Connection::Impl::isOpen() {
  const std::lock_guard lock(mutex_);
  return open_;
}

Status Connection::Impl::handshake() {
  const std::lock_guard lock(mutex_);
  Result<std::unique_ptr<ClientTransport>> transport = ClientTransport::connect(address, options);
  if (!transport.ok()) return transport.error();
  transport_ = std::move(*transport);
  open_ = true;
  wire::Request request;
  wire::HelloRequest& hello = *request.mutable_hello();
  hello.set_protocol_major(kProtocolVersion.major);
  hello.set_protocol_minor(kProtocolVersion.minor);
  hello.set_client_name(options.client_name);
  hello.set_token(options.token);
  Result<wire::Reply> reply = callLocked(request, std::chrono::nanoseconds(0));
  if (!reply.ok()) {
    closeLocked("the handshake failed");
    return reply.error();
  }
  const wire::HelloReply& h = reply->hello();
  if (h.protocol_major() != kProtocolVersion.major) {
    closeLocked("another major protocol version");
    return Error::format(ErrorKind::kUnsupported,
                         "the server at {} speaks RLW protocol {}.{} and this client {}: major versions differ",
                         address.toString(), h.protocol_major(), h.protocol_minor(), kProtocolVersion.toString());
  }
  session.server_version = {h.protocol_major(), h.protocol_minor()};
  session.server_name = h.server_name();
  session.connection_id = h.connection_id();
  session.time_mode = h.time_mode() == wire::TIME_MODE_LOCKSTEP ? TimeMode::kLockstep : TimeMode::kRealtime;
  session.services = {h.services().robot(),  h.services().laser(),  h.services().clock(),
                      h.services().camera(), h.services().sensor(), h.services().cell_control()};
  session.heartbeat_timeout = std::chrono::milliseconds(h.heartbeat_timeout_ms());
  session.max_frame_bytes = static_cast<std::size_t>(h.max_frame_bytes());
  session.owner_at_connect = h.owner();
  return {};
}

Result<wire::Reply> Connection::Impl::call(wire::Request& request, std::chrono::nanoseconds extra) {
  const std::lock_guard lock(mutex_);
  return callLocked(request, extra);
}

Result<wire::Reply> Connection::Impl::callLocked(wire::Request& request, std::chrono::nanoseconds extra) {
  if (!open_ || !transport_) {
    return Error::format(ErrorKind::kDisconnected, "the connection to {} is closed: {}", address.toString(),
                         closed_because_);
  }
  request.set_id(next_id_++);
  std::string bytes;
  detail::appendFrame(request, bytes);
  const auto deadline =
      std::chrono::steady_clock::now() + options.call_timeout + std::chrono::duration_cast<std::chrono::steady_clock::duration>(extra);
  if (const Status written = transport_->write(bytes, deadline); !written.ok()) {
    closeLocked(std::string(written.error().message()));
    return written.error();
  }
  detail::FrameDecoder decoder(options.max_frame_bytes);
  wire::Reply reply;
  std::array<std::uint8_t, 64 * 1024> buffer;
  for (;;) {
    const detail::FrameDecoder::Outcome outcome = decoder.next(reply);
    if (outcome == detail::FrameDecoder::Outcome::kFrame) break;
    if (outcome != detail::FrameDecoder::Outcome::kNeedMore) {
      const Error e = Error::format(ErrorKind::kInternal, "{} sent a frame this client cannot read ({} bytes, at most {})",
                                    address.toString(), decoder.problemSize(), options.max_frame_bytes);
      closeLocked(std::string(e.message()));
      return e;
    }
    const Result<std::size_t> n = transport_->readSome(buffer, deadline);
    if (!n.ok()) {
      const Error e = n.error().kind() == ErrorKind::kTimeout
                          ? Error::format(ErrorKind::kTimeout, "{} did not answer {} in time; the connection is closed",
                                          address.toString(), callName(request))
                          : n.error();
      closeLocked(std::string(e.message()));
      return e;
    }
    decoder.append(std::span<const std::uint8_t>(buffer.data(), *n));
  }
  if (reply.result_case() == wire::Reply::kProtocolError) {
    const wire::ProtocolError& p = reply.protocol_error();
    closeLocked(fmt::format("the server closed it: {}", p.message()));
    if (p.code() == wire::PROTOCOL_ERROR_VERSION_MISMATCH) {
      return Error::format(ErrorKind::kUnsupported,
                           "the server at {} speaks RLW protocol {}.{} and this client {}: major versions differ",
                           address.toString(), p.server_protocol_major(), p.server_protocol_minor(),
                           kProtocolVersion.toString());
    }
    if (p.code() == wire::PROTOCOL_ERROR_NOT_AUTHENTICATED) {
      return Error::format(ErrorKind::kRefused, "the server at {} refused the connection: {}", address.toString(),
                           p.message());
    }
    return Error::format(ErrorKind::kDisconnected, "the server at {} closed the connection ({}): {}", address.toString(),
                         codeName(p.code()), p.message());
  }
  if (reply.id() != request.id()) {
    const Error e = Error::format(ErrorKind::kInternal, "{} answered request {} with the reply to request {}",
                                  address.toString(), request.id(), reply.id());
    closeLocked(std::string(e.message()));
    return e;
  }
  if (reply.result_case() == wire::Reply::kError) return detail::read(reply.error());
  if (static_cast<int>(reply.result_case()) != static_cast<int>(request.call_case())) {
    const Error e = Error::format(ErrorKind::kInternal, "{} answered {} with another call's reply", address.toString(),
                                  callName(request));
    closeLocked(std::string(e.message()));
    return e;
  }
  return reply;
}

// ---- Connection ---------------------------------------------------------------------------------

Connection::Connection(std::unique_ptr<Impl> impl) noexcept : impl_(std::move(impl)) {}

Connection::~Connection() { close(); }

Result<std::shared_ptr<Connection>> Connection::open(std::string_view address, const ConnectOptions& options) {
  Result<Address> parsed = Address::parse(address);
  if (!parsed.ok()) return parsed.error();
  std::shared_ptr<Connection> connection(new Connection(std::make_unique<Impl>(*parsed, options)));
  if (const Status s = connection->impl_->handshake(); !s.ok()) return s.error();
  if (options.role == Role::kOwner) {
    if (const Status s = connection->acquireOwnership(); !s.ok()) {
      connection->impl_->close(true);
      return s.error();
    }
  }
  return connection;
}

const SessionInfo& Connection::session() const noexcept { return impl_->session; }
const Address& Connection::address() const noexcept { return impl_->address; }

std::string Connection::describe() const {
  return fmt::format("{} ({}, connection {})", impl_->address.toString(), impl_->session.server_name,
                     impl_->session.connection_id);
}

Status Connection::acquireOwnership() {
  wire::Request request;
  request.mutable_acquire_ownership();
  const Result<wire::Reply> reply = impl_->call(request);
  if (!reply.ok()) return reply.error();
  impl_->owner = true;
  return {};
}

Status Connection::releaseOwnership() {
  wire::Request request;
  request.mutable_release_ownership();
  const Result<wire::Reply> reply = impl_->call(request);
  if (!reply.ok()) return reply.error();
  impl_->owner = false;
  return {};
}

bool Connection::ownsDevice() const noexcept { return impl_->owner; }

Result<std::int64_t> Connection::heartbeat() {
  wire::Request request;
  request.mutable_heartbeat();
  const Result<wire::Reply> reply = impl_->call(request);
  if (!reply.ok()) return reply.error();
  return reply->heartbeat().t_ns();
}

void Connection::close() { impl_->close(true); }

bool Connection::isOpen() const noexcept { return impl_->isOpen(); }

}  // namespace rlw::remote

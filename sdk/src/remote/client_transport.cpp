// client_transport.cpp — a client's TCP or TLS connection with deadlines (client_transport.hpp).
#include "client_transport.hpp"

#include <optional>

#include <asio.hpp>
#include <asio/ssl.hpp>
#include <fmt/format.h>

namespace rlw::remote {

using asio::ip::tcp;

struct ClientTransport::Impl {
  asio::io_context io;
  tcp::socket socket{io};
  std::optional<asio::ssl::context> tls;
  std::optional<asio::ssl::stream<tcp::socket&>> tls_stream;
  std::string where;

  // Starts an operation with a completion handler and runs the io_context until it completes or
  // the deadline passes; then it is cancelled and asio::error::timed_out returned.
  template <typename Start>
  std::pair<asio::error_code, std::size_t> runUntil(Deadline deadline, Start&& start) {
    bool done = false;
    asio::error_code result;
    std::size_t bytes = 0;
    start([&](const asio::error_code& ec, std::size_t n) {
      done = true;
      result = ec;
      bytes = n;
    });
    io.restart();
    while (!done && io.run_one_until(deadline) != 0) {
    }
    if (!done) {
      asio::error_code ignored;
      socket.cancel(ignored);
      io.restart();
      while (!done && io.run_one() != 0) {
      }
      return {asio::error::timed_out, bytes};
    }
    return {result, bytes};
  }

  Error failure(const asio::error_code& ec, std::string_view doing) const {
    if (ec == asio::error::timed_out) return Error::format(ErrorKind::kTimeout, "{} {}: no answer in time", doing, where);
    if (ec == asio::error::eof || ec == asio::error::connection_reset || ec == asio::ssl::error::stream_truncated) {
      return Error::format(ErrorKind::kDisconnected, "{} {}: the server closed the connection", doing, where);
    }
    return Error::format(ErrorKind::kDisconnected, "{} {}: {}", doing, where, ec.message());
  }
};

ClientTransport::ClientTransport(std::unique_ptr<Impl> impl) noexcept : impl_(std::move(impl)) {}
ClientTransport::~ClientTransport() { close(); }

Result<std::unique_ptr<ClientTransport>> ClientTransport::connect(const Address& address,
                                                                  const ConnectOptions& options) {
  auto impl = std::make_unique<Impl>();
  impl->where = address.toString();
  const Deadline deadline = std::chrono::steady_clock::now() + options.connect_timeout;
  tcp::resolver resolver(impl->io);
  tcp::resolver::results_type endpoints;
  {
    const auto [ec, n] = impl->runUntil(deadline, [&](auto done) {
      resolver.async_resolve(address.host, std::to_string(address.port),
                             [&endpoints, done](const asio::error_code& e, tcp::resolver::results_type r) {
                               endpoints = std::move(r);
                               done(e, 0);
                             });
    });
    (void)n;
    if (ec) {
      resolver.cancel();
      return Error::format(ec == asio::error::timed_out ? ErrorKind::kTimeout : ErrorKind::kDisconnected,
                           "cannot resolve {}: {}", impl->where, ec.message());
    }
  }
  {
    const auto [ec, n] = impl->runUntil(deadline, [&](auto done) {
      asio::async_connect(impl->socket, endpoints, [done](const asio::error_code& e, const tcp::endpoint&) { done(e, 0); });
    });
    (void)n;
    if (ec) {
      if (ec == asio::error::connection_refused) {
        return Error::format(ErrorKind::kDisconnected, "nothing listens at {} (connection refused)", impl->where);
      }
      return impl->failure(ec, "connecting to");
    }
  }
  asio::error_code ignored;
  impl->socket.set_option(tcp::no_delay(true), ignored);
  if (address.scheme == Address::Scheme::kTls) {
    try {
      impl->tls.emplace(asio::ssl::context::tls_client);
    } catch (const std::exception& e) {
      return Error::format(ErrorKind::kInternal, "cannot make a TLS context: {}", e.what());
    }
    asio::ssl::context& tls = *impl->tls;
    asio::error_code ec;
    tls.set_options(asio::ssl::context::default_workarounds | asio::ssl::context::no_sslv2 |
                        asio::ssl::context::no_sslv3 | asio::ssl::context::no_tlsv1 | asio::ssl::context::no_tlsv1_1,
                    ec);
    if (options.tls_verify) {
      tls.set_verify_mode(asio::ssl::verify_peer, ec);
      if (!options.tls_ca_file.empty()) {
        tls.load_verify_file(options.tls_ca_file, ec);
        if (ec) {
          return Error::format(ErrorKind::kIo, "cannot read the certificate file '{}': {}", options.tls_ca_file,
                               ec.message());
        }
      } else {
        tls.set_default_verify_paths(ec);
      }
    } else {
      tls.set_verify_mode(asio::ssl::verify_none, ec);
    }
    impl->tls_stream.emplace(impl->socket, tls);
    if (options.tls_verify) impl->tls_stream->set_verify_callback(asio::ssl::host_name_verification(address.host));
    // SNI (what SSL_set_tlsext_host_name does, without its C cast).
    SSL_ctrl(impl->tls_stream->native_handle(), SSL_CTRL_SET_TLSEXT_HOSTNAME, TLSEXT_NAMETYPE_host_name,
             const_cast<char*>(address.host.c_str()));
    const auto [hec, n] = impl->runUntil(deadline, [&](auto done) {
      impl->tls_stream->async_handshake(asio::ssl::stream_base::client, [done](const asio::error_code& e) { done(e, 0); });
    });
    (void)n;
    if (hec) {
      if (hec == asio::error::timed_out) return impl->failure(hec, "the TLS handshake with");
      return Error::format(ErrorKind::kRefused, "the TLS handshake with {} failed: {}", impl->where, hec.message());
    }
  }
  return std::unique_ptr<ClientTransport>(new ClientTransport(std::move(impl)));
}

Status ClientTransport::write(const std::string& bytes, Deadline deadline) {
  Impl& impl = *impl_;
  const auto [ec, n] = impl.runUntil(deadline, [&](auto done) {
    if (impl.tls_stream) {
      asio::async_write(*impl.tls_stream, asio::buffer(bytes), done);
    } else {
      asio::async_write(impl.socket, asio::buffer(bytes), done);
    }
  });
  (void)n;
  if (ec) return impl.failure(ec, "writing to");
  return {};
}

Result<std::size_t> ClientTransport::readSome(std::span<std::uint8_t> buffer, Deadline deadline) {
  Impl& impl = *impl_;
  const auto [ec, n] = impl.runUntil(deadline, [&](auto done) {
    if (impl.tls_stream) {
      impl.tls_stream->async_read_some(asio::buffer(buffer.data(), buffer.size()), done);
    } else {
      impl.socket.async_read_some(asio::buffer(buffer.data(), buffer.size()), done);
    }
  });
  if (ec) return impl.failure(ec, "reading from");
  return n;
}

void ClientTransport::close() noexcept {
  if (!impl_) return;
  asio::error_code ignored;
  impl_->socket.shutdown(tcp::socket::shutdown_both, ignored);
  impl_->socket.close(ignored);
}

}  // namespace rlw::remote

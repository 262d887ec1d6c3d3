// address.cpp — parsing "tcp://HOST:PORT" (rlw/remote/address.hpp).
#include "rlw/remote/address.hpp"

#include <charconv>

namespace rlw::remote {
namespace {

constexpr std::string_view kTcp = "tcp://";
constexpr std::string_view kTls = "tls://";

}  // namespace

bool Address::looksLikeAddress(std::string_view text) noexcept {
  return text.starts_with(kTcp) || text.starts_with(kTls);
}

Result<Address> Address::parse(std::string_view text) {
  Address a;
  std::string_view rest;
  if (text.starts_with(kTcp)) {
    rest = text.substr(kTcp.size());
  } else if (text.starts_with(kTls)) {
    a.scheme = Scheme::kTls;
    rest = text.substr(kTls.size());
  } else {
    return Error::format(ErrorKind::kInvalidArgument,
                         "'{}' is not a server address: write tcp://HOST:PORT (or tls://HOST:PORT)", text);
  }
  std::string_view host, port;
  if (rest.starts_with('[')) {  // [IPv6]:port
    const std::size_t close = rest.find(']');
    if (close == std::string_view::npos || close + 1 >= rest.size() || rest[close + 1] != ':') {
      return Error::format(ErrorKind::kInvalidArgument, "'{}': write an IPv6 address as tcp://[ADDRESS]:PORT", text);
    }
    host = rest.substr(1, close - 1);
    port = rest.substr(close + 2);
  } else {
    const std::size_t colon = rest.rfind(':');
    if (colon == std::string_view::npos) {
      return Error::format(ErrorKind::kInvalidArgument, "'{}' has no port: write tcp://HOST:PORT", text);
    }
    host = rest.substr(0, colon);
    port = rest.substr(colon + 1);
  }
  if (host.empty()) return Error::format(ErrorKind::kInvalidArgument, "'{}' has no host", text);
  unsigned value = 0;
  const auto [end, ec] = std::from_chars(port.data(), port.data() + port.size(), value);
  if (ec != std::errc{} || end != port.data() + port.size() || value == 0 || value > 65535) {
    return Error::format(ErrorKind::kInvalidArgument, "'{}': the port must be a number from 1 to 65535", text);
  }
  a.host = std::string(host);
  a.port = static_cast<std::uint16_t>(value);
  return a;
}

std::string Address::toString() const {
  const bool v6 = host.find(':') != std::string::npos;
  return std::string(scheme == Scheme::kTls ? kTls : kTcp) + (v6 ? "[" + host + "]" : host) + ":" +
         std::to_string(port);
}

}  // namespace rlw::remote

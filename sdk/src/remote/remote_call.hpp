// remote_call.hpp — the few lines every Remote* call shares: one request on the connection, its
// reply or error (connection_impl.hpp).
#pragma once

#include <chrono>

#include "connection_impl.hpp"
#include "wire_convert.hpp"

namespace rlw::remote::detail {

inline Result<wire::Reply> call(Connection& connection, wire::Request& request,
                                std::chrono::nanoseconds extra = std::chrono::nanoseconds(0)) {
  return connection.impl().call(request, extra);
}

/// A call whose reply carries nothing.
inline Status callStatus(Connection& connection, wire::Request& request) {
  const Result<wire::Reply> reply = call(connection, request);
  if (!reply.ok()) return reply.error();
  return {};
}

/// A value read from a reply: the read's error is the server's fault (kInternal).
inline Status fromReply(const Connection& connection, const Status& read) {
  if (read.ok()) return read;
  return fromServer(connection, read.error());
}

}  // namespace rlw::remote::detail

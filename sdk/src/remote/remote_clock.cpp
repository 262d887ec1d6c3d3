// remote_clock.cpp — IClock over the RLW wire protocol (rlw/remote/remote_clock.hpp).
#include "rlw/remote/remote_clock.hpp"

#include "remote_call.hpp"

namespace rlw::remote {

using namespace detail;

RemoteClock::RemoteClock(std::shared_ptr<Connection> connection) noexcept : connection_(std::move(connection)) {}

Nanoseconds RemoteClock::now() {
  wire::Request rq;
  rq.mutable_clock_now();
  const Result<wire::Reply> reply = call(*connection_, rq);
  if (reply.ok()) last_now_ns_ = reply->clock_now().t_ns();
  return last_now_ns_;
}

Status RemoteClock::sleepUntil(Nanoseconds t_ns) {
  wire::Request rq;
  rq.mutable_clock_sleep_until()->set_t_ns(t_ns);
  // The reply comes once the controller time has reached t_ns: the wait is allowed on top of the
  // call timeout (in lockstep it is mostly far shorter).
  const Nanoseconds last = last_now_ns_;
  const Nanoseconds wait = t_ns > last && t_ns - last < 3'600'000'000'000 ? t_ns - last : 0;
  const Result<wire::Reply> reply = call(*connection_, rq, std::chrono::nanoseconds(wait));
  if (!reply.ok()) return reply.error();
  last_now_ns_ = reply->clock_sleep_until().t_ns();
  return {};
}

}  // namespace rlw::remote

// remote_sensor.cpp — ISensor over the RLW wire protocol (rlw/remote/remote_sensor.hpp).
#include "rlw/remote/remote_sensor.hpp"

#include <algorithm>
#include <limits>

#include "remote_call.hpp"

namespace rlw::remote {

using namespace detail;

RemoteSensor::RemoteSensor(std::shared_ptr<Connection> connection) noexcept : connection_(std::move(connection)) {}

Result<std::unique_ptr<RemoteSensor>> RemoteSensor::connect(std::string_view address, const ConnectOptions& options) {
  ConnectOptions first = options;
  first.role = Role::kObserver;  // the service is checked before ownership is asked for
  Result<std::shared_ptr<Connection>> connection = Connection::open(address, first);
  if (!connection.ok()) return connection.error();
  if (!(*connection)->session().services.sensor) {
    return Error::format(ErrorKind::kUnsupported, "{} offers no sensor; it offers: {}", (*connection)->describe(),
                         (*connection)->session().services.describe());
  }
  if (options.role == Role::kOwner) {
    if (const Status owned = (*connection)->acquireOwnership(); !owned.ok()) return owned.error();
  }
  return std::make_unique<RemoteSensor>(std::move(*connection));
}

Result<SensorInfo> RemoteSensor::info() {
  wire::Request rq;
  rq.mutable_sensor_info();
  const Result<wire::Reply> reply = call(*connection_, rq);
  if (!reply.ok()) return reply.error();
  SensorInfo info;
  read(reply->sensor_info().info(), info);
  return info;
}

Status RemoteSensor::start(SensorMode mode) {
  wire::Request rq;
  rq.mutable_sensor_start()->set_mode(toWire(mode));
  return callStatus(*connection_, rq);
}

Status RemoteSensor::stop() {
  wire::Request rq;
  rq.mutable_sensor_stop();
  return callStatus(*connection_, rq);
}

Result<std::size_t> RemoteSensor::drainResults(std::span<SensorResult> out) {
  if (out.empty()) return std::size_t{0};
  wire::Request rq;
  rq.mutable_sensor_drain_results()->set_max_results(
      static_cast<std::uint32_t>(std::min<std::size_t>(out.size(), std::numeric_limits<std::uint32_t>::max())));
  const Result<wire::Reply> reply = call(*connection_, rq);
  if (!reply.ok()) return reply.error();
  const auto& results = reply->sensor_drain_results().results();
  if (static_cast<std::size_t>(results.size()) > out.size()) {
    return fromServer(*connection_, Error::format(ErrorKind::kInvalidArgument, "{} results where {} were asked for",
                                                  results.size(), out.size()));
  }
  for (int i = 0; i < results.size(); ++i) {
    if (const Status s = fromReply(*connection_, read(results.Get(i), out[static_cast<std::size_t>(i)], "results"));
        !s.ok()) {
      return s.error();
    }
  }
  return static_cast<std::size_t>(results.size());
}

}  // namespace rlw::remote

// remote_laser.cpp — ILaser over the RLW wire protocol (rlw/remote/remote_laser.hpp).
#include "rlw/remote/remote_laser.hpp"

#include "remote_call.hpp"

namespace rlw::remote {

using namespace detail;

RemoteLaser::RemoteLaser(std::shared_ptr<Connection> connection) noexcept : connection_(std::move(connection)) {}

Result<LaserStatus> RemoteLaser::status() {
  wire::Request rq;
  rq.mutable_laser_status();
  const Result<wire::Reply> reply = call(*connection_, rq);
  if (!reply.ok()) return reply.error();
  LaserStatus status;
  read(reply->laser_status().status(), status);
  return status;
}

Status RemoteLaser::selectStation(int station) {
  wire::Request rq;
  rq.mutable_laser_select_station()->set_station(station);
  return callStatus(*connection_, rq);
}

Status RemoteLaser::setPilot(bool on) {
  wire::Request rq;
  rq.mutable_laser_set_pilot()->set_on(on);
  return callStatus(*connection_, rq);
}

Status RemoteLaser::setPower(double watts) {
  wire::Request rq;
  rq.mutable_laser_set_power()->set_watts(watts);
  return callStatus(*connection_, rq);
}

Status RemoteLaser::fire(bool on) {
  wire::Request rq;
  rq.mutable_laser_fire()->set_on(on);
  return callStatus(*connection_, rq);
}

}  // namespace rlw::remote

// remote_cell_control.cpp — the controls of a test cell over the RLW wire protocol
// (rlw/remote/remote_cell_control.hpp).
#include "rlw/remote/remote_cell_control.hpp"

#include "remote_call.hpp"

namespace rlw::remote {

using namespace detail;

RemoteCellControl::RemoteCellControl(std::shared_ptr<Connection> connection) noexcept
    : connection_(std::move(connection)) {}

bool RemoteCellControl::offered() const noexcept { return connection_->session().services.cell_control; }

Status RemoteCellControl::reset(const CellSetup& setup) {
  wire::Request rq;
  wire::CellResetRequest& m = *rq.mutable_cell_reset();
  m.set_has_delay_ms(setup.delay_ms.has_value());
  m.set_delay_ms(setup.delay_ms.value_or(0.0));
  m.set_loss_fraction(setup.loss_fraction);
  return callStatus(*connection_, rq);
}

Status RemoteCellControl::pressEmergencyStop() {
  wire::Request rq;
  rq.mutable_cell_press_emergency_stop();
  return callStatus(*connection_, rq);
}

Result<std::optional<Nanoseconds>> RemoteCellControl::trueDelayNs() {
  wire::Request rq;
  rq.mutable_cell_true_delay();
  const Result<wire::Reply> reply = call(*connection_, rq);
  if (!reply.ok()) return reply.error();
  if (!reply->cell_true_delay().known()) return std::optional<Nanoseconds>();
  return std::optional<Nanoseconds>(reply->cell_true_delay().delay_ns());
}

Result<std::optional<TrueAcquisition>> RemoteCellControl::trueAcquisition(std::uint64_t index) {
  wire::Request rq;
  rq.mutable_cell_true_acquisition()->set_index(index);
  const Result<wire::Reply> reply = call(*connection_, rq);
  if (!reply.ok()) return reply.error();
  const wire::CellTrueAcquisitionReply& a = reply->cell_true_acquisition();
  if (!a.found()) return std::optional<TrueAcquisition>();
  TrueAcquisition out;
  out.t_acquisition_ns = a.t_acquisition_ns();
  read(a.ideal_features(), out.ideal_features);
  return std::optional<TrueAcquisition>(out);
}

Result<std::uint64_t> RemoteCellControl::trueResultsLost() {
  wire::Request rq;
  rq.mutable_cell_true_results_lost();
  const Result<wire::Reply> reply = call(*connection_, rq);
  if (!reply.ok()) return reply.error();
  return reply->cell_true_results_lost().lost();
}

Result<SeamStart> RemoteCellControl::seamStart() {
  wire::Request rq;
  rq.mutable_cell_seam_start();
  const Result<wire::Reply> reply = call(*connection_, rq);
  if (!reply.ok()) return reply.error();
  SeamStart out;
  if (const Status s = fromReply(*connection_, read(reply->cell_seam_start().sensor_tool(), out.sensor_tool, "sensor_tool"));
      !s.ok()) {
    return s.error();
  }
  if (const Status s = fromReply(*connection_, read(reply->cell_seam_start().t_b_s_start(), out.T_B_S_start, "T_B_S_start"));
      !s.ok()) {
    return s.error();
  }
  return out;
}

}  // namespace rlw::remote

// remote_cell_control.cpp — the controls of a test cell over the RLW wire protocol
// (rlw/remote/remote_cell_control.hpp).
#include "rlw/remote/remote_cell_control.hpp"

#include <fmt/format.h>

#include "remote_call.hpp"
#include "test_cell_convert.hpp"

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

Status RemoteCellControl::needsMinorVersion(std::uint32_t minor, std::string_view call) const {
  const ProtocolVersion& v = connection_->session().server_version;
  if (v.major == 1 && v.minor < minor) {
    return Error::format(ErrorKind::kUnsupported, "{} speaks RLW protocol {}: {} needs 1.{}",
                         connection_->describe(), v.toString(), call, minor);
  }
  return {};
}

Status RemoteCellControl::resetForCalibration(const CalibrationCellConditions& setup) {
  if (const Status s = needsMinorVersion(1, "a calibration cell"); !s.ok()) return s;
  wire::Request rq;
  wire::CellResetCalibrationRequest& m = *rq.mutable_cell_reset_calibration();
  m.set_robot_errors(toWire(setup.robot_errors));
  m.set_seed(setup.seed);
  return callStatus(*connection_, rq);
}

Result<CalibrationCellKnowledge> RemoteCellControl::calibrationCell() {
  if (const Status s = needsMinorVersion(1, "a calibration cell"); !s.ok()) return s.error();
  wire::Request rq;
  rq.mutable_cell_calibration_setup();
  const Result<wire::Reply> reply = call(*connection_, rq);
  if (!reply.ok()) return reply.error();
  const wire::CellCalibrationSetupReply& r = reply->cell_calibration_setup();
  CalibrationCellKnowledge out;
  if (const Status s = fromReply(*connection_, read(r.setup(), out.setup, "setup")); !s.ok()) return s.error();
  const std::pair<bool, const wire::Pose*> truth[] = {{r.truth().has_t_n_l(), &r.truth().t_n_l()},
                                                      {r.truth().has_t_n_s(), &r.truth().t_n_s()},
                                                      {r.truth().has_t_l_s(), &r.truth().t_l_s()}};
  std::optional<Pose>* into[] = {&out.T_N_L, &out.T_N_S, &out.T_L_S};
  const char* names[] = {"truth.T_N_L", "truth.T_N_S", "truth.T_L_S"};
  for (std::size_t i = 0; i < 3; ++i) {
    if (!truth[i].first) continue;
    Pose pose;
    if (const Status s = fromReply(*connection_, read(*truth[i].second, pose, names[i])); !s.ok()) return s.error();
    *into[i] = pose;
  }
  out.key = r.cell_key();
  return out;
}

Status RemoteCellControl::resetForTracking(const TrackingCellConditions& setup) {
  if (const Status s = needsMinorVersion(1, "a tracking cell"); !s.ok()) return s;
  wire::Request rq;
  wire::CellResetTrackingRequest& m = *rq.mutable_cell_reset_tracking();
  m.set_seam(toWire(setup.seam));
  m.set_robot_errors(toWire(setup.robot_errors));
  m.set_compensate(setup.compensate);
  m.set_reorder_fraction(setup.reorder_fraction);
  m.set_loss_fraction(setup.loss_fraction);
  return callStatus(*connection_, rq);
}

Result<TrackingCellKnowledge> RemoteCellControl::trackingCell() {
  if (const Status s = needsMinorVersion(1, "a tracking cell"); !s.ok()) return s.error();
  wire::Request rq;
  rq.mutable_cell_tracking_job();
  const Result<wire::Reply> reply = call(*connection_, rq);
  if (!reply.ok()) return reply.error();
  const wire::CellTrackingJobReply& r = reply->cell_tracking_job();
  TrackingCellKnowledge out;
  if (const Status s = fromReply(*connection_, read(r.job(), out.job, "job")); !s.ok()) return s.error();
  if (const Status s = fromReply(*connection_, read(r.reference_config(), out.reference_config, "reference_config"));
      !s.ok()) {
    return s.error();
  }
  if (r.has_true_seam()) {
    Result<SeamModel> seam = read(r.true_seam(), "true_seam");
    if (!seam.ok()) return fromReply(*connection_, seam.error()).error();
    out.true_seam = std::move(*seam);
  }
  return out;
}

Result<std::vector<FocalSample>> RemoteCellControl::trueFocalPoints() {
  if (const Status s = needsMinorVersion(1, "the truth of a tracking cell"); !s.ok()) return s.error();
  std::vector<FocalSample> out;
  for (;;) {
    wire::Request rq;
    rq.mutable_cell_true_focal_points()->set_from(out.size());
    const Result<wire::Reply> reply = call(*connection_, rq);
    if (!reply.ok()) return reply.error();
    const wire::CellTrueFocalPointsReply& r = reply->cell_true_focal_points();
    for (const wire::FocalSample& w : r.samples()) read(w, out.emplace_back());
    if (out.size() >= r.total()) break;
    if (r.samples().empty()) {
      return fromReply(*connection_, Error::format(ErrorKind::kInvalidArgument,
                                                   "the server says {} focal samples and sends none after {}",
                                                   r.total(), out.size())).error();
    }
  }
  return out;
}

Result<Nanoseconds> RemoteCellControl::followWorld(const WorldStep& step) {
  if (const Status s = needsMinorVersion(2, "the world of a split cell"); !s.ok()) return s.error();
  if (step.cycles.size() > WorldStep::kMaxCycles) {
    return Error::format(ErrorKind::kInvalidArgument, "a world step of {} cycles: at most {} are sent at once",
                         step.cycles.size(), WorldStep::kMaxCycles);
  }
  wire::Request rq;
  write(step, *rq.mutable_cell_follow_world());
  const Result<wire::Reply> reply = call(*connection_, rq);
  if (!reply.ok()) return reply.error();
  return Nanoseconds{reply->cell_follow_world().t_ns()};
}

}  // namespace rlw::remote

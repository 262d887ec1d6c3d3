// calibration_file.cpp — the calibration file through protobuf and its JSON mapping
// (rlw/calibration/calibration_file.hpp).
#include "rlw/calibration/calibration_file.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

#include <google/protobuf/util/json_util.h>

#include "rlw/calibration.pb.h"
#include "rlw/core/units.hpp"

namespace rlw {
namespace {

void putPose(const Pose& pose, google::protobuf::RepeatedField<double>* out) {
  const EulerXyz e = pose.eulerXyz();
  for (const double v : {pose.position().x(), pose.position().y(), pose.position().z(), radToDeg(e.rx),
                         radToDeg(e.ry), radToDeg(e.rz)}) {
    out->Add(v);
  }
}

Result<Pose> getPose(const google::protobuf::RepeatedField<double>& values, std::string_view field) {
  if (values.size() != 6) {
    return Error::format(ErrorKind::kInvalidArgument, "calibration file: {} has {} values; give [x, y, z mm, rx, ry, rz deg]",
                         field, values.size());
  }
  for (const double v : values) {
    if (!std::isfinite(v)) {
      return Error::format(ErrorKind::kInvalidArgument, "calibration file: {} holds a value that is not finite", field);
    }
  }
  return Pose::fromXyzEulerDeg(values[0], values[1], values[2], values[3], values[4], values[5]);
}

template <typename E, std::size_t N>
Result<E> enumFromName(std::string_view name, const E (&all)[N], std::string_view what) {
  std::string allowed;
  for (const E e : all) {
    if (toString(e) == name) return e;
    allowed += (allowed.empty() ? "" : ", ") + std::string(toString(e));
  }
  return Error::format(ErrorKind::kInvalidArgument, "calibration file: unknown {} '{}'; allowed: {}", what, name, allowed);
}

constexpr CalibrationProcedure kProcedures[] = {CalibrationProcedure::kLaserTool, CalibrationProcedure::kSensorTool,
                                                CalibrationProcedure::kCombined};
constexpr CalibrationStep kSteps[] = {CalibrationStep::kSetup,       CalibrationStep::kOrientation,
                                      CalibrationStep::kFocusNormal, CalibrationStep::kPosition,
                                      CalibrationStep::kFocalOffset, CalibrationStep::kSensorPoses,
                                      CalibrationStep::kHandEye,     CalibrationStep::kCombinedMeasure};
constexpr CalibrationFailure kFailures[] = {
    CalibrationFailure::kInvalidConfig, CalibrationFailure::kCancelled,     CalibrationFailure::kDevice,
    CalibrationFailure::kObjectNotInView, CalibrationFailure::kSpotNotFound, CalibrationFailure::kLineNotFound,
    CalibrationFailure::kDegenerate,    CalibrationFailure::kNoConvergence};
constexpr ErrorKind kKinds[] = {ErrorKind::kInvalidArgument, ErrorKind::kUnreachable, ErrorKind::kJointLimit,
                                ErrorKind::kSingular,        ErrorKind::kRefused,     ErrorKind::kUnsupported,
                                ErrorKind::kTimeout,         ErrorKind::kDisconnected, ErrorKind::kNotFound,
                                ErrorKind::kIo,              ErrorKind::kParse,       ErrorKind::kInternal};

proto::ToolCalibration toProto(const CalibrationRecord& record) {
  const CalibrationResult& r = record.result;
  proto::ToolCalibration m;
  m.set_procedure(std::string(toString(r.procedure)));
  m.set_implementation(r.implementation);
  m.set_date(record.date);
  m.set_transform(std::string(transformName(r.procedure)));
  putPose(r.nominal, m.mutable_nominal_mm_deg());
  putPose(r.estimate, m.mutable_estimate_mm_deg());
  m.set_converged(r.converged);
  for (const CalibrationIteration& it : r.iterations) {
    proto::CalibrationIteration* out = m.add_iterations();
    out->set_step(std::string(toString(it.step)));
    out->set_iteration(it.iteration);
    out->set_correction_mm(it.correction_mm);
    out->set_correction_deg(radToDeg(it.correction_rad));
    out->set_residual(it.residual);
    out->set_residual_unit(it.residual_unit);
  }
  for (const CalibrationResidual& res : r.residuals) {
    proto::CalibrationResidual* out = m.add_residuals();
    out->set_name(res.name);
    out->set_value(res.value);
    out->set_threshold(res.threshold);
  }
  if (r.camera) {
    proto::CoaxialCamera* c = m.mutable_camera();
    c->set_c_x_px_per_mm(r.camera->c_x_px_per_mm);
    c->set_c_y_px_per_mm(r.camera->c_y_px_per_mm);
    c->set_phi_deg(radToDeg(r.camera->phi_rad));
    c->set_axis_u_px(r.camera->axis_u_px);
    c->set_axis_v_px(r.camera->axis_v_px);
    c->set_v_sign(r.camera->v_sign);
  }
  if (r.focal_offset_mm) m.set_focal_offset_mm(*r.focal_offset_mm);
  if (r.error) {
    proto::CalibrationFailure* e = m.mutable_error();
    e->set_step(std::string(toString(r.error->step)));
    e->set_failure(std::string(toString(r.error->failure)));
    e->set_kind(std::string(toString(r.error->detail.kind())));
    e->set_message(std::string(r.error->detail.message()));
  }
  for (const CalibrationPoseRecord& p : r.poses) {
    proto::CalibrationPose* out = m.add_poses();
    putPose(p.T_B_N, out->mutable_t_b_n_mm_deg());
    putPose(p.T_S_E, out->mutable_t_s_e_mm_deg());
  }
  return m;
}

Result<CalibrationRecord> fromProto(const proto::ToolCalibration& m) {
  CalibrationRecord record;
  CalibrationResult& r = record.result;
  const Result<CalibrationProcedure> procedure = enumFromName(m.procedure(), kProcedures, "procedure");
  if (!procedure.ok()) return procedure.error();
  r.procedure = *procedure;
  if (!m.transform().empty() && m.transform() != transformName(r.procedure)) {
    return Error::format(ErrorKind::kInvalidArgument, "calibration file: a {} calibration finds {}, not {}",
                         m.procedure(), transformName(r.procedure), m.transform());
  }
  r.implementation = m.implementation();
  record.date = m.date();
  const Result<Pose> nominal = getPose(m.nominal_mm_deg(), "nominal_mm_deg");
  if (!nominal.ok()) return nominal.error();
  const Result<Pose> estimate = getPose(m.estimate_mm_deg(), "estimate_mm_deg");
  if (!estimate.ok()) return estimate.error();
  r.nominal = *nominal;
  r.estimate = *estimate;
  r.converged = m.converged();
  for (const proto::CalibrationIteration& it : m.iterations()) {
    const Result<CalibrationStep> step = enumFromName(it.step(), kSteps, "step");
    if (!step.ok()) return step.error();
    r.iterations.push_back({*step, it.iteration(), it.correction_mm(), degToRad(it.correction_deg()), it.residual(),
                            it.residual_unit()});
  }
  for (const proto::CalibrationResidual& res : m.residuals()) r.residuals.push_back({res.name(), res.value(), res.threshold()});
  if (m.has_camera()) {
    const proto::CoaxialCamera& c = m.camera();
    if (!(c.c_x_px_per_mm() > 0.0 && c.c_y_px_per_mm() > 0.0) || std::abs(std::abs(c.v_sign()) - 1.0) > 0.0) {
      return Error(ErrorKind::kInvalidArgument,
                   "calibration file: camera needs positive c_x_px_per_mm and c_y_px_per_mm and a v_sign of 1 or -1");
    }
    r.camera = CoaxialCameraModel{c.c_x_px_per_mm(), c.c_y_px_per_mm(), degToRad(c.phi_deg()), c.axis_u_px(),
                                  c.axis_v_px(), c.v_sign()};
  }
  if (m.has_focal_offset_mm()) r.focal_offset_mm = m.focal_offset_mm();
  if (m.has_error()) {
    const Result<CalibrationStep> step = enumFromName(m.error().step(), kSteps, "error step");
    if (!step.ok()) return step.error();
    const Result<CalibrationFailure> failure = enumFromName(m.error().failure(), kFailures, "failure");
    if (!failure.ok()) return failure.error();
    const Result<ErrorKind> kind = enumFromName(m.error().kind(), kKinds, "error kind");
    if (!kind.ok()) return kind.error();
    r.error = CalibrationError{*step, *failure, Error(*kind, m.error().message())};
  }
  for (const proto::CalibrationPose& p : m.poses()) {
    const Result<Pose> T_B_N = getPose(p.t_b_n_mm_deg(), "poses.T_B_N_mm_deg");
    if (!T_B_N.ok()) return T_B_N.error();
    const Result<Pose> T_S_E = getPose(p.t_s_e_mm_deg(), "poses.T_S_E_mm_deg");
    if (!T_S_E.ok()) return T_S_E.error();
    r.poses.push_back({*T_B_N, *T_S_E});
  }
  return record;
}

}  // namespace

std::string calibrationToJson(const CalibrationRecord& record) {
  google::protobuf::util::JsonPrintOptions options;
  options.preserve_proto_field_names = true;
  options.always_print_primitive_fields = true;
  std::string json;
  const auto status = google::protobuf::util::MessageToJsonString(toProto(record), &json, options);
  (void)status;  // printing a well-formed message cannot fail
  return json;
}

Result<CalibrationRecord> calibrationFromJson(std::string_view json) {
  proto::ToolCalibration message;
  google::protobuf::util::JsonParseOptions options;
  options.ignore_unknown_fields = false;
  const auto status = google::protobuf::util::JsonStringToMessage(
      google::protobuf::StringPiece(json.data(), json.size()), &message, options);
  if (!status.ok()) {
    return Error::format(ErrorKind::kParse, "calibration file is not valid: {}", std::string(status.message()));
  }
  return fromProto(message);
}

std::string calibrationToBinary(const CalibrationRecord& record) { return toProto(record).SerializeAsString(); }

Result<CalibrationRecord> calibrationFromBinary(std::string_view bytes) {
  proto::ToolCalibration message;
  if (!message.ParseFromArray(bytes.data(), static_cast<int>(bytes.size()))) {
    return Error(ErrorKind::kParse, "calibration message is not a valid ToolCalibration");
  }
  return fromProto(message);
}

Result<CalibrationRecord> readCalibrationFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) return Error::format(ErrorKind::kIo, "cannot open calibration file '{}'", path);
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) return Error::format(ErrorKind::kIo, "cannot read calibration file '{}'", path);
  return calibrationFromJson(text.str());
}

Status writeCalibrationFile(const std::string& path, const CalibrationRecord& record) {
  const std::string temporary = path + ".tmp";
  {
    std::ofstream out(temporary, std::ios::trunc);
    if (!out) return Error::format(ErrorKind::kIo, "cannot write '{}': {}", temporary, std::strerror(errno));
    out << calibrationToJson(record) << '\n';
    out.flush();
    if (!out) {
      std::remove(temporary.c_str());
      return Error::format(ErrorKind::kIo, "cannot write '{}': {}", temporary, std::strerror(errno));
    }
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    const int why = errno;
    std::remove(temporary.c_str());
    return Error::format(ErrorKind::kIo, "cannot replace '{}': {}", path, std::strerror(why));
  }
  return {};
}

}  // namespace rlw

// wire_convert.cpp — the value types to and from the protocol's messages (wire_convert.hpp).
#include "wire_convert.hpp"

#include <cmath>

namespace rlw::remote::detail {
namespace {

// A pose's quaternion crosses the wire as it is; one that is not of unit length did not come from
// a Pose.
constexpr double kUnitTolerance = 1e-9;

Status invalid(std::string_view what, std::string_view problem) {
  return Error::format(ErrorKind::kInvalidArgument, "{} {}", what, problem);
}

void writeAmounts(const FeatureAmounts& in, wire::FeatureAmounts& out) {
  out.set_sx_mm(in.sx_mm);
  out.set_sy_mm(in.sy_mm);
  out.set_sz_mm(in.sz_mm);
  out.set_srx_rad(in.srx_rad);
}

FeatureAmounts readAmounts(const wire::FeatureAmounts& in) {
  return {in.sx_mm(), in.sy_mm(), in.sz_mm(), in.srx_rad()};
}

wire::StopReason toWire(StopReason reason) {
  switch (reason) {
    case StopReason::kNone: return wire::STOP_REASON_NONE;
    case StopReason::kCompleted: return wire::STOP_REASON_COMPLETED;
    case StopReason::kStopRequested: return wire::STOP_REASON_STOP_REQUESTED;
    case StopReason::kEmergencyStop: return wire::STOP_REASON_EMERGENCY_STOP;
    case StopReason::kPowerLost: return wire::STOP_REASON_POWER_LOST;
    case StopReason::kMotionError: return wire::STOP_REASON_MOTION_ERROR;
  }
  return wire::STOP_REASON_NONE;
}

Status readStopReason(int in, StopReason& out, std::string_view what) {
  switch (in) {
    case wire::STOP_REASON_NONE: out = StopReason::kNone; return {};
    case wire::STOP_REASON_COMPLETED: out = StopReason::kCompleted; return {};
    case wire::STOP_REASON_STOP_REQUESTED: out = StopReason::kStopRequested; return {};
    case wire::STOP_REASON_EMERGENCY_STOP: out = StopReason::kEmergencyStop; return {};
    case wire::STOP_REASON_POWER_LOST: out = StopReason::kPowerLost; return {};
    case wire::STOP_REASON_MOTION_ERROR: out = StopReason::kMotionError; return {};
    default: break;
  }
  return Error::format(ErrorKind::kInvalidArgument, "{} is {}: not a stop reason (0 … 5)", what, in);
}


}  // namespace

void writeVector(const Eigen::Vector3d& in, wire::Vector3& out) {
  out.set_x(in.x());
  out.set_y(in.y());
  out.set_z(in.z());
}

Eigen::Vector3d readVector(const wire::Vector3& in) { return {in.x(), in.y(), in.z()}; }

std::string child(std::string_view what, std::string_view name) {
  std::string out(what);
  out += '.';
  out += name;
  return out;
}

wire::ErrorKind toWire(ErrorKind kind) noexcept {
  switch (kind) {
    case ErrorKind::kInvalidArgument: return wire::ERROR_KIND_INVALID_ARGUMENT;
    case ErrorKind::kUnreachable: return wire::ERROR_KIND_UNREACHABLE;
    case ErrorKind::kJointLimit: return wire::ERROR_KIND_JOINT_LIMIT;
    case ErrorKind::kSingular: return wire::ERROR_KIND_SINGULAR;
    case ErrorKind::kRefused: return wire::ERROR_KIND_REFUSED;
    case ErrorKind::kUnsupported: return wire::ERROR_KIND_UNSUPPORTED;
    case ErrorKind::kTimeout: return wire::ERROR_KIND_TIMEOUT;
    case ErrorKind::kDisconnected: return wire::ERROR_KIND_DISCONNECTED;
    case ErrorKind::kNotFound: return wire::ERROR_KIND_NOT_FOUND;
    case ErrorKind::kIo: return wire::ERROR_KIND_IO;
    case ErrorKind::kParse: return wire::ERROR_KIND_PARSE;
    case ErrorKind::kInconclusive: return wire::ERROR_KIND_INCONCLUSIVE;
    case ErrorKind::kInternal: return wire::ERROR_KIND_INTERNAL;
  }
  return wire::ERROR_KIND_INTERNAL;
}

ErrorKind fromWire(wire::ErrorKind kind) noexcept {
  switch (kind) {
    case wire::ERROR_KIND_INVALID_ARGUMENT: return ErrorKind::kInvalidArgument;
    case wire::ERROR_KIND_UNREACHABLE: return ErrorKind::kUnreachable;
    case wire::ERROR_KIND_JOINT_LIMIT: return ErrorKind::kJointLimit;
    case wire::ERROR_KIND_SINGULAR: return ErrorKind::kSingular;
    case wire::ERROR_KIND_REFUSED: return ErrorKind::kRefused;
    case wire::ERROR_KIND_UNSUPPORTED: return ErrorKind::kUnsupported;
    case wire::ERROR_KIND_TIMEOUT: return ErrorKind::kTimeout;
    case wire::ERROR_KIND_DISCONNECTED: return ErrorKind::kDisconnected;
    case wire::ERROR_KIND_NOT_FOUND: return ErrorKind::kNotFound;
    case wire::ERROR_KIND_IO: return ErrorKind::kIo;
    case wire::ERROR_KIND_PARSE: return ErrorKind::kParse;
    case wire::ERROR_KIND_INCONCLUSIVE: return ErrorKind::kInconclusive;
    case wire::ERROR_KIND_INTERNAL: return ErrorKind::kInternal;
    default: break;
  }
  return ErrorKind::kInternal;
}

void write(const Error& in, wire::Error& out) {
  out.set_kind(toWire(in.kind()));
  out.set_message(std::string(in.message()));
}

Error read(const wire::Error& in) {
  const ErrorKind kind = fromWire(in.kind());
  if (kind == ErrorKind::kInternal && in.kind() != wire::ERROR_KIND_INTERNAL) {
    return Error::format(ErrorKind::kInternal, "error of unknown kind {}: {}", static_cast<int>(in.kind()),
                         in.message());
  }
  return Error(kind, in.message());
}

void write(const JointVector& in, WireDoubles& out) {
  out.Resize(kJointCount, 0.0);
  for (int j = 0; j < kJointCount; ++j) out.Set(j, in[j]);
}

void write(const Pose& in, wire::Pose& out) {
  writeVector(in.position(), *out.mutable_position_mm());
  wire::Quaternion& q = *out.mutable_orientation();
  q.set_x(in.orientation().x());
  q.set_y(in.orientation().y());
  q.set_z(in.orientation().z());
  q.set_w(in.orientation().w());
}

void write(const Tool& in, wire::Tool& out) {
  out.set_name(in.name);
  write(in.T_N_T, *out.mutable_t_n_t());
}

void write(const Frame& in, wire::Frame& out) {
  out.set_name(in.name);
  write(in.T_B_F, *out.mutable_t_b_f());
}

void write(const MotionDescriptor& in, wire::MotionDescriptor& out) {
  out.set_linear_velocity_mm_s(in.linear_velocity_mm_s);
  out.set_linear_acceleration_mm_s2(in.linear_acceleration_mm_s2);
  out.set_linear_deceleration_mm_s2(in.linear_deceleration_mm_s2);
  out.set_angular_velocity_rad_s(in.angular_velocity_rad_s);
  out.set_angular_acceleration_rad_s2(in.angular_acceleration_rad_s2);
  out.set_angular_deceleration_rad_s2(in.angular_deceleration_rad_s2);
}

void write(const PathPoint& in, wire::PathPoint& out) {
  write(in.T_F_T, *out.mutable_t_f_t());
  write(in.motion, *out.mutable_motion());
  wire::Equipment& e = *out.mutable_equipment();
  e.set_laser_on(in.equipment.laser_on);
  e.set_laser_power_w(in.equipment.laser_power_w);
  e.set_process_gas(in.equipment.process_gas);
  e.set_crossjet(in.equipment.crossjet);
}

void write(const JointMotion& in, wire::JointMotion& out) {
  out.set_velocity_scale(in.velocity_scale);
  out.set_acceleration_scale(in.acceleration_scale);
}

void write(const OscillationMove& in, wire::OscillationMove& out) {
  writeVector(in.axis, *out.mutable_axis());
  out.set_amplitude_mm(in.amplitude_mm);
  out.set_frequency_hz(in.frequency_hz);
  out.set_periods(in.periods);
}

void write(const TriggerSchedule& in, wire::TriggerSchedule& out) {
  out.set_enabled(in.enabled);
  out.set_rate_hz(in.rate_hz);
  out.set_phase_ns(in.phase_ns);
}

void write(const RobotSpec& in, wire::RobotSpec& out) {
  out.set_name(in.name);
  wire::RobotGeometry& g = *out.mutable_geometry();
  g.set_d3_mm(in.geometry.d3_mm);
  g.set_rl4_mm(in.geometry.rl4_mm);
  g.set_d6_mm(in.geometry.d6_mm);
  wire::JointLimits& l = *out.mutable_limits();
  write(in.limits.min_rad, *l.mutable_min_rad());
  write(in.limits.max_rad, *l.mutable_max_rad());
  write(in.limits.max_velocity_rad_s, *l.mutable_max_velocity_rad_s());
  write(in.limits.max_acceleration_rad_s2, *l.mutable_max_acceleration_rad_s2());
}

void write(const RobotInfo& in, wire::RobotInfo& out) {
  out.set_adapter_name(in.adapter_name);
  out.set_adapter_version(in.adapter_version);
  write(in.spec, *out.mutable_spec());
  out.set_cycle_time_ns(in.cycle_time_ns);
  out.set_trajectory_capacity(in.trajectory_capacity);
  out.set_encoder_resolution_rad(in.encoder_resolution_rad);
}

void write(const RobotStatus& in, wire::RobotStatus& out) {
  out.set_time_ns(in.time_ns);
  out.set_powered(in.powered);
  out.set_emergency_stop(in.emergency_stop);
  out.set_moving(in.moving);
  out.set_decelerating_to_end(in.decelerating_to_end);
  out.set_buffer_room(in.buffer_room);
  out.set_samples_dropped(in.samples_dropped);
  out.set_last_stop(toWire(in.last_stop));
  if (in.last_error) write(*in.last_error, *out.mutable_last_error());
}

void write(const JointSample& in, wire::JointSample& out) {
  out.set_t_ns(in.t_ns);
  out.set_cycle(in.cycle);
  write(in.q_desired_rad, *out.mutable_q_desired_rad());
  write(in.qd_desired_rad_s, *out.mutable_qd_desired_rad_s());
  write(in.q_measured_rad, *out.mutable_q_measured_rad());
  write(in.qd_measured_rad_s, *out.mutable_qd_measured_rad_s());
}

void write(const TriggerEvent& in, wire::TriggerEvent& out) {
  out.set_index(in.index);
  out.set_t_ns(in.t_ns);
}

void write(const SensorFeatures& in, wire::SensorFeatures& out) {
  out.set_onsheet(in.onsheet);
  out.set_sx_mm(in.sx_mm);
  out.set_sy_mm(in.sy_mm);
  out.set_sz_mm(in.sz_mm);
  out.set_srx_rad(in.srx_rad);
}

void write(const SensorResult& in, wire::SensorResult& out) {
  out.set_trigger_index(in.trigger_index);
  out.set_t_received_ns(in.t_received_ns);
  write(in.features, *out.mutable_features());
  out.set_skipped(in.skipped);
  const int n = static_cast<int>(in.profile_mm.size());
  out.clear_profile_sy_mm();
  out.clear_profile_sz_mm();
  out.mutable_profile_sy_mm()->Reserve(n);
  out.mutable_profile_sz_mm()->Reserve(n);
  for (const Eigen::Vector2d& p : in.profile_mm) {
    out.add_profile_sy_mm(p.x());
    out.add_profile_sz_mm(p.y());
  }
}

void write(const SensorInfo& in, wire::SensorInfo& out) {
  out.set_adapter_name(in.adapter_name);
  out.set_adapter_version(in.adapter_version);
  write(in.spec, *out.mutable_spec());
}

void write(const LaserLineSensorSpec& in, wire::LaserLineSensorSpec& s) {
  s.set_stand_off_mm(in.stand_off_mm);
  s.set_scan_line_mm(in.scan_line_mm);
  s.set_height_range_mm(in.height_range_mm);
  s.set_diode_angle_rad(in.diode_angle_rad);
  s.set_frame_rate_hz(in.frame_rate_hz);
  s.set_image_columns_px(in.image_columns_px);
  s.set_image_rows_px(in.image_rows_px);
  writeAmounts(in.noise, *s.mutable_noise());
  writeAmounts(in.quantisation, *s.mutable_quantisation());
}

void write(const LaserStatus& in, wire::LaserStatus& out) {
  out.set_station(in.station);
  out.set_door_closed(in.door_closed);
  out.set_emergency_stop(in.emergency_stop);
  out.set_pilot_on(in.pilot_on);
  out.set_firing(in.firing);
  out.set_power_setpoint_w(in.power_setpoint_w);
  out.set_max_power_w(in.max_power_w);
  if (in.last_error) write(*in.last_error, *out.mutable_last_error());
}

void write(const CameraInfo& in, wire::CameraInfo& out) {
  out.set_adapter_name(in.adapter_name);
  out.set_width_px(in.width_px);
  out.set_height_px(in.height_px);
  out.set_pixels_per_mm_x(in.pixels_per_mm_x);
  out.set_pixels_per_mm_y(in.pixels_per_mm_y);
}

void write(const Image& in, wire::Image& out) {
  out.set_width_px(in.width_px);
  out.set_height_px(in.height_px);
  out.set_t_ns(in.t_ns);
  out.set_pixels(in.pixels.data(), in.pixels.size());
}

wire::SensorMode toWire(SensorMode mode) noexcept {
  return mode == SensorMode::kFreeRunning ? wire::SENSOR_MODE_FREE_RUNNING : wire::SENSOR_MODE_TRIGGERED;
}

Status read(const WireDoubles& in, JointVector& out, std::string_view what) {
  if (in.size() != kJointCount) {
    return Error::format(ErrorKind::kInvalidArgument, "{} has {} values: a joint vector has {}", what, in.size(),
                         kJointCount);
  }
  for (int j = 0; j < kJointCount; ++j) out[j] = in.Get(j);
  return {};
}

Status read(const wire::Pose& in, Pose& out, std::string_view what) {
  const wire::Quaternion& q = in.orientation();
  const double norm = std::sqrt(q.x() * q.x() + q.y() * q.y() + q.z() * q.z() + q.w() * q.w());
  if (!(std::abs(norm - 1.0) <= kUnitTolerance)) {
    return Error::format(ErrorKind::kInvalidArgument,
                         "{}.orientation has norm {}: a pose's orientation is a unit quaternion", what, norm);
  }
  out = Pose::fromUnitQuaternion(readVector(in.position_mm()), Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()));
  return {};
}

Status read(const wire::Tool& in, Tool& out, std::string_view what) {
  Pose T_N_T;
  if (const Status s = read(in.t_n_t(), T_N_T, child(what, "T_N_T")); !s.ok()) return s;
  out.name = in.name();
  out.T_N_T = T_N_T;
  return {};
}

Status read(const wire::Frame& in, Frame& out, std::string_view what) {
  Pose T_B_F;
  if (const Status s = read(in.t_b_f(), T_B_F, child(what, "T_B_F")); !s.ok()) return s;
  out.name = in.name();
  out.T_B_F = T_B_F;
  return {};
}

void read(const wire::MotionDescriptor& in, MotionDescriptor& out) noexcept {
  out.linear_velocity_mm_s = in.linear_velocity_mm_s();
  out.linear_acceleration_mm_s2 = in.linear_acceleration_mm_s2();
  out.linear_deceleration_mm_s2 = in.linear_deceleration_mm_s2();
  out.angular_velocity_rad_s = in.angular_velocity_rad_s();
  out.angular_acceleration_rad_s2 = in.angular_acceleration_rad_s2();
  out.angular_deceleration_rad_s2 = in.angular_deceleration_rad_s2();
}

Status read(const wire::PathPoint& in, PathPoint& out, std::string_view what) {
  Pose T_F_T;
  if (const Status s = read(in.t_f_t(), T_F_T, child(what, "T_F_T")); !s.ok()) return s;
  out.T_F_T = T_F_T;
  read(in.motion(), out.motion);
  out.equipment.laser_on = in.equipment().laser_on();
  out.equipment.laser_power_w = in.equipment().laser_power_w();
  out.equipment.process_gas = in.equipment().process_gas();
  out.equipment.crossjet = in.equipment().crossjet();
  return {};
}

void read(const wire::JointMotion& in, JointMotion& out) noexcept {
  out.velocity_scale = in.velocity_scale();
  out.acceleration_scale = in.acceleration_scale();
}

void read(const wire::OscillationMove& in, OscillationMove& out) noexcept {
  out.axis = readVector(in.axis());
  out.amplitude_mm = in.amplitude_mm();
  out.frequency_hz = in.frequency_hz();
  out.periods = in.periods();
}

void read(const wire::TriggerSchedule& in, TriggerSchedule& out) noexcept {
  out.enabled = in.enabled();
  out.rate_hz = in.rate_hz();
  out.phase_ns = in.phase_ns();
}

Status read(const wire::RobotSpec& in, RobotSpec& out, std::string_view what) {
  RobotSpec spec;
  spec.name = in.name();
  spec.geometry = {in.geometry().d3_mm(), in.geometry().rl4_mm(), in.geometry().d6_mm()};
  const wire::JointLimits& l = in.limits();
  if (const Status s = read(l.min_rad(), spec.limits.min_rad, child(what, "limits.min_rad")); !s.ok()) return s;
  if (const Status s = read(l.max_rad(), spec.limits.max_rad, child(what, "limits.max_rad")); !s.ok()) return s;
  if (const Status s = read(l.max_velocity_rad_s(), spec.limits.max_velocity_rad_s,
                            child(what, "limits.max_velocity_rad_s"));
      !s.ok())
    return s;
  if (const Status s = read(l.max_acceleration_rad_s2(), spec.limits.max_acceleration_rad_s2,
                            child(what, "limits.max_acceleration_rad_s2"));
      !s.ok())
    return s;
  out = std::move(spec);
  return {};
}

Status read(const wire::RobotInfo& in, RobotInfo& out, std::string_view what) {
  RobotInfo info;
  if (const Status s = read(in.spec(), info.spec, child(what, "spec")); !s.ok()) return s;
  info.adapter_name = in.adapter_name();
  info.adapter_version = in.adapter_version();
  info.cycle_time_ns = in.cycle_time_ns();
  info.trajectory_capacity = static_cast<std::size_t>(in.trajectory_capacity());
  if (!(in.encoder_resolution_rad() >= 0.0 && in.encoder_resolution_rad() <= kMaxEncoderResolutionRad)) {
    return Error::format(ErrorKind::kInvalidArgument, "{} = {} rad is out of range; allowed 0 to {} rad",
                         child(what, "encoder_resolution_rad"), in.encoder_resolution_rad(), kMaxEncoderResolutionRad);
  }
  info.encoder_resolution_rad = in.encoder_resolution_rad();
  out = std::move(info);
  return {};
}

Status read(const wire::RobotStatus& in, RobotStatus& out, std::string_view what) {
  RobotStatus status;
  if (const Status s = readStopReason(in.last_stop(), status.last_stop, child(what, "last_stop")); !s.ok()) {
    return s;
  }
  status.time_ns = in.time_ns();
  status.powered = in.powered();
  status.emergency_stop = in.emergency_stop();
  status.moving = in.moving();
  status.decelerating_to_end = in.decelerating_to_end();
  status.buffer_room = static_cast<std::size_t>(in.buffer_room());
  status.samples_dropped = static_cast<std::size_t>(in.samples_dropped());
  if (in.has_last_error()) status.last_error = read(in.last_error());
  out = status;
  return {};
}

Status read(const wire::JointSample& in, JointSample& out, std::string_view what) {
  JointSample sample;
  sample.t_ns = in.t_ns();
  sample.cycle = in.cycle();
  if (const Status s = read(in.q_desired_rad(), sample.q_desired_rad, child(what, "q_desired_rad")); !s.ok()) {
    return s;
  }
  if (const Status s = read(in.qd_desired_rad_s(), sample.qd_desired_rad_s, child(what, "qd_desired_rad_s"));
      !s.ok()) {
    return s;
  }
  if (const Status s = read(in.q_measured_rad(), sample.q_measured_rad, child(what, "q_measured_rad")); !s.ok()) {
    return s;
  }
  if (const Status s = read(in.qd_measured_rad_s(), sample.qd_measured_rad_s, child(what, "qd_measured_rad_s"));
      !s.ok()) {
    return s;
  }
  out = sample;
  return {};
}

void read(const wire::TriggerEvent& in, TriggerEvent& out) noexcept {
  out.index = in.index();
  out.t_ns = in.t_ns();
}

void read(const wire::SensorFeatures& in, SensorFeatures& out) noexcept {
  out.onsheet = in.onsheet();
  out.sx_mm = in.sx_mm();
  out.sy_mm = in.sy_mm();
  out.sz_mm = in.sz_mm();
  out.srx_rad = in.srx_rad();
}

Status read(const wire::SensorResult& in, SensorResult& out, std::string_view what) {
  if (in.profile_sy_mm_size() != in.profile_sz_mm_size()) {
    return Error::format(ErrorKind::kInvalidArgument, "{} has a profile of {} s_y and {} s_z values", what,
                         in.profile_sy_mm_size(), in.profile_sz_mm_size());
  }
  out.trigger_index = in.trigger_index();
  out.t_received_ns = in.t_received_ns();
  read(in.features(), out.features);
  out.skipped = in.skipped();
  out.profile_mm.resize(static_cast<std::size_t>(in.profile_sy_mm_size()));
  for (int i = 0; i < in.profile_sy_mm_size(); ++i) {
    out.profile_mm[static_cast<std::size_t>(i)] = {in.profile_sy_mm(i), in.profile_sz_mm(i)};
  }
  return {};
}

void read(const wire::SensorInfo& in, SensorInfo& out) noexcept {
  out.adapter_name = in.adapter_name();
  out.adapter_version = in.adapter_version();
  read(in.spec(), out.spec);
}

void read(const wire::LaserLineSensorSpec& s, LaserLineSensorSpec& out) noexcept {
  out.stand_off_mm = s.stand_off_mm();
  out.scan_line_mm = s.scan_line_mm();
  out.height_range_mm = s.height_range_mm();
  out.diode_angle_rad = s.diode_angle_rad();
  out.frame_rate_hz = s.frame_rate_hz();
  out.image_columns_px = s.image_columns_px();
  out.image_rows_px = s.image_rows_px();
  out.noise = readAmounts(s.noise());
  out.quantisation = readAmounts(s.quantisation());
}

void read(const wire::LaserStatus& in, LaserStatus& out) noexcept {
  out.station = in.station();
  out.door_closed = in.door_closed();
  out.emergency_stop = in.emergency_stop();
  out.pilot_on = in.pilot_on();
  out.firing = in.firing();
  out.power_setpoint_w = in.power_setpoint_w();
  out.max_power_w = in.max_power_w();
  out.last_error.reset();
  if (in.has_last_error()) out.last_error = read(in.last_error());
}

void read(const wire::CameraInfo& in, CameraInfo& out) noexcept {
  out.adapter_name = in.adapter_name();
  out.width_px = in.width_px();
  out.height_px = in.height_px();
  out.pixels_per_mm_x = in.pixels_per_mm_x();
  out.pixels_per_mm_y = in.pixels_per_mm_y();
}

Status read(const wire::Image& in, Image& out, std::string_view what) {
  const long long expected = static_cast<long long>(in.width_px()) * in.height_px();
  if (in.width_px() < 0 || in.height_px() < 0 || expected != static_cast<long long>(in.pixels().size())) {
    return Error::format(ErrorKind::kInvalidArgument, "{} is {} × {} px with {} bytes of pixels", what,
                         in.width_px(), in.height_px(), in.pixels().size());
  }
  out.width_px = in.width_px();
  out.height_px = in.height_px();
  out.t_ns = in.t_ns();
  out.pixels.assign(in.pixels().begin(), in.pixels().end());
  return {};
}

Status read(wire::SensorMode in, SensorMode& out, std::string_view what) {
  switch (in) {
    case wire::SENSOR_MODE_TRIGGERED: out = SensorMode::kTriggered; return {};
    case wire::SENSOR_MODE_FREE_RUNNING: out = SensorMode::kFreeRunning; return {};
    default: break;
  }
  return invalid(what, "is not a sensor mode: 0 (triggered) or 1 (free-running)");
}

}  // namespace rlw::remote::detail

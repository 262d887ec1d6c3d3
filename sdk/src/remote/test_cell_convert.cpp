// test_cell_convert.cpp — the test cells' value types to and from the protocol's messages
// (test_cell_convert.hpp).
#include "test_cell_convert.hpp"

#include <array>
#include <iterator>
#include <memory>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "wire_convert.hpp"

namespace rlw::remote::detail {

static void writeVector2(const Eigen::Vector2d& in, wire::Vector2& out) {
  out.set_x(in.x());
  out.set_y(in.y());
}

static Eigen::Vector2d readVector2(const wire::Vector2& in) { return {in.x(), in.y()}; }

static void write(const LaserToolObject& in, wire::LaserToolObject& out) {
  out.set_pinhole_radius_mm(in.pinhole_radius_mm);
  writeVector2(in.mirror_centre_mm, *out.mutable_mirror_centre_mm());
  out.set_mirror_radius_mm(in.mirror_radius_mm);
  writeVector2(in.plate_min_mm, *out.mutable_plate_min_mm());
  writeVector2(in.plate_max_mm, *out.mutable_plate_max_mm());
  out.set_line_start_mm(in.line_start_mm);
  out.set_line_length_mm(in.line_length_mm);
  out.set_line_width_mm(in.line_width_mm);
}

static LaserToolObject read(const wire::LaserToolObject& in) {
  LaserToolObject out;
  out.pinhole_radius_mm = in.pinhole_radius_mm();
  out.mirror_centre_mm = readVector2(in.mirror_centre_mm());
  out.mirror_radius_mm = in.mirror_radius_mm();
  out.plate_min_mm = readVector2(in.plate_min_mm());
  out.plate_max_mm = readVector2(in.plate_max_mm());
  out.line_start_mm = in.line_start_mm();
  out.line_length_mm = in.line_length_mm();
  out.line_width_mm = in.line_width_mm();
  return out;
}

static void write(const TwoEdgeObject& in, wire::TwoEdgeObject& out) {
  out.set_face_slope_rad(in.face_slope_rad);
  out.set_top_slope_rad(in.top_slope_rad);
  out.set_length_mm(in.length_mm);
  out.set_half_width_mm(in.half_width_mm);
  out.set_height_mm(in.height_mm);
}

static TwoEdgeObject read(const wire::TwoEdgeObject& in) {
  TwoEdgeObject out;
  out.face_slope_rad = in.face_slope_rad();
  out.top_slope_rad = in.top_slope_rad();
  out.length_mm = in.length_mm();
  out.half_width_mm = in.half_width_mm();
  out.height_mm = in.height_mm();
  return out;
}

static void write(const Equipment& in, wire::Equipment& out) {
  out.set_laser_on(in.laser_on);
  out.set_laser_power_w(in.laser_power_w);
  out.set_process_gas(in.process_gas);
  out.set_crossjet(in.crossjet);
}

static Equipment read(const wire::Equipment& in) { return {in.laser_on(), in.laser_power_w(), in.process_gas(), in.crossjet()}; }

static void write(const SynchroniserConfig& in, wire::SynchroniserConfig& out) {
  out.set_delay_ns(in.delay_ns);
  out.set_joint_capacity(in.joint_capacity);
  out.set_trigger_capacity(in.trigger_capacity);
  out.set_pending_capacity(in.pending_capacity);
  out.set_place_offsheet(in.place_offsheet);
}

static SynchroniserConfig read(const wire::SynchroniserConfig& in) {
  SynchroniserConfig out;
  out.delay_ns = in.delay_ns();
  out.joint_capacity = static_cast<std::size_t>(in.joint_capacity());
  out.trigger_capacity = static_cast<std::size_t>(in.trigger_capacity());
  out.pending_capacity = static_cast<std::size_t>(in.pending_capacity());
  out.place_offsheet = in.place_offsheet();
  return out;
}

static void write(const ActualRobotModel& in, wire::ActualRobotModel& out) {
  out.set_kind(toWire(in.kind()));
  const MdhChain& nominal = in.nominalChain();
  wire::RobotGeometry& g = *out.mutable_nominal_geometry();
  g.set_d3_mm(nominal.links()[2].d_mm);
  g.set_rl4_mm(nominal.links()[3].r_mm);
  g.set_d6_mm(nominal.flangeOffsetMm());
  for (const MdhLink& l : in.chain().links()) {
    wire::MdhLink& w = *out.add_links();
    w.set_alpha_rad(l.alpha_rad);
    w.set_d_mm(l.d_mm);
    w.set_theta0_rad(l.theta0_rad);
    w.set_r_mm(l.r_mm);
  }
  out.set_flange_offset_mm(in.chain().flangeOffsetMm());
}

static Result<ActualRobotModel> read(const wire::ActualRobotModel& in, std::string_view what) {
  ActualModelKind kind = ActualModelKind::kNominal;
  if (const Status s = read(in.kind(), kind, child(what, "kind")); !s.ok()) return s.error();
  if (in.links_size() != kJointCount) {
    return Error::format(ErrorKind::kInvalidArgument, "{} has {} links: a chain has {}", child(what, "links"),
                         in.links_size(), kJointCount);
  }
  std::array<MdhLink, kJointCount> links;
  for (int j = 0; j < kJointCount; ++j) {
    const wire::MdhLink& l = in.links(j);
    links[static_cast<std::size_t>(j)] = MdhLink{l.alpha_rad(), l.d_mm(), l.theta0_rad(), l.r_mm()};
  }
  const wire::RobotGeometry& g = in.nominal_geometry();
  return ActualRobotModel(kind, RobotGeometry{g.d3_mm(), g.rl4_mm(), g.d6_mm()},
                          MdhChain(links, in.flange_offset_mm()));
}

static wire::TrackingMode toWire(TrackingMode in) noexcept {
  return in == TrackingMode::kRealTimeTeach ? wire::TRACKING_MODE_REALTIME_TEACH : wire::TRACKING_MODE_REALTIME_TRACK;
}

static Status read(wire::TrackingMode in, TrackingMode& out, std::string_view what) {
  switch (in) {
    case wire::TRACKING_MODE_REALTIME_TRACK: out = TrackingMode::kRealTimeTrack; return {};
    case wire::TRACKING_MODE_REALTIME_TEACH: out = TrackingMode::kRealTimeTeach; return {};
    default: break;
  }
  return Error::format(ErrorKind::kInvalidArgument, "{} is {}: not a tracking mode (0 realtime-track, 1 realtime-teach)",
                       what, static_cast<int>(in));
}


wire::CellRobotErrors toWire(RobotErrors in) noexcept {
  switch (in) {
    case RobotErrors::kCellsOwn: return wire::CELL_ROBOT_ERRORS_CELLS_OWN;
    case RobotErrors::kNone: return wire::CELL_ROBOT_ERRORS_NONE;
    case RobotErrors::kPresent: return wire::CELL_ROBOT_ERRORS_PRESENT;
  }
  return wire::CELL_ROBOT_ERRORS_CELLS_OWN;
}

Status read(int in, RobotErrors& out, std::string_view what) {
  switch (in) {
    case wire::CELL_ROBOT_ERRORS_CELLS_OWN: out = RobotErrors::kCellsOwn; return {};
    case wire::CELL_ROBOT_ERRORS_NONE: out = RobotErrors::kNone; return {};
    case wire::CELL_ROBOT_ERRORS_PRESENT: out = RobotErrors::kPresent; return {};
    default: break;
  }
  return Error::format(ErrorKind::kInvalidArgument, "{} is {}: not a robot-errors value (0 cells-own, 1 none, 2 present)",
                       what, in);
}

wire::StandardSeam toWire(StandardSeam in) noexcept {
  switch (in) {
    case StandardSeam::kLine: return wire::STANDARD_SEAM_LINE;
    case StandardSeam::kCorner: return wire::STANDARD_SEAM_CORNER;
    case StandardSeam::kSine: return wire::STANDARD_SEAM_SINE;
    case StandardSeam::kCurved: return wire::STANDARD_SEAM_CURVED;
    case StandardSeam::kCurvedSine: return wire::STANDARD_SEAM_CURVED_SINE;
  }
  return wire::STANDARD_SEAM_LINE;
}

Status read(int in, StandardSeam& out, std::string_view what) {
  switch (in) {
    case wire::STANDARD_SEAM_LINE: out = StandardSeam::kLine; return {};
    case wire::STANDARD_SEAM_CORNER: out = StandardSeam::kCorner; return {};
    case wire::STANDARD_SEAM_SINE: out = StandardSeam::kSine; return {};
    case wire::STANDARD_SEAM_CURVED: out = StandardSeam::kCurved; return {};
    case wire::STANDARD_SEAM_CURVED_SINE: out = StandardSeam::kCurvedSine; return {};
    default: break;
  }
  return Error::format(ErrorKind::kInvalidArgument,
                       "{} is {}: not a standard seam (0 line, 1 corner, 2 sine, 3 curved, 4 curved-sine)", what, in);
}

wire::ActualModelKind toWire(ActualModelKind in) noexcept {
  switch (in) {
    case ActualModelKind::kNominal: return wire::ACTUAL_MODEL_KIND_NOMINAL;
    case ActualModelKind::kEncoderOffsets: return wire::ACTUAL_MODEL_KIND_ENCODER_OFFSETS;
    case ActualModelKind::kArmLengths: return wire::ACTUAL_MODEL_KIND_ARM_LENGTHS;
    case ActualModelKind::kLinkAngles: return wire::ACTUAL_MODEL_KIND_LINK_ANGLES;
  }
  return wire::ACTUAL_MODEL_KIND_NOMINAL;
}

Status read(int in, ActualModelKind& out, std::string_view what) {
  switch (in) {
    case wire::ACTUAL_MODEL_KIND_NOMINAL: out = ActualModelKind::kNominal; return {};
    case wire::ACTUAL_MODEL_KIND_ENCODER_OFFSETS: out = ActualModelKind::kEncoderOffsets; return {};
    case wire::ACTUAL_MODEL_KIND_ARM_LENGTHS: out = ActualModelKind::kArmLengths; return {};
    case wire::ACTUAL_MODEL_KIND_LINK_ANGLES: out = ActualModelKind::kLinkAngles; return {};
    default: break;
  }
  return Error::format(ErrorKind::kInvalidArgument,
                       "{} is {}: not a robot error model (0 nominal, 1 encoder-offsets, 2 arm-lengths, 3 link-angles)",
                       what, in);
}

void write(const CalibrationSetup& in, wire::CalibrationSetup& out) {
  write(in.T_N_L_nominal, *out.mutable_t_n_l_nominal());
  out.set_focal_offset_nominal_mm(in.focal_offset_nominal_mm);
  write(in.T_N_S_nominal, *out.mutable_t_n_s_nominal());
  write(in.T_B_R_laser, *out.mutable_t_b_r_laser());
  write(in.laser_object, *out.mutable_laser_object());
  write(in.T_B_E_sensor, *out.mutable_t_b_e_sensor());
  write(in.sensor_object, *out.mutable_sensor_object());
  write(in.T_B_R_combined, *out.mutable_t_b_r_combined());
  wire::CombinedObject& c = *out.mutable_combined_object();
  write(in.combined_object.surface, *c.mutable_surface());
  write(in.combined_object.T_R_E, *c.mutable_t_r_e());
  write(in.combined_object.sensor_object, *c.mutable_sensor_object());
}

Status read(const wire::CalibrationSetup& in, CalibrationSetup& out, std::string_view what) {
  CalibrationSetup setup;
  const std::pair<const wire::Pose*, Pose*> poses[] = {
      {&in.t_n_l_nominal(), &setup.T_N_L_nominal}, {&in.t_n_s_nominal(), &setup.T_N_S_nominal},
      {&in.t_b_r_laser(), &setup.T_B_R_laser},     {&in.t_b_e_sensor(), &setup.T_B_E_sensor},
      {&in.t_b_r_combined(), &setup.T_B_R_combined}, {&in.combined_object().t_r_e(), &setup.combined_object.T_R_E}};
  const char* names[] = {"T_N_L_nominal", "T_N_S_nominal", "T_B_R_laser", "T_B_E_sensor", "T_B_R_combined",
                         "combined_object.T_R_E"};
  for (std::size_t i = 0; i < std::size(poses); ++i) {
    if (const Status s = read(*poses[i].first, *poses[i].second, child(what, names[i])); !s.ok()) return s;
  }
  setup.focal_offset_nominal_mm = in.focal_offset_nominal_mm();
  setup.laser_object = read(in.laser_object());
  setup.sensor_object = read(in.sensor_object());
  setup.combined_object.surface = read(in.combined_object().surface());
  setup.combined_object.sensor_object = read(in.combined_object().sensor_object());
  out = setup;
  return {};
}

void write(const SeamModel& in, wire::SeamModel& out) {
  for (const SeamBasePoint& p : in.basePoints()) {
    wire::SeamBasePoint& w = *out.add_base_points();
    writeVector(p.position_mm, *w.mutable_position_mm());
    writeVector(p.normal, *w.mutable_normal());
  }
}

Result<SeamModel> read(const wire::SeamModel& in, std::string_view what) {
  std::vector<SeamBasePoint> points(static_cast<std::size_t>(in.base_points_size()));
  for (int i = 0; i < in.base_points_size(); ++i) {
    points[static_cast<std::size_t>(i)] = {readVector(in.base_points(i).position_mm()), readVector(in.base_points(i).normal())};
  }
  Result<SeamModel> model = SeamModel::create(std::move(points));
  if (!model.ok()) return Error::format(ErrorKind::kInvalidArgument, "{}: {}", what, model.error().message());
  return model;
}

void write(const SeamTrackerConfig& in, wire::SeamTrackerConfig& out) {
  out.set_min_spacing_mm(in.min_spacing_mm);
  out.set_max_nominal_deviation_mm(in.max_nominal_deviation_mm);
  out.set_add_distance_mm(in.add_distance_mm);
  out.set_fit_order(in.fit_order);
  out.set_fit_points(in.fit_points);
  out.set_intersection_tolerance_mm(in.intersection.tolerance_mm);
  out.set_intersection_max_iterations(in.intersection.max_iterations);
  out.set_intersection_max_segments(in.intersection.max_segments);
  out.set_seam_buffer_capacity(in.seam_buffer_capacity);
  out.set_path_point_capacity(in.path_point_capacity);
  write(in.weld_motion, *out.mutable_weld_motion());
  write(in.weld_equipment, *out.mutable_weld_equipment());
}

Status read(const wire::SeamTrackerConfig& in, SeamTrackerConfig& out, std::string_view what) {
  SeamTrackerConfig config;
  config.min_spacing_mm = in.min_spacing_mm();
  config.max_nominal_deviation_mm = in.max_nominal_deviation_mm();
  config.add_distance_mm = in.add_distance_mm();
  config.fit_order = in.fit_order();
  config.fit_points = in.fit_points();
  config.intersection.tolerance_mm = in.intersection_tolerance_mm();
  config.intersection.max_iterations = in.intersection_max_iterations();
  config.intersection.max_segments = static_cast<std::size_t>(in.intersection_max_segments());
  config.seam_buffer_capacity = static_cast<std::size_t>(in.seam_buffer_capacity());
  config.path_point_capacity = static_cast<std::size_t>(in.path_point_capacity());
  read(in.weld_motion(), config.weld_motion);
  config.weld_equipment = read(in.weld_equipment());
  if (const Status valid = config.validate(); !valid.ok()) {
    return Error::format(ErrorKind::kInvalidArgument, "{}: {}", what, valid.error().message());
  }
  out = config;
  return {};
}

void write(const TrackingJob& in, wire::TrackingJob& out) {
  out.set_mode(toWire(in.mode));
  if (in.nominal) write(*in.nominal, *out.mutable_nominal());
  write(in.frame, *out.mutable_frame());
  write(in.sensor_tool, *out.mutable_sensor_tool());
  write(in.laser_tool, *out.mutable_laser_tool());
  write(in.sensor_motion, *out.mutable_sensor_motion());
  out.set_nominal_spacing_mm(in.nominal_spacing_mm);
  write(in.approach, *out.mutable_approach());
  write(in.laser_approach, *out.mutable_laser_approach());
  out.set_laser_station(in.laser_station);
  write(in.sensor_spec, *out.mutable_sensor_spec());
  write(in.sync, *out.mutable_sync());
  if (in.model) write(*in.model, *out.mutable_model());
  out.set_trigger_rate_hz(in.trigger_rate_hz);
  out.set_settle_ns(in.settle_ns);
  out.set_motion_timeout_ns(in.motion_timeout_ns);
  out.set_keep_observations(in.keep_observations);
}

Status read(const wire::TrackingJob& in, TrackingJob& out, std::string_view what) {
  TrackingJob job;
  if (const Status s = read(in.mode(), job.mode, child(what, "mode")); !s.ok()) return s;
  Result<SeamModel> nominal = read(in.nominal(), child(what, "nominal"));
  if (!nominal.ok()) return nominal.error();
  job.nominal = std::make_shared<const SeamModel>(std::move(*nominal));
  if (const Status s = read(in.frame(), job.frame, child(what, "frame")); !s.ok()) return s;
  if (const Status s = read(in.sensor_tool(), job.sensor_tool, child(what, "sensor_tool")); !s.ok()) return s;
  if (const Status s = read(in.laser_tool(), job.laser_tool, child(what, "laser_tool")); !s.ok()) return s;
  read(in.sensor_motion(), job.sensor_motion);
  job.nominal_spacing_mm = in.nominal_spacing_mm();
  read(in.approach(), job.approach);
  read(in.laser_approach(), job.laser_approach);
  job.laser_station = in.laser_station();
  read(in.sensor_spec(), job.sensor_spec);
  job.sync = read(in.sync());
  if (in.has_model()) {
    Result<ActualRobotModel> model = read(in.model(), child(what, "model"));
    if (!model.ok()) return model.error();
    job.model = *model;
  }
  job.trigger_rate_hz = in.trigger_rate_hz();
  job.settle_ns = in.settle_ns();
  job.motion_timeout_ns = in.motion_timeout_ns();
  job.keep_observations = in.keep_observations();
  if (const Status valid = job.validate(); !valid.ok()) {
    return Error::format(ErrorKind::kInvalidArgument, "{}: {}", what, valid.error().message());
  }
  out = std::move(job);
  return {};
}

void write(const FocalSample& in, wire::FocalSample& out) {
  out.set_t_ns(in.t_ns);
  writeVector(in.focal_point_mm, *out.mutable_focal_point_mm());
}

void read(const wire::FocalSample& in, FocalSample& out) noexcept {
  out.t_ns = in.t_ns();
  out.focal_point_mm = readVector(in.focal_point_mm());
}

void write(const WorldStep& in, wire::CellFollowWorldRequest& out) {
  out.set_cell_key(in.cell_key);
  out.set_time_scale(in.time_scale);
  out.set_wall_start_ns(in.wall_start_ns);
  out.mutable_cycles()->Reserve(static_cast<int>(in.cycles.size()));
  for (const WorldStep::Cycle& c : in.cycles) {
    wire::WorldCycle& w = *out.add_cycles();
    w.set_t0_ns(c.t0_ns);
    w.set_t1_ns(c.t1_ns);
    write(c.q0_rad, *w.mutable_q0_rad());
    write(c.qd0_rad_s, *w.mutable_qd0_rad_s());
    write(c.q1_rad, *w.mutable_q1_rad());
    write(c.qd1_rad_s, *w.mutable_qd1_rad_s());
    w.set_triggers_sent(c.triggers_sent);
    w.set_wall_ns(c.wall_ns);
  }
}

Status read(const wire::CellFollowWorldRequest& in, WorldStep& out) {
  if (static_cast<std::size_t>(in.cycles_size()) > WorldStep::kMaxCycles) {
    return Error::format(ErrorKind::kInvalidArgument, "cell_follow_world has {} cycles: at most {} are allowed",
                         in.cycles_size(), WorldStep::kMaxCycles);
  }
  if (!(in.time_scale() >= 0.0 && in.time_scale() <= 1000.0)) {
    return Error::format(ErrorKind::kInvalidArgument,
                         "cell_follow_world.time_scale {}: give 0 (lockstep) or a positive scale up to 1000",
                         in.time_scale());
  }
  // Times on the steady clock, not before its epoch and far from overflowing what is added to them.
  constexpr std::int64_t kLatestNs = std::int64_t{1} << 60;
  if (in.wall_start_ns() < 0 || in.wall_start_ns() > kLatestNs) {
    return Error::format(ErrorKind::kInvalidArgument, "cell_follow_world.wall_start_ns {} is outside [0, 2^60]",
                         in.wall_start_ns());
  }
  WorldStep step;
  step.cell_key = in.cell_key();
  step.time_scale = in.time_scale();
  step.wall_start_ns = in.wall_start_ns();
  step.cycles.resize(static_cast<std::size_t>(in.cycles_size()));
  for (int i = 0; i < in.cycles_size(); ++i) {
    const wire::WorldCycle& w = in.cycles(i);
    WorldStep::Cycle& c = step.cycles[static_cast<std::size_t>(i)];
    if (w.wall_ns() < 0 || w.wall_ns() > kLatestNs) {
      return Error::format(ErrorKind::kInvalidArgument, "cell_follow_world.cycles[{}].wall_ns {} is outside [0, 2^60]",
                           i, w.wall_ns());
    }
    if (w.t1_ns() <= w.t0_ns()) {
      return Error::format(ErrorKind::kInvalidArgument,
                           "cell_follow_world.cycles[{}] ends at {} ns, not after its start {} ns", i, w.t1_ns(),
                           w.t0_ns());
    }
    c.t0_ns = w.t0_ns();
    c.t1_ns = w.t1_ns();
    c.triggers_sent = w.triggers_sent();
    c.wall_ns = w.wall_ns();
    const std::pair<const WireDoubles*, JointVector*> vectors[] = {
        {&w.q0_rad(), &c.q0_rad}, {&w.qd0_rad_s(), &c.qd0_rad_s}, {&w.q1_rad(), &c.q1_rad}, {&w.qd1_rad_s(), &c.qd1_rad_s}};
    const char* names[] = {"q0_rad", "qd0_rad_s", "q1_rad", "qd1_rad_s"};
    for (std::size_t v = 0; v < 4; ++v) {
      if (const Status s = read(*vectors[v].first, *vectors[v].second, fmt::format("cell_follow_world.cycles[{}].{}", i, names[v]));
          !s.ok()) {
        return s;
      }
    }
  }
  out = std::move(step);
  return {};
}

}  // namespace rlw::remote::detail

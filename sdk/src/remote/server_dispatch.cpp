// server_dispatch.cpp — every call of the RLW wire protocol, handed to the served implementation
// (server_core.hpp; docs/protocol.md, "Calls"): the port must offer the interface (kUnsupported
// otherwise), owner-only calls come from the owner (kRefused naming it otherwise), every argument
// is read and checked before anything is called, so a refused request changes nothing.
#include <fmt/format.h>

#include "server_core.hpp"
#include "test_cell_convert.hpp"
#include "wire_convert.hpp"

namespace rlw::remote::detail {
namespace {

constexpr std::uint64_t kHourNs = 3'600'000'000'000;
// Generous sizes of one stream entry in a reply, for the number that fits a frame.
constexpr std::size_t kJointSampleBytes = 256;
constexpr std::size_t kTriggerEventBytes = 32;
constexpr std::size_t kFrameReserveBytes = 256;
constexpr std::size_t kFocalSampleBytes = 48;

Status readPoints(const google::protobuf::RepeatedPtrField<wire::PathPoint>& in, std::vector<PathPoint>& out) {
  out.resize(static_cast<std::size_t>(in.size()));
  for (int i = 0; i < in.size(); ++i) {
    if (const Status s = read(in.Get(i), out[static_cast<std::size_t>(i)], fmt::format("points[{}]", i)); !s.ok()) {
      return s;
    }
  }
  return {};
}

}  // namespace

IRobot* ServerCore::robot(const Connection& c) const {
  return listeners_[c.listener].services.robot ? cell_->robot() : nullptr;
}
ILaser* ServerCore::laser(const Connection& c) const {
  return listeners_[c.listener].services.laser ? cell_->laser() : nullptr;
}
IClock* ServerCore::clock(const Connection& c) const {
  return listeners_[c.listener].services.clock ? cell_->clock() : nullptr;
}
ICamera* ServerCore::camera(const Connection& c) const {
  return listeners_[c.listener].services.camera ? cell_->camera() : nullptr;
}
ISensor* ServerCore::sensor(const Connection& c) const {
  return listeners_[c.listener].services.sensor ? cell_->sensor() : nullptr;
}

Status ServerCore::unsupported(const Connection& c, std::string_view what) const {
  const Services& s = listeners_[c.listener].services;
  Services offered{s.robot && cell_->robot() != nullptr,   s.laser && cell_->laser() != nullptr,
                   s.clock && cell_->clock() != nullptr,   s.camera && cell_->camera() != nullptr,
                   s.sensor && cell_->sensor() != nullptr, s.cell_control && cell_->offersCellControl()};
  return Error::format(ErrorKind::kUnsupported, "this port offers no {}; it offers: {}", what, offered.describe());
}

Status ServerCore::requireOwner(const Connection& c, std::string_view call) const {
  const Listener& l = listeners_[c.listener];
  if (l.owner == c.id) return {};
  const auto owner = connections_.find(l.owner);
  if (l.owner == 0 || owner == connections_.end()) {
    return Error::format(ErrorKind::kRefused, "nobody owns the {}: ask for ownership before {}", deviceName(l), call);
  }
  return Error::format(ErrorKind::kRefused, "{} is refused: the {} is owned by {}; connection {} observes it", call,
                       deviceName(l), who(*owner->second), c.id);
}

std::size_t ServerCore::drainLimit(std::size_t per_entry_bytes) const {
  return std::max<std::size_t>(1, (config_.max_frame_bytes - std::min(config_.max_frame_bytes, kFrameReserveBytes)) /
                                      per_entry_bytes);
}

void ServerCore::beginSleep(Connection& c, const wire::Request& request, wire::Reply& reply) {
  IClock* clk = clock(c);
  if (clk == nullptr) return write(unsupported(c, "clock").error(), *reply.mutable_error());
  const Nanoseconds t = request.clock_sleep_until().t_ns();
  const Nanoseconds now_c = clk->now();
  if (t <= now_c) {
    reply.mutable_clock_sleep_until()->set_t_ns(now_c);
    return;
  }
  const std::uint64_t ahead = static_cast<std::uint64_t>(t) - static_cast<std::uint64_t>(now_c);
  if (ahead > kHourNs) {
    return write(Error::format(ErrorKind::kInvalidArgument,
                               "sleepUntil({} ns) is {:.1f} s ahead of the controller time: at most an hour "
                               "(a unit mistake?)",
                               t, static_cast<double>(ahead) * 1e-9),
                 *reply.mutable_error());
  }
  c.sleep = PendingSleep{request.id(), t};
}

Status ServerCore::resetCell(const Connection& c, const wire::CellResetRequest& request) {
  if (!(request.loss_fraction() >= 0.0 && request.loss_fraction() < 1.0)) {
    return Error::format(ErrorKind::kInvalidArgument, "loss_fraction {} is outside [0, 1)", request.loss_fraction());
  }
  CellSetup setup;
  if (request.has_delay_ms()) setup.delay_ms = request.delay_ms();
  setup.loss_fraction = request.loss_fraction();
  return afterReset(c, cell_->reset(setup));
}

Status ServerCore::resetCalibrationCell(const Connection& c, const wire::CellResetCalibrationRequest& request) {
  CalibrationCellConditions setup;
  if (const Status s = read(request.robot_errors(), setup.robot_errors, "cell_reset_calibration.robot_errors"); !s.ok()) {
    return s;
  }
  setup.seed = request.seed();
  return afterReset(c, cell_->resetForCalibration(setup));
}

Status ServerCore::resetTrackingCell(const Connection& c, const wire::CellResetTrackingRequest& request) {
  TrackingCellConditions setup;
  if (const Status s = read(request.seam(), setup.seam, "cell_reset_tracking.seam"); !s.ok()) return s;
  if (const Status s = read(request.robot_errors(), setup.robot_errors, "cell_reset_tracking.robot_errors"); !s.ok()) {
    return s;
  }
  const std::pair<const char*, double> fractions[] = {{"reorder_fraction", request.reorder_fraction()},
                                                      {"loss_fraction", request.loss_fraction()}};
  for (const auto& [name, value] : fractions) {
    if (!(value >= 0.0 && value < 1.0)) {
      return Error::format(ErrorKind::kInvalidArgument, "cell_reset_tracking.{} {} is outside [0, 1)", name, value);
    }
  }
  setup.compensate = request.compensate();
  setup.reorder_fraction = request.reorder_fraction();
  setup.loss_fraction = request.loss_fraction();
  return afterReset(c, cell_->resetForTracking(setup));
}

Status ServerCore::afterReset(const Connection& c, const Status& made) {
  if (!made.ok()) return made;
  joints_.clear();
  triggers_.clear();
  results_.clear();
  resting_.reset();
  new_triggers_.clear();
  for (auto& [id, other] : connections_) {
    other->joint_cursor = other->trigger_cursor = other->result_cursor = 0;
    other->joints_dropped = other->triggers_dropped = other->results_dropped = 0;
    if (other->sleep && other->id != c.id) {
      const std::uint64_t request_id = other->sleep->request_id;
      other->sleep.reset();
      sendError(*other, request_id, Error(ErrorKind::kRefused, "the cell was reset while this sleep waited"));
    }
  }
  pump();
  log(fmt::format("connection {} made a fresh cell", c.id));
  return {};
}

void ServerCore::dispatch(Connection& c, const wire::Request& rq, wire::Reply& reply) {
  using R = wire::Request;
  Listener& l = listeners_[c.listener];
  const auto fail = [&](const Status& s) {
    if (!s.ok()) write(s.error(), *reply.mutable_error());
    return !s.ok();
  };
  IRobot* const r = robot(c);
  const auto needRobot = [&] { return r == nullptr && fail(unsupported(c, "robot")); };
  const auto ownRobot = [&](std::string_view call) { return needRobot() || fail(requireOwner(c, call)); };

  switch (rq.call_case()) {
    // ---- session --------------------------------------------------------------------------
    case R::kAcquireOwnership: {
      if (l.owner != c.id) {
        const auto owner = connections_.find(l.owner);
        if (l.owner != 0 && owner != connections_.end()) {
          fail(Error::format(ErrorKind::kRefused, "the {} is owned by {}", deviceName(l), who(*owner->second)));
          return;
        }
        if (resting_ && resting_->listener == c.listener) {
          fail(Error::format(ErrorKind::kRefused,
                             "the {} of the previous owner is still coming to rest: ask again in a moment",
                             deviceName(l)));
          return;
        }
        l.owner = c.id;
        log(fmt::format("{} owns the {}", who(c), deviceName(l)));
      }
      reply.mutable_acquire_ownership();
      return;
    }
    case R::kReleaseOwnership:
      if (l.owner != c.id) {
        fail(Error::format(ErrorKind::kRefused, "connection {} does not own the {}", c.id, deviceName(l)));
        return;
      }
      releaseOwnership(l, fmt::format("its owner, connection {}, released it", c.id));
      reply.mutable_release_ownership();
      return;
    case R::kHeartbeat: {
      IClock* clk = clock(c);
      reply.mutable_heartbeat()->set_t_ns(clk != nullptr ? clk->now() : 0);
      return;
    }
    case R::kGoodbye:
      if (l.owner == c.id) releaseOwnership(l, fmt::format("its owner, connection {}, said goodbye", c.id));
      reply.mutable_goodbye();
      finish(c, "goodbye");
      return;

    // ---- robot ----------------------------------------------------------------------------
    case R::kRobotInfo: {
      if (needRobot()) return;
      const Result<RobotInfo> info = r->info();
      if (fail(info.ok() ? Status{} : Status(info.error()))) return;
      write(*info, *reply.mutable_robot_info()->mutable_info());
      return;
    }
    case R::kRobotStatus: {
      if (needRobot()) return;
      Result<RobotStatus> status = r->status();
      if (fail(status.ok() ? Status{} : Status(status.error()))) return;
      status->samples_dropped += static_cast<std::size_t>(c.joints_dropped + joints_.lost(c.joint_cursor));
      write(*status, *reply.mutable_robot_status()->mutable_status());
      return;
    }
    case R::kRobotHereJoints: {
      if (needRobot()) return;
      const Result<JointVector> q = r->here();
      if (fail(q.ok() ? Status{} : Status(q.error()))) return;
      write(*q, *reply.mutable_robot_here_joints()->mutable_q_rad());
      return;
    }
    case R::kRobotHereTool: {
      if (needRobot()) return;
      Tool tool;
      Frame frame;
      if (fail(read(rq.robot_here_tool().tool(), tool, "tool")) || fail(read(rq.robot_here_tool().frame(), frame, "frame"))) {
        return;
      }
      const Result<Pose> pose = r->here(tool, frame);
      if (fail(pose.ok() ? Status{} : Status(pose.error()))) return;
      write(*pose, *reply.mutable_robot_here_tool()->mutable_t_f_t());
      return;
    }
    case R::kRobotEnablePower:
      if (ownRobot("enablePower") || fail(r->enablePower())) return;
      reply.mutable_robot_enable_power();
      return;
    case R::kRobotDisablePower:
      if (ownRobot("disablePower") || fail(r->disablePower())) return;
      reply.mutable_robot_disable_power();
      return;
    case R::kRobotMoveJoints: {
      if (ownRobot("moveJ")) return;
      JointVector target;
      JointMotion motion;
      if (fail(read(rq.robot_move_joints().target_rad(), target, "target_rad"))) return;
      read(rq.robot_move_joints().motion(), motion);
      if (fail(r->moveJ(target, motion))) return;
      reply.mutable_robot_move_joints();
      return;
    }
    case R::kRobotMoveToolJoints: {
      if (ownRobot("moveJ")) return;
      const wire::RobotMoveToolJointsRequest& m = rq.robot_move_tool_joints();
      Pose T_F_T;
      Tool tool;
      Frame frame;
      JointMotion motion;
      if (fail(read(m.t_f_t(), T_F_T, "T_F_T")) || fail(read(m.tool(), tool, "tool")) ||
          fail(read(m.frame(), frame, "frame"))) {
        return;
      }
      read(m.motion(), motion);
      if (fail(r->moveJ(T_F_T, tool, frame, motion))) return;
      reply.mutable_robot_move_tool_joints();
      return;
    }
    case R::kRobotMoveLinear: {
      if (ownRobot("moveL")) return;
      const wire::RobotMoveLinearRequest& m = rq.robot_move_linear();
      Pose T_F_T;
      Tool tool;
      Frame frame;
      MotionDescriptor motion;
      if (fail(read(m.t_f_t(), T_F_T, "T_F_T")) || fail(read(m.tool(), tool, "tool")) ||
          fail(read(m.frame(), frame, "frame"))) {
        return;
      }
      read(m.motion(), motion);
      if (fail(r->moveL(T_F_T, tool, frame, motion))) return;
      reply.mutable_robot_move_linear();
      return;
    }
    case R::kRobotStartTrajectory: {
      if (ownRobot("startTrajectory")) return;
      const wire::RobotStartTrajectoryRequest& m = rq.robot_start_trajectory();
      Tool tool;
      Frame frame;
      std::vector<PathPoint> points;
      if (fail(read(m.tool(), tool, "tool")) || fail(read(m.frame(), frame, "frame")) ||
          fail(readPoints(m.points(), points))) {
        return;
      }
      if (fail(r->startTrajectory(tool, frame, points))) return;
      reply.mutable_robot_start_trajectory();
      return;
    }
    case R::kRobotAppendTrajectory: {
      if (ownRobot("appendTrajectory")) return;
      std::vector<PathPoint> points;
      if (fail(readPoints(rq.robot_append_trajectory().points(), points))) return;
      if (fail(r->appendTrajectory(points))) return;
      reply.mutable_robot_append_trajectory();
      return;
    }
    case R::kRobotOscillate: {
      if (ownRobot("oscillate")) return;
      const wire::RobotOscillateRequest& m = rq.robot_oscillate();
      Tool tool;
      Frame frame;
      OscillationMove move;
      if (fail(read(m.tool(), tool, "tool")) || fail(read(m.frame(), frame, "frame"))) return;
      read(m.move(), move);
      if (fail(r->oscillate(tool, frame, move))) return;
      reply.mutable_robot_oscillate();
      return;
    }
    case R::kRobotStop:
      if (ownRobot("stop") || fail(r->stop())) return;
      reply.mutable_robot_stop();
      return;
    case R::kRobotDrainJointSamples: {
      if (needRobot()) return;
      pump();
      auto& out = *reply.mutable_robot_drain_joint_samples();
      const std::size_t n = std::min<std::size_t>(rq.robot_drain_joint_samples().max_samples(), drainLimit(kJointSampleBytes));
      joints_.read(c.joint_cursor, c.joints_dropped, n, [&](const JointSample& s) {
        write(s, *out.add_samples());
        return true;
      });
      return;
    }
    case R::kRobotSetTriggerSchedule: {
      if (ownRobot("setTriggerSchedule")) return;
      TriggerSchedule schedule;
      read(rq.robot_set_trigger_schedule().schedule(), schedule);
      if (fail(r->setTriggerSchedule(schedule))) return;
      reply.mutable_robot_set_trigger_schedule();
      return;
    }
    case R::kRobotDrainTriggerEvents: {
      if (needRobot()) return;
      pump();
      auto& out = *reply.mutable_robot_drain_trigger_events();
      const std::size_t n = std::min<std::size_t>(rq.robot_drain_trigger_events().max_events(), drainLimit(kTriggerEventBytes));
      triggers_.read(c.trigger_cursor, c.triggers_dropped, n, [&](const TriggerEvent& e) {
        write(e, *out.add_events());
        return true;
      });
      return;
    }

    // ---- sensor ---------------------------------------------------------------------------
    case R::kSensorInfo: {
      ISensor* s = sensor(c);
      if (s == nullptr) return (void)fail(unsupported(c, "sensor"));
      const Result<SensorInfo> info = s->info();
      if (fail(info.ok() ? Status{} : Status(info.error()))) return;
      write(*info, *reply.mutable_sensor_info()->mutable_info());
      return;
    }
    case R::kSensorStart: {
      ISensor* s = sensor(c);
      if (s == nullptr) return (void)fail(unsupported(c, "sensor"));
      SensorMode mode = SensorMode::kTriggered;
      if (fail(requireOwner(c, "start")) || fail(read(rq.sensor_start().mode(), mode, "mode")) || fail(s->start(mode))) {
        return;
      }
      reply.mutable_sensor_start();
      return;
    }
    case R::kSensorStop: {
      ISensor* s = sensor(c);
      if (s == nullptr) return (void)fail(unsupported(c, "sensor"));
      if (fail(requireOwner(c, "stop")) || fail(s->stop())) return;
      reply.mutable_sensor_stop();
      return;
    }
    case R::kSensorDrainResults: {
      if (sensor(c) == nullptr) return (void)fail(unsupported(c, "sensor"));
      pump();
      auto& out = *reply.mutable_sensor_drain_results();
      const std::size_t budget = config_.max_frame_bytes - std::min(config_.max_frame_bytes, kFrameReserveBytes);
      std::size_t used = 0;
      wire::SensorResult one;
      results_.read(c.result_cursor, c.results_dropped, rq.sensor_drain_results().max_results(),
                    [&](const SensorResult& result) {
                      one.Clear();
                      write(result, one);
                      const std::size_t size = one.ByteSizeLong() + 8;
                      if (used + size > budget && out.results_size() > 0) return false;
                      used += size;
                      out.add_results()->Swap(&one);
                      return true;
                    });
      return;
    }

    // ---- laser ----------------------------------------------------------------------------
    case R::kLaserStatus: {
      ILaser* z = laser(c);
      if (z == nullptr) return (void)fail(unsupported(c, "laser"));
      const Result<LaserStatus> status = z->status();
      if (fail(status.ok() ? Status{} : Status(status.error()))) return;
      write(*status, *reply.mutable_laser_status()->mutable_status());
      return;
    }
    case R::kLaserSelectStation: {
      ILaser* z = laser(c);
      if (z == nullptr) return (void)fail(unsupported(c, "laser"));
      if (fail(requireOwner(c, "selectStation")) || fail(z->selectStation(rq.laser_select_station().station()))) return;
      reply.mutable_laser_select_station();
      return;
    }
    case R::kLaserSetPilot: {
      ILaser* z = laser(c);
      if (z == nullptr) return (void)fail(unsupported(c, "laser"));
      if (fail(requireOwner(c, "setPilot")) || fail(z->setPilot(rq.laser_set_pilot().on()))) return;
      reply.mutable_laser_set_pilot();
      return;
    }
    case R::kLaserSetPower: {
      ILaser* z = laser(c);
      if (z == nullptr) return (void)fail(unsupported(c, "laser"));
      if (fail(requireOwner(c, "setPower")) || fail(z->setPower(rq.laser_set_power().watts()))) return;
      reply.mutable_laser_set_power();
      return;
    }
    case R::kLaserFire: {
      ILaser* z = laser(c);
      if (z == nullptr) return (void)fail(unsupported(c, "laser"));
      if (fail(requireOwner(c, "fire")) || fail(z->fire(rq.laser_fire().on()))) return;
      reply.mutable_laser_fire();
      return;
    }

    // ---- camera ---------------------------------------------------------------------------
    case R::kCameraInfo: {
      ICamera* k = camera(c);
      if (k == nullptr) return (void)fail(unsupported(c, "camera"));
      const Result<CameraInfo> info = k->info();
      if (fail(info.ok() ? Status{} : Status(info.error()))) return;
      write(*info, *reply.mutable_camera_info()->mutable_info());
      return;
    }
    case R::kCameraCapture: {
      ICamera* k = camera(c);
      if (k == nullptr) return (void)fail(unsupported(c, "camera"));
      const Result<Image> image = k->capture();
      if (fail(image.ok() ? Status{} : Status(image.error()))) return;
      write(*image, *reply.mutable_camera_capture()->mutable_image());
      return;
    }

    // ---- clock ----------------------------------------------------------------------------
    case R::kClockNow: {
      IClock* clk = clock(c);
      if (clk == nullptr) return (void)fail(unsupported(c, "clock"));
      reply.mutable_clock_now()->set_t_ns(clk->now());
      return;
    }
    case R::kClockSleepUntil:
      beginSleep(c, rq, reply);
      return;

    // ---- the controls of a test cell ------------------------------------------------------
    case R::kCellReset:
    case R::kCellPressEmergencyStop:
    case R::kCellTrueDelay:
    case R::kCellTrueAcquisition:
    case R::kCellTrueResultsLost:
    case R::kCellSeamStart:
    case R::kCellResetCalibration:
    case R::kCellCalibrationSetup:
    case R::kCellResetTracking:
    case R::kCellTrackingJob:
    case R::kCellTrueFocalPoints:
    case R::kCellFollowWorld:
      break;

    case R::kHello:
    case R::CALL_NOT_SET:
      return;  // handled before the dispatch
  }

  if (!l.services.cell_control || !cell_->offersCellControl()) return (void)fail(unsupported(c, "test-cell controls"));
  switch (rq.call_case()) {
    case R::kCellReset:
      if (fail(requireOwner(c, "reset")) || fail(resetCell(c, rq.cell_reset()))) return;
      reply.mutable_cell_reset();
      return;
    case R::kCellPressEmergencyStop:
      if (fail(requireOwner(c, "pressEmergencyStop")) || fail(cell_->pressEmergencyStop())) return;
      reply.mutable_cell_press_emergency_stop();
      return;
    case R::kCellTrueDelay: {
      const Result<std::optional<Nanoseconds>> delay = cell_->trueDelayNs();
      if (fail(delay.ok() ? Status{} : Status(delay.error()))) return;
      auto& out = *reply.mutable_cell_true_delay();
      out.set_known(delay->has_value());
      out.set_delay_ns(delay->value_or(0));
      return;
    }
    case R::kCellTrueAcquisition: {
      const Result<std::optional<TrueAcquisition>> a = cell_->trueAcquisition(rq.cell_true_acquisition().index());
      if (fail(a.ok() ? Status{} : Status(a.error()))) return;
      auto& out = *reply.mutable_cell_true_acquisition();
      out.set_found(a->has_value());
      if (a->has_value()) {
        out.set_t_acquisition_ns((*a)->t_acquisition_ns);
        write((*a)->ideal_features, *out.mutable_ideal_features());
      }
      return;
    }
    case R::kCellTrueResultsLost: {
      const Result<std::uint64_t> lost = cell_->trueResultsLost();
      if (fail(lost.ok() ? Status{} : Status(lost.error()))) return;
      reply.mutable_cell_true_results_lost()->set_lost(*lost);
      return;
    }
    case R::kCellSeamStart: {
      const Result<SeamStart> start = cell_->seamStart();
      if (fail(start.ok() ? Status{} : Status(start.error()))) return;
      write(start->sensor_tool, *reply.mutable_cell_seam_start()->mutable_sensor_tool());
      write(start->T_B_S_start, *reply.mutable_cell_seam_start()->mutable_t_b_s_start());
      return;
    }
    default:
      return dispatchTestCell(c, rq, reply);
  }
}

void ServerCore::dispatchTestCell(Connection& c, const wire::Request& rq, wire::Reply& reply) {
  using R = wire::Request;
  const auto fail = [&](const Status& s) {
    if (!s.ok()) write(s.error(), *reply.mutable_error());
    return !s.ok();
  };
  switch (rq.call_case()) {
    case R::kCellResetCalibration:
      if (fail(requireOwner(c, "resetForCalibration")) || fail(resetCalibrationCell(c, rq.cell_reset_calibration()))) {
        return;
      }
      reply.mutable_cell_reset_calibration();
      return;
    case R::kCellCalibrationSetup: {
      const Result<CalibrationCellKnowledge> known = cell_->calibrationCell();
      if (fail(known.ok() ? Status{} : Status(known.error()))) return;
      wire::CellCalibrationSetupReply& out = *reply.mutable_cell_calibration_setup();
      write(known->setup, *out.mutable_setup());
      if (known->T_N_L) write(*known->T_N_L, *out.mutable_truth()->mutable_t_n_l());
      if (known->T_N_S) write(*known->T_N_S, *out.mutable_truth()->mutable_t_n_s());
      if (known->T_L_S) write(*known->T_L_S, *out.mutable_truth()->mutable_t_l_s());
      out.set_cell_key(known->key);
      return;
    }
    case R::kCellResetTracking:
      if (fail(requireOwner(c, "resetForTracking")) || fail(resetTrackingCell(c, rq.cell_reset_tracking()))) return;
      reply.mutable_cell_reset_tracking();
      return;
    case R::kCellTrackingJob: {
      const Result<TrackingCellKnowledge> known = cell_->trackingCell();
      if (fail(known.ok() ? Status{} : Status(known.error()))) return;
      wire::CellTrackingJobReply& out = *reply.mutable_cell_tracking_job();
      write(known->job, *out.mutable_job());
      write(known->reference_config, *out.mutable_reference_config());
      if (known->true_seam) write(*known->true_seam, *out.mutable_true_seam());
      return;
    }
    case R::kCellTrueFocalPoints: {
      const Result<std::vector<FocalSample>> focal = cell_->trueFocalPoints();
      if (fail(focal.ok() ? Status{} : Status(focal.error()))) return;
      wire::CellTrueFocalPointsReply& out = *reply.mutable_cell_true_focal_points();
      out.set_total(focal->size());
      const std::uint64_t from = rq.cell_true_focal_points().from();
      const std::size_t limit = drainLimit(kFocalSampleBytes);
      for (std::uint64_t i = from; i < focal->size() && i - from < limit; ++i) {
        write((*focal)[static_cast<std::size_t>(i)], *out.add_samples());
      }
      return;
    }
    case R::kCellFollowWorld: {
      WorldStep step;
      if (fail(requireOwner(c, "followWorld")) || fail(read(rq.cell_follow_world(), step))) return;
      const Result<Nanoseconds> now = cell_->followWorld(step);
      if (fail(now.ok() ? Status{} : Status(now.error()))) return;
      // The sensor's results of the cycles, for the hosts that drain them.
      pump();
      reply.mutable_cell_follow_world()->set_t_ns(*now);
      return;
    }
    default:
      return;
  }
}

}  // namespace rlw::remote::detail

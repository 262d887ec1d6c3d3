// tracking_run.cpp — real-time teaching and tracking on a cell through its interfaces
// (rlw/tracking/tracking_run.hpp; thesis 6.3, 6.6.1–6.6.2).
#include "rlw/tracking/tracking_run.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "rlw/interfaces/trigger_schedule.hpp"
#include "rlw/motion/stop_reason.hpp"
#include "rlw/tracking/orientation_correction.hpp"

namespace rlw {

std::string_view toString(TrackingMode mode) noexcept {
  switch (mode) {
    case TrackingMode::kRealTimeTeach: return "realtime-teach";
    case TrackingMode::kRealTimeTrack: return "realtime-track";
  }
  return "unknown";
}

Result<TrackingMode> trackingModeFromName(std::string_view name) {
  if (name == "realtime-teach") return TrackingMode::kRealTimeTeach;
  if (name == "realtime-track") return TrackingMode::kRealTimeTrack;
  return Error::format(ErrorKind::kNotFound, "unknown tracking mode '{}'; modes are: realtime-teach, realtime-track",
                       name);
}

Status TrackingJob::validate() const noexcept {
  if (!nominal) return Error(ErrorKind::kInvalidArgument, "the tracking job has no nominal trajectory");
  if (const Status s = sensor_motion.validate(); !s) return s;
  if (const Status s = laser_approach.validate(); !s) return s;
  if (const Status s = approach.validate(); !s) return s;
  if (!(std::isfinite(nominal_spacing_mm) && nominal_spacing_mm > 0.0)) {
    return Error::format(ErrorKind::kInvalidArgument, "nominal_spacing_mm {} must be positive", nominal_spacing_mm);
  }
  if (!(std::isfinite(trigger_rate_hz) && trigger_rate_hz > 0.0)) {
    return Error::format(ErrorKind::kInvalidArgument, "trigger rate {} Hz must be positive", trigger_rate_hz);
  }
  if (settle_ns < 0 || motion_timeout_ns <= 0) {
    return Error(ErrorKind::kInvalidArgument, "the settling time must be >= 0 and the motion timeout positive");
  }
  if (const Status s = sync.validate(); !s) return s;
  return sensor_spec.validate();
}

namespace {

/// The interlocks and the station: the laser may fire only when they allow it.
Status laserReady(ILaser& laser) {
  const Result<LaserStatus> status = laser.status();
  if (!status.ok()) return status.error();
  if (!status->door_closed) return Error(ErrorKind::kRefused, "laser interlock open: the station door is open");
  if (status->emergency_stop) return Error(ErrorKind::kRefused, "laser interlock open: the emergency stop is engaged");
  return {};
}

class TrackingSession {
 public:
  TrackingSession(IRobot& robot, ISensor& sensor, ILaser& laser, IClock& clock, ISeamTracker& tracker,
                  const TrackingJob& job, Synchroniser& sync, Nanoseconds cycle_ns, TrackingReport& report)
      : robot_(robot),
        sensor_(sensor),
        laser_(laser),
        clock_(clock),
        tracker_(tracker),
        job_(job),
        sync_(sync),
        cycle_ns_(cycle_ns),
        report_(report) {
    pending_.reserve(1024);
  }

  /// One controller cycle: the streams into the synchroniser, its observations into the tracker,
  /// the tracker's path points into pending_.
  Status cycle() {
    if (const Status s = clock_.sleepFor(cycle_ns_); !s) return s;
    for (;;) {
      const Result<std::size_t> n = robot_.drainJointSamples(joints_);
      if (!n.ok()) return n.error();
      for (std::size_t i = 0; i < *n; ++i) {
        sync_.addJointSample(joints_[i]);
        watchJoints(joints_[i]);
      }
      if (*n < joints_.size()) break;
    }
    for (;;) {
      const Result<std::size_t> n = robot_.drainTriggerEvents(triggers_);
      if (!n.ok()) return n.error();
      for (std::size_t i = 0; i < *n; ++i) sync_.addTrigger(triggers_[i]);
      if (*n < triggers_.size()) break;
    }
    for (;;) {
      const Result<std::size_t> n = sensor_.drainResults(results_);
      if (!n.ok()) return n.error();
      report_.results += *n;
      for (std::size_t i = 0; i < *n; ++i) sync_.addResult(results_[i]);
      if (*n < results_.size()) break;
    }
    for (;;) {
      const std::size_t n = sync_.placeReady(placed_);
      for (std::size_t i = 0; i < n; ++i) {
        const TrackerVerdict verdict = tracker_.addObservation(placed_[i]);
        if (job_.keep_observations) report_.observations.push_back({placed_[i], verdict});
      }
      if (n < placed_.size()) break;
    }
    takePoints();
    const TrackerProgress progress = tracker_.progress();
    if (welding_ && !progress.finished && progress.has_path) {
      report_.min_reach_ahead_mm = std::min(report_.min_reach_ahead_mm, progress.reach_ahead_mm);
    }
    if (job_.on_cycle) job_.on_cycle(progress);
    return {};
  }

  void takePoints() {
    for (;;) {
      const std::size_t n = tracker_.takePathPoints(points_);
      pending_.insert(pending_.end(), points_.begin(), points_.begin() + static_cast<std::ptrdiff_t>(n));
      if (n < points_.size()) break;
    }
  }

  /// Cycles until the robot rests (and `settle_ns` more); kRefused when the motion did not
  /// complete, kTimeout after the job's motion timeout. `each` runs after every cycle.
  template <typename Each>
  Status untilAtRest(Nanoseconds settle_ns, Each each) {
    const Nanoseconds deadline = clock_.now() + job_.motion_timeout_ns;
    for (;;) {
      if (const Status s = cycle(); !s) return s;
      if (const Status s = each(); !s) return s;
      const Result<RobotStatus> status = robot_.status();
      if (!status.ok()) return status.error();
      if (!status->moving) {
        if (status->last_stop != StopReason::kCompleted) {
          return status->last_error ? *status->last_error
                                    : Error::format(ErrorKind::kRefused, "the motion did not complete: {}",
                                                    toString(status->last_stop));
        }
        break;
      }
      if (clock_.now() > deadline) {
        return Error::format(ErrorKind::kTimeout, "a motion of the tracking run took more than {:.0f} s",
                             nsToSeconds(job_.motion_timeout_ns));
      }
    }
    const Nanoseconds until = clock_.now() + settle_ns;
    while (clock_.now() < until) {
      if (const Status s = cycle(); !s) return s;
    }
    return {};
  }
  Status untilAtRest(Nanoseconds settle_ns) {
    return untilAtRest(settle_ns, [] { return Status{}; });
  }

  /// Appends what fits of pending_ to the running trajectory.
  Status appendPending() {
    if (pending_.empty() || closed_) return {};
    const Result<RobotStatus> status = robot_.status();
    if (!status.ok()) return status.error();
    if (status->decelerating_to_end || !status->moving) {
      refuse();
      return {};
    }
    const std::size_t n = std::min(pending_.size(), status->buffer_room);
    if (n == 0) return {};
    const Status appended = robot_.appendTrajectory(std::span<const PathPoint>(pending_.data(), n));
    if (!appended) {
      if (appended.error().kind() != ErrorKind::kRefused) return appended;
      refuse();  // the final deceleration began in between: the rest cannot be added any more
      return {};
    }
    report_.path_points_appended += n;
    pending_.erase(pending_.begin(), pending_.begin() + static_cast<std::ptrdiff_t>(n));
    return {};
  }

  /// The weld trajectory through pending_, from its first point, where the laser is.
  Status startWeld() {
    const std::size_t n = std::min(pending_.size(), capacity_);
    if (const Status s = robot_.startTrajectory(job_.laser_tool, job_.frame, std::span<const PathPoint>(pending_.data(), n));
        !s) {
      return s;
    }
    report_.path_points_appended += n;
    pending_.erase(pending_.begin(), pending_.begin() + static_cast<std::ptrdiff_t>(n));
    report_.t_weld_start_ns = clock_.now();
    welding_ = true;
    report_.min_reach_ahead_mm = std::numeric_limits<double>::infinity();
    return {};
  }

  /// During the weld: the interlocks must stay closed; one that opened has already put the light
  /// out, and the robot is stopped.
  Status watchLaser() {
    const Status ready = laserReady(laser_);
    if (ready) return {};
    (void)robot_.stop();
    return ready;
  }

  /// Stops the robot after a failure and waits (bounded) until it rests.
  void stopAfterFailure() {
    (void)robot_.stop();
    for (int i = 0; i < 2000; ++i) {
      const Result<RobotStatus> status = robot_.status();
      if (!status.ok() || !status->moving) return;
      if (!clock_.sleepFor(cycle_ns_)) return;
    }
  }

  void setCapacity(std::size_t capacity) { capacity_ = capacity; }
  void setLimits(const JointLimits& limits) { limits_ = limits; }
  std::vector<PathPoint>& pending() { return pending_; }
  bool closed() const { return closed_; }

 private:
  /// The desired joint velocity's change over consecutive cycles against the acceleration limits.
  void watchJoints(const JointSample& sample) {
    if (have_previous_ && sample.cycle == previous_.cycle + 1) {
      const double dt = nsToSeconds(sample.t_ns - previous_.t_ns);
      for (int j = 0; j < kJointCount; ++j) {
        const double ratio = std::abs(sample.qd_desired_rad_s[j] - previous_.qd_desired_rad_s[j]) /
                             (limits_.max_acceleration_rad_s2[j] * dt);
        report_.max_joint_acceleration_ratio = std::max(report_.max_joint_acceleration_ratio, ratio);
      }
    }
    previous_ = sample;
    have_previous_ = true;
  }

  void refuse() {
    closed_ = true;
    report_.path_points_refused += pending_.size();
    pending_.clear();
  }

  IRobot& robot_;
  ISensor& sensor_;
  ILaser& laser_;
  IClock& clock_;
  ISeamTracker& tracker_;
  const TrackingJob& job_;
  Synchroniser& sync_;
  Nanoseconds cycle_ns_;
  TrackingReport& report_;
  std::array<JointSample, 64> joints_{};
  std::array<TriggerEvent, 64> triggers_{};
  std::array<SensorResult, 32> results_{};
  std::array<SeamObservation, 32> placed_{};
  std::array<PathPoint, 64> points_{};
  std::vector<PathPoint> pending_;
  std::size_t capacity_ = 0;
  JointLimits limits_;
  JointSample previous_{};
  bool have_previous_ = false;
  bool welding_ = false;
  bool closed_ = false;
};

/// The sensor's path along the nominal trajectory from its start to arc length `to_mm`.
std::vector<PathPoint> nominalPass(const TrackingJob& job, double to_mm) {
  const SeamModel& nominal = *job.nominal;
  std::vector<PathPoint> points;
  const auto steps = static_cast<std::size_t>(std::ceil(to_mm / job.nominal_spacing_mm - 1e-9));
  for (std::size_t i = 1; i <= steps; ++i) {
    const double s = std::min(to_mm, static_cast<double>(i) * job.nominal_spacing_mm);
    points.push_back({nominal.frame(nominal.locationAtArcLength(s)), job.sensor_motion, Equipment{}});
  }
  return points;
}

}  // namespace

Result<TrackingReport> runSeamTracking(IRobot& robot, ISensor& sensor, ILaser& laser, IClock& clock,
                                       ISeamTracker& tracker, const TrackingJob& job) {
  if (const Status s = job.validate(); !s) return s.error();
  const Result<RobotInfo> info = robot.info();
  if (!info.ok()) return info.error();
  if (const Status s = laserReady(laser); !s) return s.error();
  SynchroniserConfig sync_config = job.sync;
  sync_config.place_offsheet = true;  // the tracker accounts for every result
  Result<Synchroniser> sync = Synchroniser::create(info->spec, job.sensor_tool, job.frame, job.sensor_spec, sync_config);
  if (!sync.ok()) return sync.error();
  if (job.model) sync->useModel(*job.model);
  TrackingSetup setup;
  setup.nominal = job.nominal;
  setup.frame = job.frame;
  setup.T_N_S = job.sensor_tool.T_N_T;
  setup.T_N_L = job.laser_tool.T_N_T;
  setup.correct_orientation = job.mode == TrackingMode::kRealTimeTrack;
  if (const Status s = tracker.begin(setup); !s) return s.error();

  TrackingReport report;
  report.look_ahead_mm = lookAheadDistance(setup.T_N_S, setup.T_N_L);
  TrackingSession session(robot, sensor, laser, clock, tracker, job, *sync, info->cycle_time_ns, report);
  session.setCapacity(info->trajectory_capacity);
  session.setLimits(info->spec.limits);
  const SeamModel& nominal = *job.nominal;

  // To the start of the nominal trajectory with the sensor tool, at rest.
  if (const Status s = robot.enablePower(); !s) return s.error();
  const Pose T_F_S0 = nominal.frame(SeamLocation{0, 0.0});
  if (const Status s = robot.moveJ(T_F_S0, job.sensor_tool, job.frame, job.approach); !s) return s.error();
  if (const Status s = session.untilAtRest(job.settle_ns); !s) return s.error();
  if (const Status s = sensor.start(SensorMode::kTriggered); !s) return s.error();
  TriggerSchedule schedule;
  schedule.enabled = true;
  schedule.rate_hz = job.trigger_rate_hz;
  if (const Status s = robot.setTriggerSchedule(schedule); !s) {
    (void)sensor.stop();
    return s.error();
  }
  bool sensing = true;
  const auto stopSensing = [&]() -> Status {
    if (!sensing) return {};
    sensing = false;
    const Status off = robot.setTriggerSchedule(TriggerSchedule{});
    const Status stopped = sensor.stop();
    return !off ? off : stopped;
  };
  const auto collect = [&] {
    report.tracker = tracker.counters();
    report.placed = sync->placedCount();
    report.results_missing = sync->missingCount();
    for (std::size_t i = 0; i < kSyncDropReasonCount; ++i) {
      report.sync_dropped[i] = sync->droppedCount(static_cast<SyncDropReason>(i));
    }
    if (!std::isfinite(report.min_reach_ahead_mm)) report.min_reach_ahead_mm = 0.0;
  };
  const auto fail = [&](const Error& error) -> Result<TrackingReport> {
    session.stopAfterFailure();
    (void)stopSensing();
    report.error = error;
    report.t_end_ns = clock.now();
    collect();
    return report;
  };
  report.t_start_ns = clock.now();

  // The sensor pass: the first l mm (tracking) or the whole nominal trajectory (teaching).
  const double pass_mm = job.mode == TrackingMode::kRealTimeTrack ? std::min(report.look_ahead_mm, nominal.length())
                                                                  : nominal.length();
  const std::vector<PathPoint> pass = nominalPass(job, pass_mm);
  if (pass.empty()) return fail(Error(ErrorKind::kInvalidArgument, "the nominal trajectory has no length"));
  if (pass.size() > info->trajectory_capacity) {
    return fail(Error::format(ErrorKind::kInvalidArgument,
                              "the sensor pass has {} locations, the Tool Trajectory Buffer holds {}: raise "
                              "nominal_spacing_mm",
                              pass.size(), info->trajectory_capacity));
  }
  if (const Status s = robot.startTrajectory(job.sensor_tool, job.frame, pass); !s) return fail(s.error());
  if (const Status s = session.untilAtRest(0); !s) return fail(s.error());
  if (job.mode == TrackingMode::kRealTimeTeach) {
    tracker.finish();
    session.takePoints();
    if (const Status s = stopSensing(); !s) return fail(s.error());
  }
  if (session.pending().empty()) {
    return fail(Error::format(ErrorKind::kNotFound,
                              "no seam location was taken along the first {:.1f} mm of the nominal trajectory", pass_mm));
  }

  // The laser to the start of the actual seam, laser off; then the weld.
  const Pose first = session.pending().front().T_F_T;
  const Status approached = robot.moveL(first, job.laser_tool, job.frame, job.laser_approach);
  if (!approached && approached.error().kind() != ErrorKind::kInvalidArgument) return fail(approached.error());
  if (approached) {
    if (const Status s = session.untilAtRest(job.settle_ns); !s) return fail(s.error());
  }
  if (const Status s = laserReady(laser); !s) return fail(s.error());
  if (const Status s = laser.selectStation(job.laser_station); !s) return fail(s.error());
  if (const Status s = session.startWeld(); !s) return fail(s.error());
  const Status welded = session.untilAtRest(0, [&]() -> Status {
    if (const Status s = session.watchLaser(); !s) return s;
    return session.appendPending();
  });
  report.t_end_ns = clock.now();
  if (!welded) return fail(welded.error());
  if (const Status s = stopSensing(); !s) return fail(s.error());
  collect();
  report.completed = tracker.progress().finished && session.pending().empty() && report.path_points_refused == 0;
  return report;
}

}  // namespace rlw

// sine_experiment.cpp — running and analysing the sine experiment on a cell
// (rlw/sync/sine_experiment.hpp; thesis 6.5.2).
#include "rlw/sync/sine_experiment.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <unordered_map>

#include "rlw/kinematics/dgm.hpp"
#include "rlw/motion/stop_reason.hpp"

namespace rlw {
namespace {

// Drains everything the robot and the sensor have into the record.
Status drainAll(IRobot& robot, ISensor& sensor, SineExperimentRecord& record) {
  std::array<JointSample, 256> joints;
  std::array<TriggerEvent, 256> triggers;
  std::array<SensorResult, 64> results;
  for (;;) {
    const Result<std::size_t> n = robot.drainJointSamples(joints);
    if (!n.ok()) return n.error();
    record.joints.insert(record.joints.end(), joints.begin(), joints.begin() + static_cast<std::ptrdiff_t>(*n));
    if (*n < joints.size()) break;
  }
  for (;;) {
    const Result<std::size_t> n = robot.drainTriggerEvents(triggers);
    if (!n.ok()) return n.error();
    record.triggers.insert(record.triggers.end(), triggers.begin(), triggers.begin() + static_cast<std::ptrdiff_t>(*n));
    if (*n < triggers.size()) break;
  }
  for (;;) {
    const Result<std::size_t> n = sensor.drainResults(results);
    if (!n.ok()) return n.error();
    for (std::size_t i = 0; i < *n; ++i) record.results.push_back(std::move(results[i]));
    if (*n < results.size()) break;
  }
  return {};
}

}  // namespace

Result<SineExperimentRecord> runSineExperiment(IRobot& robot, ISensor& sensor, IClock& clock, const Tool& sensor_tool,
                                               const SineExperimentSettings& settings) {
  // The duration in seconds before any integer: 3 periods at 1e-10 Hz would overflow the
  // nanoseconds. A bound on it bounds the record (and the work of planning and analysing it). It is
  // checked before the oscillation's own bound (the same 600 s), whose message names no experiment.
  const double duration_s = static_cast<double>(settings.move.periods) / settings.move.frequency_hz;
  if (settings.move.frequency_hz > 0.0 && !(duration_s <= kMaxSineExperimentS)) {
    return Error::format(ErrorKind::kInvalidArgument,
                         "the sine experiment of {} periods at {:g} Hz would take {:.3g} s; at most {:g} s is allowed",
                         settings.move.periods, settings.move.frequency_hz, duration_s, kMaxSineExperimentS);
  }
  if (const Status s = settings.move.validate(); !s) return s.error();
  // y^S is −s_y: the motion must be along the sensor's y axis for the two series to compare.
  if (std::abs(settings.move.axis.normalized().dot(Eigen::Vector3d::UnitY())) < 1.0 - 1e-9) {
    return Error::format(ErrorKind::kInvalidArgument,
                         "the sine experiment moves the sensor along its y axis (the sensor measures s_y); the "
                         "axis ({}, {}, {}) is not y",
                         settings.move.axis.x(), settings.move.axis.y(), settings.move.axis.z());
  }
  if (!(settings.trigger_rate_hz > 0.0 && settings.trigger_rate_hz <= 10'000.0) || settings.drain_period_ns <= 0 ||
      settings.drain_period_ns > 1'000'000'000) {
    return Error::format(ErrorKind::kInvalidArgument,
                         "the sine experiment triggers at {:g} Hz (give (0, 10000] Hz) and drains every {:.1f} ms "
                         "(give (0, 1000] ms)",
                         settings.trigger_rate_hz, nsToMilliseconds(settings.drain_period_ns));
  }
  SineExperimentRecord record;
  const Result<Pose> start = robot.here(sensor_tool, Frame{});
  if (!start.ok()) return start.error();
  record.T_B_S0 = *start;
  // Discard what came before the experiment, then start the sensor before the first trigger, so
  // that every trigger of the record can have its result.
  if (const Status s = drainAll(robot, sensor, record); !s) return s.error();
  record.joints.clear();
  record.triggers.clear();
  record.results.clear();
  if (const Status s = sensor.start(settings.sensor_mode); !s) return s.error();
  const bool triggered = settings.sensor_mode == SensorMode::kTriggered;
  TriggerSchedule schedule;
  schedule.enabled = triggered;
  schedule.rate_hz = settings.trigger_rate_hz;
  if (const Status s = robot.setTriggerSchedule(schedule); !s) {
    (void)sensor.stop();  // the sensor stops again; the trigger schedule was refused unchanged
    return s.error();
  }
  // From here on, switch the triggers off and stop the sensor on every path.
  const auto finish = [&](Status outcome) -> Result<SineExperimentRecord> {
    const Status triggers_off = robot.setTriggerSchedule(TriggerSchedule{});
    const Status sensor_off = sensor.stop();
    if (!outcome) return outcome.error();  // the first error is the one to report
    if (!triggers_off) return triggers_off.error();
    if (!sensor_off) return sensor_off.error();
    return std::move(record);
  };
  if (const Status s = robot.oscillate(sensor_tool, Frame{}, settings.move); !s) return finish(s);
  // The oscillation takes periods / frequency; a robot still moving after twice that and a second
  // more has gone wrong.
  const Nanoseconds duration_ns = millisecondsToNs(1000.0 * duration_s);
  const Nanoseconds deadline_ns = clock.now() + 2 * duration_ns + 1'000'000'000;
  for (;;) {
    if (const Status s = clock.sleepFor(settings.drain_period_ns); !s) return finish(s);
    if (const Status s = drainAll(robot, sensor, record); !s) return finish(s);
    const Result<RobotStatus> status = robot.status();
    if (!status.ok()) return finish(status.error());
    if (!status->moving) {
      if (status->last_stop != StopReason::kCompleted) {
        return finish(status->last_error ? *status->last_error
                                         : Error::format(ErrorKind::kRefused,
                                                         "the sine motion did not complete: the robot stopped ({})",
                                                         toString(status->last_stop)));
      }
      break;
    }
    if (clock.now() > deadline_ns) {
      return finish(Error::format(ErrorKind::kTimeout,
                                  "the sine motion of {:.1f} s is still running after {:.1f} s",
                                  nsToSeconds(duration_ns), nsToSeconds(2 * duration_ns + 1'000'000'000)));
    }
  }
  // The last results arrive after the last trigger: wait for them.
  if (const Status s = robot.setTriggerSchedule(TriggerSchedule{}); !s) return finish(s);
  if (const Status s = clock.sleepFor(50'000'000); !s) return finish(s);
  if (const Status s = drainAll(robot, sensor, record); !s) return finish(s);
  return finish({});
}

Result<SineExperimentAnalysis> analyseSineExperiment(const SineExperimentRecord& record, const RobotSpec& robot,
                                                     const Tool& sensor_tool, const LaserLineSensorSpec& sensor,
                                                     const SineExperimentSettings& settings) {
  if (record.joints.size() < 4 || record.results.size() < 4) {
    return Error::format(ErrorKind::kInconclusive,
                         "the sine experiment recorded {} joint samples and {} sensor results; too few to analyse",
                         record.joints.size(), record.results.size());
  }
  const Pose T_S0_B = record.T_B_S0.inverse();
  const Eigen::Vector3d axis = settings.move.axis.normalized();
  // y^R: the sensor frame's displacement along the oscillation axis, from the measured joints.
  std::vector<TimedValue> robot_y;
  robot_y.reserve(record.joints.size());
  for (const JointSample& s : record.joints) {
    const Pose T_S0_S = T_S0_B * dgm(robot.geometry, s.q_measured_rad) * sensor_tool.T_N_T;
    robot_y.push_back({s.t_ns, T_S0_S.position().dot(axis)});
  }
  // y^S: −s_y of each onsheet result, at its trigger's time (or, free-running, its arrival time).
  std::vector<TimedValue> sensor_y;
  const bool triggered = settings.sensor_mode == SensorMode::kTriggered;
  std::unordered_map<std::uint64_t, Nanoseconds> trigger_time;  // by index: indices need not start at 0
  for (const TriggerEvent& t : record.triggers) trigger_time[t.index] = t.t_ns;
  for (const SensorResult& r : record.results) {
    if (!r.features.onsheet) continue;
    Nanoseconds t = r.t_received_ns;
    if (triggered) {
      const auto found = trigger_time.find(r.trigger_index);
      if (found == trigger_time.end()) continue;
      t = found->second;
    }
    sensor_y.push_back({t, -r.features.sy_mm});
  }
  std::sort(sensor_y.begin(), sensor_y.end(), [](const TimedValue& a, const TimedValue& b) { return a.t_ns < b.t_ns; });
  SineExperimentAnalysis out;
  out.results = record.results.size();
  Result<DelayEstimate> delay = estimateDelay(robot_y, sensor_y, settings.search);
  if (!delay.ok()) return delay.error();
  out.delay = std::move(*delay);

  // Synchronise every result with the estimate; the seam points' spread across the seam is the
  // residual.
  SynchroniserConfig config;
  // Free-running, ΔT is the offset from arrival to image and negative (the image comes first),
  // which the synchroniser does not take: it goes into the stand-in trigger times instead.
  config.delay_ns = triggered ? out.delay.delay_ns : 0;
  config.joint_capacity = record.joints.size() + 2;
  config.trigger_capacity = std::max<std::size_t>(record.triggers.size(), record.results.size()) + 2;
  config.pending_capacity = record.results.size() + 1;
  Result<Synchroniser> sync = Synchroniser::create(robot, sensor_tool, Frame{}, sensor, config);
  if (!sync.ok()) return sync.error();
  for (const JointSample& s : record.joints) sync->addJointSample(s);
  if (triggered) {
    for (const TriggerEvent& t : record.triggers) sync->addTrigger(t);
    for (const SensorResult& r : record.results) sync->addResult(r);
  } else {
    // Without triggers, the arrival time moved by ΔT stands in for the trigger time: t_S = t_recv + ΔT.
    for (const SensorResult& r : record.results) {
      sync->addTrigger({r.trigger_index, r.t_received_ns + out.delay.delay_ns});
      sync->addResult(r);
    }
  }
  std::vector<SeamObservation> placed(record.results.size() + 1);
  placed.resize(sync->placeReady(placed));
  out.placed = placed.size();
  out.dropped = sync->droppedTotal() + sync->waiting();
  for (std::size_t i = 0; i < kSyncDropReasonCount; ++i) out.dropped_by_reason[i] = sync->droppedCount(static_cast<SyncDropReason>(i));
  if (placed.empty()) return Error(ErrorKind::kInconclusive, "no sensor result could be synchronised");
  double mean = 0;
  for (const SeamObservation& o : placed) mean += (T_S0_B * o.T_F_G).position().dot(axis);
  mean /= static_cast<double>(placed.size());
  double sum2 = 0;
  for (const SeamObservation& o : placed) {
    const double e_um = 1000.0 * ((T_S0_B * o.T_F_G).position().dot(axis) - mean);
    out.residual_um.push_back({o.t_sensor_ns, e_um});
    out.residual_max_um = std::max(out.residual_max_um, std::abs(e_um));
    sum2 += e_um * e_um;
  }
  out.residual_rms_um = std::sqrt(sum2 / static_cast<double>(placed.size()));
  return out;
}

}  // namespace rlw

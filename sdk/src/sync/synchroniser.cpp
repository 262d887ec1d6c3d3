// synchroniser.cpp — pairing by trigger index, t_S = t_T + ΔT, joint interpolation and eq. 6.1
// (rlw/sync/synchroniser.hpp; thesis 6.5.1).
#include "rlw/sync/synchroniser.hpp"

#include <numeric>

#include "rlw/kinematics/dgm.hpp"
#include "rlw/sensor/seam_pose_in_sensor.hpp"

namespace rlw {

std::string_view toString(SyncDropReason reason) noexcept {
  switch (reason) {
    case SyncDropReason::kUnknownTrigger: return "unknown_trigger";
    case SyncDropReason::kStaleTrigger: return "stale_trigger";
    case SyncDropReason::kDuplicate: return "duplicate";
    case SyncDropReason::kSamplesGone: return "samples_gone";
    case SyncDropReason::kWaitedTooLong: return "waited_too_long";
    case SyncDropReason::kOffsheet: return "offsheet";
    case SyncDropReason::kSkipped: return "skipped";
  }
  return "unknown";
}

Status SynchroniserConfig::validate() const noexcept {
  if (delay_ns < 0) return Error::format(ErrorKind::kInvalidArgument, "sync delay {} ns must not be negative", delay_ns);
  if (joint_capacity < 2 || trigger_capacity < 1 || pending_capacity < 1) {
    return Error(ErrorKind::kInvalidArgument,
                 "synchroniser capacities: at least 2 joint samples, 1 trigger and 1 pending result");
  }
  return {};
}

Result<Synchroniser> Synchroniser::create(const RobotSpec& robot, const Tool& sensor_tool, const Frame& frame,
                                          const LaserLineSensorSpec& sensor, const SynchroniserConfig& config) {
  if (const Status valid = config.validate(); !valid) return valid.error();
  if (const Status valid = robot.validate(); !valid) return valid.error();
  if (const Status valid = sensor.validate(); !valid) return valid.error();
  return Synchroniser(robot, sensor_tool, frame, sensor, config);
}

Synchroniser::Synchroniser(const RobotSpec& robot, const Tool& sensor_tool, const Frame& frame,
                           const LaserLineSensorSpec& sensor, const SynchroniserConfig& config)
    : geometry_(robot.geometry),
      T_N_S_(sensor_tool.T_N_T),
      T_F_B_(frame.T_B_F.inverse()),
      sensor_(sensor),
      config_(config),
      joints_(config.joint_capacity),
      triggers_(config.trigger_capacity),
      pending_(config.pending_capacity) {}

void Synchroniser::addJointSample(const JointSample& sample) noexcept { joints_.push(sample); }

void Synchroniser::addTrigger(const TriggerEvent& event) noexcept { triggers_.record(event); }

void Synchroniser::addResult(const SensorResult& result) noexcept {
  if (result.skipped) {
    triggers_.answer(result.trigger_index);  // not missing, and a real result may still take it
    drop(SyncDropReason::kSkipped);
    return;
  }
  if (pending_size_ == pending_.size()) {
    triggers_.answer(pending_[pending_head_].trigger_index);  // it came: dropped, not missing
    drop(SyncDropReason::kWaitedTooLong);
    pending_head_ = (pending_head_ + 1) % pending_.size();
    --pending_size_;
  }
  pending_[(pending_head_ + pending_size_) % pending_.size()] = {result.trigger_index, result.features};
  ++pending_size_;
}

Synchroniser::Attempt Synchroniser::attempt(const Pending& result, SeamObservation& out) noexcept {
  Nanoseconds t_trigger = 0;
  switch (triggers_.find(result.trigger_index, t_trigger)) {
    case TriggerLookup::kFound: break;
    case TriggerLookup::kUnknown: drop(SyncDropReason::kUnknownTrigger); return Attempt::kDropped;
    case TriggerLookup::kStale: drop(SyncDropReason::kStaleTrigger); return Attempt::kDropped;
    case TriggerLookup::kTaken: drop(SyncDropReason::kDuplicate); return Attempt::kDropped;
  }
  const Nanoseconds t_sensor = t_trigger + config_.delay_ns;  // eq. 6.26
  JointVector q;
  switch (joints_.interpolate(t_sensor, q)) {  // eq. 6.27
    case BracketOutcome::kFound: break;
    case BracketOutcome::kTooLate:
    case BracketOutcome::kEmpty: return Attempt::kNotYet;
    case BracketOutcome::kTooEarly:
      triggers_.answer(result.trigger_index);
      drop(SyncDropReason::kSamplesGone);
      return Attempt::kDropped;
  }
  triggers_.take(result.trigger_index, t_trigger);
  if (!result.features.onsheet && !config_.place_offsheet) {
    drop(SyncDropReason::kOffsheet);
    return Attempt::kDropped;
  }
  out.trigger_index = result.trigger_index;
  out.t_trigger_ns = t_trigger;
  out.t_sensor_ns = t_sensor;
  out.q_measured_rad = q;
  out.features = result.features;
  out.T_F_S = T_F_B_ * (model_ ? model_->dgm(q) : dgm(geometry_, q)) * T_N_S_;
  out.T_F_G = result.features.onsheet ? out.T_F_S * seamPoseInSensor(result.features, sensor_)  // eq. 6.1
                                      : out.T_F_S;
  ++placed_;
  return Attempt::kPlaced;
}

std::size_t Synchroniser::placeReady(std::span<SeamObservation> out) noexcept {
  std::size_t written = 0;
  std::size_t kept = 0;
  const std::size_t count = pending_size_;
  for (std::size_t i = 0; i < count; ++i) {
    const Pending item = pending_[(pending_head_ + i) % pending_.size()];
    if (written == out.size()) {
      pending_[(pending_head_ + kept++) % pending_.size()] = item;  // no room in `out`: keep waiting
      continue;
    }
    switch (attempt(item, out[written])) {
      case Attempt::kPlaced: ++written; break;
      case Attempt::kNotYet: pending_[(pending_head_ + kept++) % pending_.size()] = item; break;
      case Attempt::kDropped: break;
    }
  }
  pending_size_ = kept;
  return written;
}

std::size_t Synchroniser::droppedTotal() const noexcept {
  return std::accumulate(dropped_.begin(), dropped_.end(), std::size_t{0});
}

}  // namespace rlw

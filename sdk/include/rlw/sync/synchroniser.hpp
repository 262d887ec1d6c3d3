// rlw/sync/synchroniser.hpp — Synchroniser: robot–sensor synchronisation (thesis 6.5.1). It pairs
// each sensor result with its trigger by index, takes the acquisition time t_S = t_T + ΔT
// (eq. 6.26), interpolates the measured joints at t_S (eq. 6.27, corrected weights, docs/errata.md), and computes the
// seam location T_F_G = T_F_B · DGM(q(t_S)) · T_N_S · T_S_G (eq. 6.1, with T_S_G of eq. 3.12 as
// corrected in docs/sensor.md).
//
// Feed it the three streams as they are drained — joint samples, trigger events, sensor results —
// and collect placed observations with placeReady(). A result whose t_S the joint stream has not
// reached yet waits (up to `pending_capacity` results); one that cannot be placed is dropped and
// counted by reason, never paired with the wrong joints; a result that never comes is counted as
// missing. No allocation after construction; the
// work per result is bounded (a bisection over the joint ring).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "rlw/core/result.hpp"
#include "rlw/core/units.hpp"
#include "rlw/geometry/pose.hpp"
#include "rlw/interfaces/joint_sample.hpp"
#include "rlw/interfaces/sensor_result.hpp"
#include "rlw/interfaces/trigger_event.hpp"
#include "rlw/kinematics/actual_robot_model.hpp"
#include "rlw/kinematics/robot_spec.hpp"
#include "rlw/motion/frame.hpp"
#include "rlw/motion/tool.hpp"
#include "rlw/sensor/laser_line_sensor_spec.hpp"
#include "rlw/sync/joint_sample_ring.hpp"
#include "rlw/sync/trigger_log.hpp"

namespace rlw {

/// Why a sensor result was not placed.
enum class SyncDropReason {
  kUnknownTrigger,   ///< its trigger index was never sent (or not yet logged)
  kStaleTrigger,     ///< its trigger is older than the trigger log keeps
  kDuplicate,        ///< a second result for the same trigger
  kSamplesGone,      ///< t_S is older than the oldest joint sample kept
  kWaitedTooLong,    ///< the joint stream did not reach t_S while it waited (the queue was full)
  kOffsheet,         ///< the sensor saw no seam (Onsheet false)
  kSkipped,          ///< the sensor was busy when its trigger came and took no image
};
inline constexpr std::size_t kSyncDropReasonCount = 7;
std::string_view toString(SyncDropReason reason) noexcept;

struct SynchroniserConfig {
  Nanoseconds delay_ns = 4'900'000;    ///< ΔT of eq. 6.26 (thesis: 4.9 ms)
  std::size_t joint_capacity = 500;    ///< joint samples kept (2 s at 4 ms)
  std::size_t trigger_capacity = 400;  ///< triggers kept (2 s at 200 Hz)
  std::size_t pending_capacity = 64;   ///< results waiting for the joint stream
  /// Place off-sheet results too (features.onsheet false, T_F_G = T_F_S) instead of dropping them,
  /// for a consumer that accounts for every result itself (a seam tracker, rlw/tracking).
  bool place_offsheet = false;

  Status validate() const noexcept;
};

/// A synchronised seam measurement.
struct SeamObservation {
  std::uint64_t trigger_index = 0;
  Nanoseconds t_trigger_ns = 0;   ///< t_T
  Nanoseconds t_sensor_ns = 0;    ///< t_S = t_T + ΔT
  JointVector q_measured_rad = JointVector::Zero();  ///< q_m(t_S), interpolated
  SensorFeatures features;
  Pose T_F_S;                     ///< the sensor frame at t_S (nominal model)
  Pose T_F_G;                     ///< the seam location (eq. 6.1); T_F_S for an off-sheet result
};

class Synchroniser {
 public:
  /// Fails with kInvalidArgument for a bad config or spec.
  static Result<Synchroniser> create(const RobotSpec& robot, const Tool& sensor_tool, const Frame& frame,
                                     const LaserLineSensorSpec& sensor, const SynchroniserConfig& config);

  void addJointSample(const JointSample& sample) noexcept;
  void addTrigger(const TriggerEvent& event) noexcept;
  /// Queues a result. When the queue is full, the oldest waiting result is dropped
  /// (kWaitedTooLong).
  void addResult(const SensorResult& result) noexcept;

  /// Places every queued result whose t_S the joint stream has reached; writes up to out.size()
  /// observations and returns how many. Results that cannot be placed are dropped and counted.
  std::size_t placeReady(std::span<SeamObservation> out) noexcept;
  void setDelay(Nanoseconds delay_ns) noexcept { config_.delay_ns = delay_ns; }
  /// Computes T_F_S from the joints with this model's DGM instead of the nominal one: an
  /// identified model, the one a controller with the first-order IGM correction uses
  /// (rlw/kinematics/first_order_igm_correction.hpp). Allocation-free; not during placeReady().
  void useModel(const ActualRobotModel& model) noexcept { model_ = model; }
  Nanoseconds delay() const noexcept { return config_.delay_ns; }

  std::size_t placedCount() const noexcept { return placed_; }
  std::size_t droppedCount(SyncDropReason reason) const noexcept { return dropped_[static_cast<std::size_t>(reason)]; }
  std::size_t droppedTotal() const noexcept;
  std::size_t waiting() const noexcept { return pending_size_; }
  /// Triggers logged that no result was placed or dropped for (TriggerLog::unanswered): the
  /// results missing — lost, or not come while the trigger log kept their trigger (such a result,
  /// if it comes later, is dropped as kStaleTrigger too). Taken at the end of a run, once every
  /// result has arrived; during a run it includes the results on their way. O(trigger_capacity).
  std::size_t missingCount() const noexcept { return triggers_.unanswered(); }

 private:
  Synchroniser(const RobotSpec& robot, const Tool& sensor_tool, const Frame& frame, const LaserLineSensorSpec& sensor,
               const SynchroniserConfig& config);
  struct Pending {
    std::uint64_t trigger_index = 0;
    SensorFeatures features;
  };
  enum class Attempt { kPlaced, kNotYet, kDropped };
  Attempt attempt(const Pending& result, SeamObservation& out) noexcept;
  void drop(SyncDropReason reason) noexcept { ++dropped_[static_cast<std::size_t>(reason)]; }

  RobotGeometry geometry_;
  std::optional<ActualRobotModel> model_;
  Pose T_N_S_;
  Pose T_F_B_;
  LaserLineSensorSpec sensor_;
  SynchroniserConfig config_;
  JointSampleRing joints_;
  TriggerLog triggers_;
  std::vector<Pending> pending_;  // a ring of pending_capacity (the profile is not kept)
  std::size_t pending_head_ = 0;
  std::size_t pending_size_ = 0;
  std::size_t placed_ = 0;
  std::array<std::size_t, kSyncDropReasonCount> dropped_{};
};

}  // namespace rlw

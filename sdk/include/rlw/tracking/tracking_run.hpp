// rlw/tracking/tracking_run.hpp — real-time teaching and real-time seam tracking on any cell
// (thesis 6.3 fig. 6.3, 6.6.1–6.6.2, fig. 6.17): IRobot, ISensor, ILaser and IClock drive the
// motion, a Synchroniser places the results, an ISeamTracker turns them into path points.
//
// Every controller cycle the joint, trigger and result streams are drained into the Synchroniser
// and the observations it places go to the tracker (in the order placed); the path points the
// tracker gives out are appended to the robot's Tool Trajectory Buffer.
//
// Real-time tracking (kRealTimeTrack, 6.6.2):
//   1. the sensor tool moves (ToolMovej) to the start of the nominal trajectory and, triggering the
//      sensor, along its first l mm (l the look-ahead, eq. 6.32) while the tracker records the
//      actual seam;
//   2. the laser tool moves (ToolMovel, laser off) to the first path point — the start of the
//      actual seam — and a trajectory through the path points starts there, the laser switched
//      on by their equipment from the first; while the laser welds, the sensor measures ahead and
//      the tracker's new path points are appended; once the sensor has passed the nominal end no
//      more are added, and the robot welds to the last one and stops there.
// Real-time teaching (kRealTimeTeach, 6.6.1 and 6.6.6 "teaching"): the sensor tool follows the
// whole nominal trajectory while the tracker (orientation correction off) records and filters the
// seam; then the laser tool welds the taught path in a second trajectory.
//
// Safety (6.6.2): results that stop coming leave the trajectory as it is, and the robot stops
// smoothly at its end. The laser fires only along the path (the path points' equipment) and never
// with an open interlock: the run refuses to start with one open, and one that opens during the
// weld (the light goes off at once) stops the robot.
#pragma once

#include <array>
#include <cstddef>
#include <functional>
#include <memory>
#include <optional>
#include <string_view>
#include <vector>

#include "rlw/core/result.hpp"
#include "rlw/core/units.hpp"
#include "rlw/interfaces/i_clock.hpp"
#include "rlw/interfaces/i_laser.hpp"
#include "rlw/interfaces/i_robot.hpp"
#include "rlw/interfaces/i_sensor.hpp"
#include "rlw/kinematics/actual_robot_model.hpp"
#include "rlw/motion/frame.hpp"
#include "rlw/motion/joint_motion.hpp"
#include "rlw/motion/motion_descriptor.hpp"
#include "rlw/motion/tool.hpp"
#include "rlw/seam/seam_model.hpp"
#include "rlw/sensor/laser_line_sensor_spec.hpp"
#include "rlw/sync/synchroniser.hpp"
#include "rlw/tracking/i_seam_tracker.hpp"

namespace rlw {

enum class TrackingMode { kRealTimeTeach, kRealTimeTrack };
/// "realtime-teach", "realtime-track".
std::string_view toString(TrackingMode mode) noexcept;
Result<TrackingMode> trackingModeFromName(std::string_view name);

struct TrackingJob {
  TrackingMode mode = TrackingMode::kRealTimeTrack;
  /// The nominal seam trajectory, in F.
  std::shared_ptr<const SeamModel> nominal;
  Frame frame;
  Tool sensor_tool;
  Tool laser_tool;
  /// The sensor's pass along the nominal trajectory (the look-ahead pass, or the whole teaching
  /// pass): its bounds, and the spacing of its path points along the nominal trajectory.
  MotionDescriptor sensor_motion{50.0, 1000.0, 1000.0, 1.0471975511965976, 10.471975511965976, 10.471975511965976};
  double nominal_spacing_mm = 3.0;
  /// The joint move to the start and the straight move of the laser to the first path point.
  JointMotion approach{0.5, 0.5};
  MotionDescriptor laser_approach{50.0, 1000.0, 1000.0, 1.0471975511965976, 10.471975511965976, 10.471975511965976};
  /// The laser's work station (selected before the weld).
  int laser_station = 1;
  LaserLineSensorSpec sensor_spec = LaserLineSensorSpec::falldorfS5A();
  SynchroniserConfig sync;
  /// The model the Synchroniser computes the sensor pose with: the nominal DGM when empty, an
  /// identified model when the controller corrects its IGM with it.
  std::optional<ActualRobotModel> model;
  double trigger_rate_hz = 200.0;
  /// Rest before the sensor pass starts, and after the laser's move to the start of the weld (the
  /// servo and the links settle: a weld started at once begins with their transient).
  Nanoseconds settle_ns = 250'000'000;
  /// The run gives up when a motion takes longer than this.
  Nanoseconds motion_timeout_ns = 120'000'000'000;
  /// Called every cycle with the tracker's progress (progress reports; a test can stop the sensor).
  std::function<void(const TrackerProgress& progress)> on_cycle;
  /// Keep a record of every observation given to the tracker and its verdict.
  bool keep_observations = false;

  Status validate() const noexcept;
};

/// One observation as the tracker saw it, and what it did.
struct TrackedObservation {
  SeamObservation observation;
  TrackerVerdict verdict = TrackerVerdict::kNotTracking;
};

struct TrackingReport {
  /// The weld trajectory ran to its last path point and the robot came to rest there (kCompleted).
  bool completed = false;
  std::optional<Error> error;  ///< why not, when the run itself failed midway
  Nanoseconds t_start_ns = 0;  ///< controller time at the start of the sensor pass
  Nanoseconds t_weld_start_ns = 0;
  Nanoseconds t_end_ns = 0;    ///< at rest after the weld
  std::size_t results = 0;     ///< sensor results received
  std::size_t placed = 0;      ///< synchronised (off-sheet ones included)
  /// Triggers whose result never came (lost, or too late for the trigger log): Synchroniser::
  /// missingCount() at the end of the run.
  std::size_t results_missing = 0;
  std::array<std::size_t, kSyncDropReasonCount> sync_dropped{};
  TrackerCounters tracker;
  std::size_t path_points_appended = 0;  ///< to the weld trajectory, its start included
  std::size_t path_points_refused = 0;   ///< given out but not appended (the final deceleration had begun)
  /// The smallest reach of the appended path ahead of the laser while welding (tracker's view).
  double min_reach_ahead_mm = 0.0;
  double look_ahead_mm = 0.0;  ///< l of eq. 6.32
  /// The largest change of a desired joint velocity from one cycle to the next, as a fraction of
  /// what the joint's acceleration limit allows in a cycle (q̈_max · T_s), over the whole run: at
  /// most 1 for a motion that starts and stops smoothly.
  double max_joint_acceleration_ratio = 0.0;
  std::vector<TrackedObservation> observations;  ///< with keep_observations

  double durationS() const noexcept { return nsToSeconds(t_end_ns - t_start_ns); }
};

/// Runs the job (see the file comment). Errors (nothing has moved): kInvalidArgument for a bad job,
/// kRefused for an open laser interlock or a sensor that will not start, the tracker's begin()
/// errors. Once moving, a failure ends the run with the robot stopped and at rest and is reported
/// in TrackingReport::error (completed false). Trigger schedule off and sensor stopped on every path.
Result<TrackingReport> runSeamTracking(IRobot& robot, ISensor& sensor, ILaser& laser, IClock& clock,
                                       ISeamTracker& tracker, const TrackingJob& job);

}  // namespace rlw

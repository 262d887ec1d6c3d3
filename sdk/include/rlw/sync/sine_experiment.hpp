// rlw/sync/sine_experiment.hpp — the sine experiment of thesis 6.5.2, run on any cell: the sensor
// tool, at rest over a straight seam, oscillates perpendicular to it (IRobot::oscillate) while the
// robot triggers the sensor; the robot's joint stream and the sensor's results then give the
// synchronisation delay ΔT (delay_estimation.hpp) and the residual of the synchronised seam.
//
// y^R(t_k) is the sensor frame's displacement along the start pose's y axis, from the measured
// joints (nominal DGM, eq. 3.29); y^S(t_i^T) = −s_y of result i, stamped with its trigger's time
// (a sensor displaced by +d sees the seam at s_y − d). In free-running mode there are no triggers:
// the results are stamped with their arrival time instead — what a host without synchronisation
// would do — and the residual shows what that costs. The image precedes its arrival, so the ΔT
// found is then negative: give the search a negative range (e.g. [−30, 10] ms).
//
// The residual: every onsheet result is synchronised with the estimated ΔT (Synchroniser, eq.
// 6.26–6.27, 6.1); on a straight seam at rest the synchronised seam points should coincide, so
// the residual is their spread across the seam, e_i = y_i − mean (thesis fig. 6.15).
#pragma once

#include <cstddef>
#include <vector>

#include "rlw/core/result.hpp"
#include "rlw/interfaces/i_clock.hpp"
#include "rlw/interfaces/i_robot.hpp"
#include "rlw/interfaces/i_sensor.hpp"
#include "rlw/motion/oscillation.hpp"
#include "rlw/sync/delay_estimation.hpp"
#include "rlw/sync/synchroniser.hpp"

namespace rlw {

/// The longest sine experiment, seconds: 10 minutes bound the record (150 000 joint samples and
/// 120 000 sensor results at 250 and 200 Hz) and the work of planning and analysing it.
inline constexpr double kMaxSineExperimentS = 600.0;

struct SineExperimentSettings {
  OscillationMove move;                 ///< along the sensor's y axis: 2 mm, 1.5 Hz by default
  double trigger_rate_hz = 200.0;       ///< the Falldorf's frame rate
  SensorMode sensor_mode = SensorMode::kTriggered;
  Nanoseconds drain_period_ns = 20'000'000;  ///< how often the streams are drained
  DelaySearch search;
};

struct SineExperimentRecord {
  Pose T_B_S0;                          ///< the sensor tool at the start (nominal)
  std::vector<JointSample> joints;
  std::vector<TriggerEvent> triggers;
  std::vector<SensorResult> results;
};

/// Runs the experiment from the robot's current pose. The sensor tool must be at rest, aligned
/// with a straight seam in its field of view. Errors: kInvalidArgument for a bad move, one not
/// along the sensor's y axis, one longer than kMaxSineExperimentS, or a trigger rate outside
/// (0, 10000] Hz; those of the calls it makes (power off, unsupported oscillation, a
/// sensor already started, …); the robot's last_error, or kRefused, when the sine motion stops
/// short; kTimeout when it is still running after twice its duration and a second. The trigger
/// schedule is switched off and the sensor stopped on every path.
Result<SineExperimentRecord> runSineExperiment(IRobot& robot, ISensor& sensor, IClock& clock,
                                               const Tool& sensor_tool, const SineExperimentSettings& settings);

struct SineExperimentAnalysis {
  DelayEstimate delay;                  ///< ΔT from the MSE minimum
  double residual_max_um = 0.0;         ///< the synchronised residual, with the estimated ΔT
  double residual_rms_um = 0.0;
  std::size_t results = 0;              ///< sensor results received
  std::size_t placed = 0;               ///< synchronised
  std::size_t dropped = 0;              ///< not placed, all reasons
  std::array<std::size_t, kSyncDropReasonCount> dropped_by_reason{};
  std::vector<TimedValue> residual_um;  ///< per placed result, at its t_S
};

/// Analyses a record: delay estimation, then synchronisation with the estimate. kInconclusive
/// when there is too little data (fewer than 4 joint samples or results, no result placed); the
/// errors of estimateDelay (kInconclusive when the delay is not sure enough).
Result<SineExperimentAnalysis> analyseSineExperiment(const SineExperimentRecord& record, const RobotSpec& robot,
                                                     const Tool& sensor_tool, const LaserLineSensorSpec& sensor,
                                                     const SineExperimentSettings& settings);

}  // namespace rlw

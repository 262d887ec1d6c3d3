// rlw/emulator/emulated_test_cell.hpp — EmulatedTestCell: the one factory of the emulated cell as
// a test cell (docs/emulator.md, "Test cell"), for each conformance profile of a cell:
// - synchronisation (Cell.Sync, thesis 6.5): a fresh EmulatedCell under the conditions a check
//   asks for — the sensor's mean delay ΔT (6.5.1) set through its fixed latency, the fraction of
//   result packets lost —, the sensor tool over the middle of the scene's first seam, and the truth
//   a check compares with: the true ΔT, the image behind a result index, the results lost;
// - calibration (Cell.Calibration, ch. 4): the EmulatedCalibrationCell with or without robot errors
//   (the encoder offsets of 4.3.5) and a noise seed, its setup and the tools as mounted;
// - tracking (Cell.Tracking, 6.6.6): the cell of the tracking experiment for a seam, robot errors,
//   the IGM correction and faults on the results, its job, the reference tracker's parameters, the
//   true seam and where the laser really fired.
// The conformance adapter "emulator", `rlw serve --cell emulator` (the adapter "remote" through it)
// and `rlw sim sync` make their cells with it.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>

#include <string>
#include <vector>

#include "rlw/calibration/calibration_cell.hpp"
#include "rlw/calibration/calibration_cell_conditions.hpp"
#include "rlw/calibration/calibration_setup.hpp"
#include "rlw/core/result.hpp"
#include "rlw/core/units.hpp"
#include "rlw/emulator/acquisition_truth.hpp"
#include "rlw/emulator/emulated_calibration_cell.hpp"
#include "rlw/emulator/emulated_cell.hpp"
#include "rlw/emulator/emulated_cell_config.hpp"
#include "rlw/geometry/pose.hpp"
#include "rlw/kinematics/actual_robot_model.hpp"
#include "rlw/kinematics/robot_spec.hpp"
#include "rlw/motion/tool.hpp"
#include "rlw/seam/seam_model.hpp"
#include "rlw/seam/standard_seam.hpp"
#include "rlw/tracking/seam_tracker_config.hpp"
#include "rlw/tracking/tracking_cell_conditions.hpp"
#include "rlw/tracking/tracking_run.hpp"
#include "rlw/tracking/weld_score.hpp"

namespace rlw {

struct TestCellConditions {
  /// The sensor's mean delay ΔT, ms; nullopt: the config's.
  std::optional<double> delay_ms;
  /// The fraction of result packets lost, [0, 1).
  double loss_fraction = 0.0;
};

/// What the host of a tracking test cell knows, and where its seam really is.
struct TrackingTestCellKnowledge {
  TrackingJob job;
  SeamTrackerConfig reference_config;
  SeamModel true_seam;
};

class EmulatedTestCell {
 public:
  /// A calibration cell of the arm under the conditions (EmulatedCalibrationCell): with robot errors
  /// (kPresent) the encoder offsets of thesis 4.3.5, the error model that also turns the tool; its
  /// own robot (kCellsOwn) and none the nominal one. `time_scale`: 0 simulated (lockstep), 1 real
  /// time. The config's errors.
  static Result<EmulatedTestCell> createCalibration(const RobotSpec& arm, const CalibrationCellConditions& conditions,
                                                    double time_scale = 0.0);
  /// A tracking cell of the arm under the conditions (TrackingExperiment in real-time tracking);
  /// kUnsupported for a seam other than the line and the curved sine; the config's errors.
  static Result<EmulatedTestCell> createTracking(const RobotSpec& arm, const TrackingCellConditions& conditions,
                                                 double time_scale = 0.0);

  /// A fresh cell from `config` under the conditions. kUnsupported for a delay the emulated sensor
  /// cannot have (EmulatedSensorTiming::setMeanDelayMs's reason); the config's errors.
  static Result<EmulatedTestCell> create(const EmulatedCellConfig& config, const TestCellConditions& conditions);

  EmulatedCell& cell() const noexcept { return *cell_; }
  /// The cell, for an owner that must keep it alive (CellUnderTest::owner).
  const std::shared_ptr<EmulatedCell>& shared() const noexcept { return cell_; }

  /// The sensor tool, "sensor" at the config's T_N_S.
  Tool sensorTool() const;
  /// Where the sensor tool starts: over the middle of the scene's first seam
  /// (EmulatedCell::firstSeamMidpoint and its errors).
  Result<Pose> sensorStart() const;

  /// The true mean delay ΔT of the sensor.
  Nanoseconds trueDelayNs() const noexcept;
  /// The latest image acquired for a result index, nullopt when that index started none.
  std::optional<AcquisitionTruth> trueAcquisition(std::uint64_t index) const;
  /// The result packets the sensor lost so far.
  std::uint64_t trueResultsLost() const;

  /// The calibration cell, nullptr unless made by createCalibration: its devices (the camera
  /// among them), setup and truth.
  EmulatedCalibrationCell* calibration() const noexcept { return calibration_.get(); }
  /// What the calibration cell is ("rx90 nominal seed 3"): the same key, the same cell.
  const std::string& calibrationKey() const noexcept { return calibration_key_; }
  /// The tracking cell's job, reference parameters and true seam; nullptr unless made by
  /// createTracking.
  const TrackingTestCellKnowledge* tracking() const noexcept { return tracking_.get(); }
  /// Where the laser's focal point really was, every cycle it fired since the cell was made.
  std::vector<FocalSample> focalPoints() const;

 private:
  explicit EmulatedTestCell(std::shared_ptr<EmulatedCell> cell) noexcept : cell_(std::move(cell)) {}

  std::shared_ptr<EmulatedCell> cell_;
  std::shared_ptr<EmulatedCalibrationCell> calibration_;
  std::string calibration_key_;
  std::shared_ptr<const TrackingTestCellKnowledge> tracking_;
};

}  // namespace rlw

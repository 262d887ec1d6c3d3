// rlw/calibration/i_calibration.hpp — ICalibration: a tool calibration procedure (thesis ch. 4) run
// against a cell's interfaces (CalibrationCell). The thesis' three procedures are the reference
// implementations (laser_tool_calibration.hpp, sensor_tool_calibration.hpp,
// combined_calibration.hpp); a sensor vendor's own calibration or another hand-eye solver
// implements the same interface and is certified by the conformance profile Cell.Calibration on
// the emulated cell like an adapter (docs/calibration.md, docs/conformance.md).
//
// An implementation is configured with plain values when it is made (nominal transform, object
// placement, step sizes, iteration limits, thresholds). run() reports every iteration of every
// step to the control's callback as it happens, checks the control's cancellation before every
// robot move (cancelled, it returns with the robot at rest and CalibrationFailure::kCancelled),
// and always returns a result: converged, or with the error of the step that failed. It writes
// nothing; saving a result is the caller's (calibration_file.hpp).
#pragma once

#include <functional>
#include <string_view>

#include "rlw/calibration/calibration_cell.hpp"
#include "rlw/calibration/calibration_iteration.hpp"
#include "rlw/calibration/calibration_procedure.hpp"
#include "rlw/calibration/calibration_result.hpp"

namespace rlw {

struct CalibrationControl {
  /// Called after every iteration of every step, from the thread that runs the procedure.
  std::function<void(const CalibrationIteration&)> on_iteration;
  /// Polled before every robot move; true cancels the run there. Called from the thread that runs
  /// the procedure: make what it reads thread-safe when another thread sets it.
  std::function<bool()> cancel_requested;
  /// Every camera image the procedure takes and, for the combined procedure, the stages of its
  /// image processing (thresholded, eroded, dilated, skeleton), each with a short label
  /// ("orientation-1-3", "combined-2-eroded"); binary images as 0 and 255.
  std::function<void(std::string_view label, const Image& image)> on_image;
};

class ICalibration {
 public:
  virtual ~ICalibration() = default;
  /// Which transform this implementation finds.
  virtual CalibrationProcedure procedure() const noexcept = 0;
  /// The implementation's name, for reports: "thesis" for the reference procedures.
  virtual std::string_view implementation() const noexcept = 0;
  /// Runs the procedure on the cell. Never throws; every failure is in the result's error.
  virtual CalibrationResult run(const CalibrationCell& cell, const CalibrationControl& control) = 0;
};

}  // namespace rlw

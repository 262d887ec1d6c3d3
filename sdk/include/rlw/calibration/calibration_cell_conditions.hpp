// rlw/calibration/calibration_cell_conditions.hpp — CalibrationCellConditions: what a tool
// calibration check asks of a fresh calibration cell (thesis ch. 4; docs/conformance.md,
// "Cell.Calibration"): whether its robot has geometric errors (3.5.3) and the seed of its noise. The
// one definition the conformance suite, the emulator's test cell and the wire protocol's test-cell
// controls share.
#pragma once

#include <cstdint>

namespace rlw {

/// Whether the robot has geometric errors (thesis 3.5.3): its own (a real robot always has some),
/// none (an emulator's nominal robot), or some (an emulator's actual model).
enum class RobotErrors { kCellsOwn, kNone, kPresent };

struct CalibrationCellConditions {
  RobotErrors robot_errors = RobotErrors::kCellsOwn;
  /// The seed of the cell's noise (sensor, camera, encoders); a real cell ignores it, its own noise
  /// being different every run anyway.
  std::uint64_t seed = 1;
};

}  // namespace rlw

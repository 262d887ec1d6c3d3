// rlw/conformance/calibration_cell_under_test.hpp — how the abstract suite of the profile
// Cell.Calibration (thesis ch. 4) gets a cell to calibrate and the calibration to certify
// (docs/conformance.md; docs/conformance.md, "Cell.Calibration").
//
// A calibration cell is a robot with the welding head on its flange — the coaxial camera and the
// laser, the seam sensor — and the three calibration objects in reach. The suite reaches it
// through the interfaces only (CalibrationCell: IRobot, IClock, ISensor, ICamera, ILaser), plus
// what its owner knows anyway: the nominal tools and where the objects stand (CalibrationSetup).
// What only an emulator knows — the tools as really mounted — is optional: a check that needs it
// and has none reports its figures as not verified.
//
// The implementation under test is the other half of the parameter: anything that makes an
// ICalibration for a procedure from the setup (and, for the combined procedure, the laser tool
// calibration's output). The thesis' procedures are the reference (referenceImplementation()).
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <ostream>
#include <string>

#include "rlw/calibration/calibration_cell.hpp"
#include "rlw/calibration/calibration_cell_conditions.hpp"
#include "rlw/calibration/calibration_procedure.hpp"
#include "rlw/calibration/calibration_setup.hpp"
#include "rlw/calibration/i_calibration.hpp"
#include "rlw/calibration/laser_tool_output.hpp"
#include "rlw/conformance/cell_under_test.hpp"
#include "rlw/core/result.hpp"
#include "rlw/geometry/pose.hpp"

namespace rlw::conformance {

/// The tools as really mounted, where something knows them. Every member may be empty.
struct CalibrationCellTruth {
  std::optional<Pose> T_N_L;
  std::optional<Pose> T_N_S;
  std::optional<Pose> T_L_S;
};

struct CalibrationCellUnderTest {
  CalibrationCell devices;
  CalibrationSetup setup;
  CalibrationCellTruth truth;
  /// What the factory made, as a short text ("rx90 nominal seed 3"): two cells with the same key are
  /// the same cell, so a check may reuse a calibration another check made on it.
  std::string key;
  std::shared_ptr<void> owner;
};

/// What a check asks of a cell: robot errors and the noise seed (rlw::CalibrationCellConditions).
using CalibrationConditions = CalibrationCellConditions;

/// Makes a fresh cell at rest under the conditions; kUnsupported for conditions it cannot make.
using CalibrationCellFactory = std::function<Result<CalibrationCellUnderTest>(const CalibrationConditions&)>;

/// Makes the implementation under test for a procedure, from the setup; `laser` is the laser tool
/// calibration's output, given to the combined procedure.
using CalibrationImplementation = std::function<Result<std::unique_ptr<ICalibration>>(
    CalibrationProcedure procedure, const CalibrationSetup& setup, const std::optional<LaserToolOutput>& laser)>;

/// The thesis' procedures (rlw/calibration/calibration_setup.hpp: makeReferenceCalibration), the
/// sensor tool with the thesis' translation-only solution.
CalibrationImplementation referenceImplementation();

/// The parameter of the abstract suite CellCalibration: the cell (robot and sensor adapters) and
/// the implementation; tests are "<robot adapter>/CellCalibration.<Check>/<robot>_<implementation>_with_<sensor>".
struct NamedCalibrationCell {
  std::string robot;           ///< "rx90"
  std::string implementation;  ///< letters and digits: "thesis"
  std::string sensor;          ///< the sensor adapter: "emulator"
  CalibrationCellFactory make;
  CalibrationImplementation implement;
};

inline void PrintTo(const NamedCalibrationCell& cell, std::ostream* out) {
  *out << cell.robot << '_' << cell.implementation << kCellNameSeparator << cell.sensor;
}

}  // namespace rlw::conformance

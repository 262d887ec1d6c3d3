// rlw/conformance/cell_under_test.hpp — CellUnderTest and CellFactory: how an abstract cell
// conformance suite (Cell.Sync, thesis 6.5) gets a robot and a sensor mounted on it to test
// (docs/conformance.md: suites parameterised by a factory; docs/sync.md).
//
// A cell is a robot with a seam sensor on its flange and a straight seam in reach. The suite
// reaches it through the interfaces only — IRobot, ISensor, IClock — plus what the host knows
// anyway: the nominal sensor tool and where the sensor stands over the seam. What only an
// emulator (or a reference measurement) knows — the true delay, when each image was really
// taken — is optional: the checks that need it report their figures and are skipped without it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <ostream>
#include <string>

#include "rlw/core/result.hpp"
#include "rlw/core/units.hpp"
#include "rlw/geometry/pose.hpp"
#include "rlw/interfaces/i_clock.hpp"
#include "rlw/interfaces/i_robot.hpp"
#include "rlw/interfaces/i_sensor.hpp"
#include "rlw/motion/tool.hpp"
#include "rlw/sensor/sensor_features.hpp"

namespace rlw::conformance {

/// What the sensor really saw for one acquisition, known to an emulator.
struct KnownAcquisition {
  /// Controller time at which the image was really taken (the seam point detected: half-way
  /// through the acquisition, thesis 6.5.1).
  Nanoseconds t_acquisition_ns = 0;
  /// The features an ideal sensor (no noise, no quantisation) had measured then.
  SensorFeatures ideal_features;
};

/// The truth about a cell, where something knows it. Every member may be empty.
struct CellTruth {
  /// The true ΔT of eq. 6.26: the mean time from sending a trigger to the image (ns).
  std::optional<Nanoseconds> delay_ns;
  /// The acquisition whose result carries this index (the trigger index, or in free-running
  /// mode the sensor's own count); nullopt when that index started no acquisition.
  std::function<std::optional<KnownAcquisition>(std::uint64_t index)> acquisition;
  /// How many results the sensor (or the network) lost since the cell was made.
  std::function<std::size_t()> results_lost;
};

struct CellUnderTest {
  IRobot* robot = nullptr;
  ISensor* sensor = nullptr;
  /// The robot controller's clock (docs/conventions.md, "Time"): the suite sleeps on it to let motion happen.
  IClock* clock = nullptr;
  /// The nominal sensor tool T_N_S the host uses (its calibration result).
  Tool sensor_tool;
  /// The sensor frame at rest over a straight seam, in B: x along the seam, the seam in the middle
  /// of the field of view, so that an oscillation along y_S crosses it (thesis 6.5.2).
  Pose T_B_S_start;
  CellTruth truth;
  /// Keeps the adapters, and whatever robot, sensor and clock need, alive as long as the test runs.
  std::shared_ptr<void> owner;
};

/// The conditions a check asks of a cell. A factory that cannot make them returns kUnsupported
/// (the check is then skipped with that reason).
struct CellConditions {
  /// The mean delay ΔT to set up, ms; nullopt: the cell's own.
  std::optional<double> delay_ms;
  /// The fraction of results to lose on the way back, in [0, 1).
  double loss_fraction = 0.0;
};

/// Makes a fresh cell at rest under the conditions; called once per check.
using CellFactory = std::function<Result<CellUnderTest>(const CellConditions&)>;

/// The parameter of the abstract cell suites: the robot and the sensor adapter a factory makes,
/// which name the tests "<robot adapter>/CellSync.<Check>/<robot>_with_<sensor>". The robot's name
/// is letters, digits and underscores, the sensor adapter's letters and digits.
struct NamedCellFactory {
  std::string robot;   ///< "rx90"
  std::string sensor;  ///< the sensor adapter: "emulator"
  CellFactory make;
};

/// The separator between robot and sensor in the test names.
inline constexpr std::string_view kCellNameSeparator = "_with_";

/// For googletest's messages: "rx90_with_emulator".
inline void PrintTo(const NamedCellFactory& factory, std::ostream* out) {
  *out << factory.robot << kCellNameSeparator << factory.sensor;
}

}  // namespace rlw::conformance

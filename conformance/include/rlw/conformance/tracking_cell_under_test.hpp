// rlw/conformance/tracking_cell_under_test.hpp — how the abstract suite Cell.Tracking (thesis 6.6)
// gets a cell to weld on and the seam tracker to certify: TrackingCellUnderTest, its factory, and
// the tracker factory (suites parameterised by factories; docs/conformance.md).
//
// A tracking cell is a robot with a seam sensor and a laser on its flange and a seam in reach. The
// suite reaches it through the interfaces only — IRobot, ISensor, ILaser, IClock — plus what the
// host knows anyway, the TrackingJob: the nominal seam trajectory, the tools, the speeds, the
// synchronisation delay. The tracker under test is a parameter too: any ISeamTracker, certified on
// the cell as an adapter is; the thesis' tracker (ThesisSeamTracker) is the reference. What only an
// emulator knows — where the seam really is, where the laser really fired — is optional: the checks
// that need it are not verified without it.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "rlw/conformance/cell_under_test.hpp"
#include "rlw/core/result.hpp"
#include "rlw/interfaces/i_clock.hpp"
#include "rlw/interfaces/i_laser.hpp"
#include "rlw/interfaces/i_robot.hpp"
#include "rlw/interfaces/i_sensor.hpp"
#include "rlw/kinematics/actual_robot_model.hpp"
#include "rlw/seam/seam_model.hpp"
#include "rlw/seam/standard_seam.hpp"
#include "rlw/tracking/i_seam_tracker.hpp"
#include "rlw/tracking/seam_tracker_config.hpp"
#include "rlw/tracking/tracking_cell_conditions.hpp"
#include "rlw/tracking/tracking_run.hpp"
#include "rlw/tracking/weld_score.hpp"

namespace rlw::conformance {

/// The truth about a tracking cell, where something knows it.
struct TrackingTruth {
  /// The seam as it really is, in the job's frame.
  std::optional<SeamModel> true_seam;
  /// Where the laser's focal point really was, every cycle it fired, since the cell was made.
  std::function<std::vector<FocalSample>()> focal_points;
};

struct TrackingCellUnderTest {
  IRobot* robot = nullptr;
  ISensor* sensor = nullptr;
  ILaser* laser = nullptr;
  IClock* clock = nullptr;
  /// Everything the host knows: the nominal trajectory, frame, tools, speeds, synchronisation.
  TrackingJob job;
  /// The thesis' parameters for this seam (tables 6.1, 6.2): what the reference tracker uses.
  SeamTrackerConfig reference_config;
  TrackingTruth truth;
  /// Keeps the adapters and whatever they need alive as long as the test runs.
  std::shared_ptr<void> owner;
};

// What a check asks of a cell is rlw::TrackingCellConditions (rlw/tracking/
// tracking_cell_conditions.hpp). A factory that cannot make it returns kUnsupported (the check is
// then skipped with that reason).

using TrackingCellFactory = std::function<Result<TrackingCellUnderTest>(const TrackingCellConditions&)>;
/// Makes the tracker to certify for a cell (the reference: ThesisSeamTracker with the cell's
/// reference_config).
using TrackerFactory = std::function<Result<std::unique_ptr<ISeamTracker>>(const TrackingCellUnderTest&)>;
/// The reference: the thesis' tracker (ThesisSeamTracker) with the cell's reference_config.
TrackerFactory referenceTracker();

/// The parameter of Cell.Tracking: tests are named "<robot adapter>/CellTracking.<Check>/
/// <robot>_<tracker>_with_<sensor>". Names are letters, digits and underscores (the sensor's letters
/// and digits).
struct NamedTrackingCellFactory {
  std::string robot;    ///< "rx90"
  std::string sensor;   ///< the sensor adapter: "emulator"
  std::string tracker;  ///< the tracker under test: "thesis"
  TrackingCellFactory make;
  TrackerFactory make_tracker;
};

inline void PrintTo(const NamedTrackingCellFactory& factory, std::ostream* out) {
  *out << factory.robot << '_' << factory.tracker << kCellNameSeparator << factory.sensor;
}

}  // namespace rlw::conformance

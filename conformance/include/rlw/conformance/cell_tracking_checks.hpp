// rlw/conformance/cell_tracking_checks.hpp — the checks of the profile Cell.Tracking (thesis 6.6:
// real-time seam tracking with a sensor that measures ahead of the laser), as plain functions of a
// cell factory and a tracker factory: each makes a fresh cell under the conditions it needs, runs
// real-time tracking on it with the tracker under test (runSeamTracking), and returns its figures
// with any problem. The googletest suite CellTracking (cell_tracking_suite.hpp) runs one per test;
// docs/conformance.md defines every figure and threshold.
//
// On any cell: the tracker keeps the sensor on the seam to the end; it drops nothing the rules of
// 6.6.2 keep (and keeps nothing they drop); the robot stops smoothly when the results stop. Where
// the cell knows the truth: the line without robot errors within 0.05 mm, the curved sine with
// encoder-offset errors and the IGM correction within 0.2 mm. Without the truth those two are not
// verified (skipped, never passed).
#pragma once

#include "rlw/conformance/check_outcome.hpp"
#include "rlw/conformance/tracking_cell_under_test.hpp"

namespace rlw::conformance {

/// The largest lateral and focal error of the weld on the line without robot errors, mm.
inline constexpr double kLineErrorLimitMm = 0.05;
/// The same on the curved sine with encoder offsets and the IGM correction, mm.
inline constexpr double kCurvedSineCorrectedLimitMm = 0.2;

CheckOutcome checkKeepsTheSensorOnTheSeam(const TrackingCellFactory& cells, const TrackerFactory& trackers);
CheckOutcome checkDropsNothingItShouldNot(const TrackingCellFactory& cells, const TrackerFactory& trackers);
CheckOutcome checkStopsSmoothlyWhenResultsStop(const TrackingCellFactory& cells, const TrackerFactory& trackers);
CheckOutcome checkTracksTheLineWithoutRobotErrors(const TrackingCellFactory& cells, const TrackerFactory& trackers);
CheckOutcome checkTracksTheCurvedSineWithTheCorrection(const TrackingCellFactory& cells,
                                                       const TrackerFactory& trackers);

}  // namespace rlw::conformance

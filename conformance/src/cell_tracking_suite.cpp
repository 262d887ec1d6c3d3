// cell_tracking_suite.cpp — the tests of the abstract suite CellTracking, profile Cell.Tracking
// (rlw/conformance/cell_tracking_suite.hpp): one per check of cell_tracking_checks.hpp.
#include "rlw/conformance/cell_tracking_suite.hpp"

#include <fmt/format.h>

#include "cell_recording.hpp"
#include "rlw/conformance/cell_tracking_checks.hpp"
#include "rlw/conformance/figure_recorder.hpp"
#include "rlw/conformance/robot_motion_suite.hpp"
#include "rlw/tracking/thesis_seam_tracker.hpp"

namespace rlw::conformance {

TrackerFactory referenceTracker() {
  return [](const TrackingCellUnderTest& cell) -> Result<std::unique_ptr<ISeamTracker>> {
    Result<std::unique_ptr<ThesisSeamTracker>> made = ThesisSeamTracker::create(cell.reference_config);
    if (!made.ok()) return made.error();
    return std::unique_ptr<ISeamTracker>(std::move(*made));
  };
}

TrackingCellFactory CellTracking::cells() const {
  const NamedTrackingCellFactory& param = GetParam();
  return [&param](const TrackingCellConditions& conditions) -> Result<TrackingCellUnderTest> {
    Result<TrackingCellUnderTest> made = param.make(conditions);
    if (!made.ok()) return made;
    if (made->robot == nullptr || made->sensor == nullptr || made->laser == nullptr || made->clock == nullptr ||
        !made->job.nominal) {
      return Error(ErrorKind::kInternal, "the tracking cell factory gave no robot, sensor, laser, clock or nominal seam");
    }
    if (const Status recorded = recordCellAdapters(param.robot, param.sensor, *made->robot, *made->sensor); !recorded) {
      return recorded.error();
    }
    testing::Test::RecordProperty("tracker", param.tracker);
    return made;
  };
}

TrackerFactory CellTracking::trackers() const { return GetParam().make_tracker; }

std::string trackingFactoryName(const testing::TestParamInfo<NamedTrackingCellFactory>& info) {
  return fmt::format("{}_{}{}{}", info.param.robot, info.param.tracker, kCellNameSeparator, info.param.sensor);
}

TEST_P(CellTracking, KeepsTheSensorOnTheSeam) { reportOutcome(checkKeepsTheSensorOnTheSeam(cells(), trackers())); }

TEST_P(CellTracking, DropsNothingItShouldNot) { reportOutcome(checkDropsNothingItShouldNot(cells(), trackers())); }

TEST_P(CellTracking, StopsSmoothlyWhenResultsStop) {
  reportOutcome(checkStopsSmoothlyWhenResultsStop(cells(), trackers()));
}

TEST_P(CellTracking, TracksTheLineWithoutRobotErrors) {
  reportOutcome(checkTracksTheLineWithoutRobotErrors(cells(), trackers()));
}

TEST_P(CellTracking, TracksTheCurvedSineWithTheCorrection) {
  reportOutcome(checkTracksTheCurvedSineWithTheCorrection(cells(), trackers()));
}

}  // namespace rlw::conformance

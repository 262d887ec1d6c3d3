// cell_tracking_suite.cpp — the tests of the abstract suite CellTracking, profile Cell.Tracking
// (rlw/conformance/cell_tracking_suite.hpp): one per check of cell_tracking_checks.hpp.
#include "rlw/conformance/cell_tracking_suite.hpp"

#include <fmt/format.h>

#include "rlw/conformance/cell_tracking_checks.hpp"
#include "rlw/conformance/figure_recorder.hpp"
#include "rlw/conformance/robot_motion_suite.hpp"

namespace rlw::conformance {
namespace {

// Records, once per test, the robot and the sensor adapter a cell reports, and the tracker.
Status recordTrackingCell(const NamedTrackingCellFactory& param, const TrackingCellUnderTest& cell) {
  const std::string id = currentTestId();
  if (FigureRecorder::instance().sensor(id)) return {};
  const Result<RobotInfo> robot = cell.robot->info();
  if (!robot.ok()) return Error::format(robot.error().kind(), "IRobot::info failed: {}", robot.error().message());
  const Result<SensorInfo> sensor = cell.sensor->info();
  if (!sensor.ok()) return Error::format(sensor.error().kind(), "ISensor::info failed: {}", sensor.error().message());
  const std::string suite = testing::UnitTest::GetInstance()->current_test_info()->test_suite_name();
  FigureRecorder::instance().recordAdapter(
      id, AdapterReport{suite.substr(0, suite.find('/')), param.robot, robot->adapter_name, robot->adapter_version,
                        robot->spec.name});
  FigureRecorder::instance().recordSensor(id, SensorReport{param.sensor, sensor->adapter_name, sensor->adapter_version});
  testing::Test::RecordProperty("adapter_version", robot->adapter_version);
  testing::Test::RecordProperty("sensor_version", sensor->adapter_version);
  testing::Test::RecordProperty("tracker", param.tracker);
  return {};
}

}  // namespace

TrackingCellFactory CellTracking::cells() const {
  const NamedTrackingCellFactory& param = GetParam();
  return [&param](const TrackingCellConditions& conditions) -> Result<TrackingCellUnderTest> {
    Result<TrackingCellUnderTest> made = param.make(conditions);
    if (!made.ok()) return made;
    if (made->robot == nullptr || made->sensor == nullptr || made->laser == nullptr || made->clock == nullptr ||
        !made->job.nominal) {
      return Error(ErrorKind::kInternal, "the tracking cell factory gave no robot, sensor, laser, clock or nominal seam");
    }
    if (const Status recorded = recordTrackingCell(param, *made); !recorded) return recorded.error();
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

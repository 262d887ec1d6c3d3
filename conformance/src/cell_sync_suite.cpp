// cell_sync_suite.cpp — the tests of the abstract suite CellSync, profile Cell.Sync
// (rlw/conformance/cell_sync_suite.hpp): one per check of cell_sync_checks.hpp, each making its own
// cells from the factory the suite is instantiated with.
#include "rlw/conformance/cell_sync_suite.hpp"

#include <fmt/format.h>

#include "rlw/conformance/cell_sync_checks.hpp"
#include "rlw/conformance/figure_recorder.hpp"
#include "rlw/conformance/robot_motion_suite.hpp"

namespace rlw::conformance {
namespace {

// Records, once per test, the robot and the sensor adapter a cell reports.
Status recordCell(const NamedCellFactory& param, const CellUnderTest& cell) {
  const std::string id = currentTestId();
  if (FigureRecorder::instance().sensor(id)) return {};
  const Result<RobotInfo> robot = cell.robot->info();
  if (!robot.ok())
    return Error::format(robot.error().kind(), "IRobot::info failed: {}", robot.error().message());
  const Result<SensorInfo> sensor = cell.sensor->info();
  if (!sensor.ok()) {
    return Error::format(sensor.error().kind(), "ISensor::info failed: {}", sensor.error().message());
  }
  const std::string suite = testing::UnitTest::GetInstance()->current_test_info()->test_suite_name();
  FigureRecorder::instance().recordAdapter(
      id, AdapterReport{suite.substr(0, suite.find('/')), param.robot, robot->adapter_name,
                        robot->adapter_version, robot->spec.name});
  FigureRecorder::instance().recordSensor(
      id, SensorReport{param.sensor, sensor->adapter_name, sensor->adapter_version});
  testing::Test::RecordProperty("adapter_version", robot->adapter_version);
  testing::Test::RecordProperty("sensor_version", sensor->adapter_version);
  return {};
}

}  // namespace

CellFactory CellSync::factory() const {
  const NamedCellFactory& param = GetParam();
  return [&param](const CellConditions& conditions) -> Result<CellUnderTest> {
    Result<CellUnderTest> made = param.make(conditions);
    if (!made.ok()) return made;
    if (made->robot == nullptr || made->sensor == nullptr || made->clock == nullptr) {
      return Error(ErrorKind::kInternal, "the cell factory gave no robot, sensor or clock");
    }
    if (const Status recorded = recordCell(param, *made); !recorded) return recorded.error();
    return made;
  };
}

std::string cellFactoryName(const testing::TestParamInfo<NamedCellFactory>& info) {
  return fmt::format("{}{}{}", info.param.robot, kCellNameSeparator, info.param.sensor);
}

TEST_P(CellSync, FindsTheDelay) { reportOutcome(checkFindsTheDelay(factory())); }

TEST_P(CellSync, SynchronisedResidual) { reportOutcome(checkSynchronisedResidual(factory())); }

TEST_P(CellSync, FindsAnotherDelay) { reportOutcome(checkFindsAnotherDelay(factory())); }

TEST_P(CellSync, LostResultsNotMispaired) { reportOutcome(checkLostResultsNotMispaired(factory())); }

TEST_P(CellSync, FreeRunningIsWorse) { reportOutcome(checkFreeRunningIsWorse(factory())); }

}  // namespace rlw::conformance

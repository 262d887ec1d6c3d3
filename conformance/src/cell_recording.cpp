// cell_recording.cpp — the adapters of a cell profile's test, for the certificate (cell_recording.hpp).
#include "cell_recording.hpp"

#include <string>

#include <gtest/gtest.h>

#include "rlw/conformance/figure_recorder.hpp"

namespace rlw::conformance {

Status recordCellAdapters(std::string_view robot_name, std::string_view sensor_name, IRobot& robot_adapter,
                          ISensor& sensor_adapter) {
  const std::string id = currentTestId();
  if (FigureRecorder::instance().sensor(id)) return {};
  const Result<RobotInfo> robot = robot_adapter.info();
  if (!robot.ok()) return Error::format(robot.error().kind(), "IRobot::info failed: {}", robot.error().message());
  const Result<SensorInfo> sensor = sensor_adapter.info();
  if (!sensor.ok()) return Error::format(sensor.error().kind(), "ISensor::info failed: {}", sensor.error().message());
  const std::string suite = testing::UnitTest::GetInstance()->current_test_info()->test_suite_name();
  FigureRecorder::instance().recordAdapter(
      id, AdapterReport{suite.substr(0, suite.find('/')), std::string(robot_name), robot->adapter_name,
                        robot->adapter_version, robot->spec.name});
  FigureRecorder::instance().recordSensor(
      id, SensorReport{std::string(sensor_name), sensor->adapter_name, sensor->adapter_version});
  testing::Test::RecordProperty("adapter_version", robot->adapter_version);
  testing::Test::RecordProperty("sensor_version", sensor->adapter_version);
  return {};
}

}  // namespace rlw::conformance

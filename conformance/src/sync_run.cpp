// sync_run.cpp — one sine experiment on a cell under test (rlw/conformance/sync_run.hpp).
#include "rlw/conformance/sync_run.hpp"

#include <string_view>

#include <fmt/format.h>

#include "rlw/experiments/robot_drive.hpp"

namespace rlw::conformance {
namespace {

constexpr int kCyclesPerPoll = 5;  // how often the move to the start is watched: 20 ms at 4 ms
constexpr Nanoseconds kMoveLimitNs = 30'000'000'000;
constexpr Nanoseconds kRestNs = 250'000'000;  // at rest over the seam before the experiment

Error within(std::string_view what, const Error& error) {
  return Error::format(error.kind(), "{}: {}", what, error.message());
}

// ToolMovej to the start, then rest there (the SDK's RobotDrive watches the move).
Status moveToStart(const CellUnderTest& cell, Nanoseconds cycle_ns) {
  constexpr std::string_view kWhat = "moving the sensor over the seam";
  if (const Status powered = cell.robot->enablePower(); !powered) return within(kWhat, powered.error());
  if (const Status moved =
          cell.robot->moveJ(cell.T_B_S_start, cell.sensor_tool, Frame{}, JointMotion{0.5, 0.5});
      !moved) {
    return within(kWhat, moved.error());
  }
  RobotDrive drive(*cell.robot, *cell.clock, cycle_ns, kCyclesPerPoll);
  const Result<RobotStatus> rest = drive.untilRest(kMoveLimitNs, nullptr);
  if (!rest.ok()) return within(kWhat, rest.error());
  if (const Status completed = completedAtRest(*rest, fmt::format("{}: the joint move", kWhat)); !completed) {
    return completed;
  }
  if (const Status slept = cell.clock->sleepFor(kRestNs); !slept) return within(kWhat, slept.error());
  return {};
}

}  // namespace

SineExperimentSettings syncSettings(SensorMode mode) {
  SineExperimentSettings settings;
  settings.move = OscillationMove{};  // y_S, 2 mm, 1.5 Hz, 6 periods
  settings.trigger_rate_hz = 200.0;
  settings.sensor_mode = mode;
  if (mode == SensorMode::kFreeRunning) {
    settings.search.min_ns = -30'000'000;
    settings.search.max_ns = 10'000'000;
  }
  return settings;
}

Result<SyncRun> runSync(const CellUnderTest& cell, const SineExperimentSettings& settings) {
  if (cell.robot == nullptr || cell.sensor == nullptr || cell.clock == nullptr) {
    return Error(ErrorKind::kInvalidArgument, "the cell factory gave no robot, sensor or clock");
  }
  SyncRun run;
  run.settings = settings;
  run.name = fmt::format("{:g} Hz, {:g} mm, {}", settings.move.frequency_hz, settings.move.amplitude_mm,
                         settings.sensor_mode == SensorMode::kTriggered ? "triggered" : "free-running");
  const Result<RobotInfo> robot = cell.robot->info();
  if (!robot.ok()) return within("IRobot::info", robot.error());
  run.robot = *robot;
  const Result<SensorInfo> sensor = cell.sensor->info();
  if (!sensor.ok()) return within("ISensor::info", sensor.error());
  run.sensor = *sensor;
  if (const Status moved = moveToStart(cell, run.robot.cycle_time_ns); !moved) return moved.error();
  Result<SineExperimentRecord> record =
      runSineExperiment(*cell.robot, *cell.sensor, *cell.clock, cell.sensor_tool, settings);
  if (!record.ok()) return within(fmt::format("the sine experiment ({})", run.name), record.error());
  run.record = std::move(*record);
  Result<SineExperimentAnalysis> analysis =
      analyseSineExperiment(run.record, run.robot.spec, cell.sensor_tool, run.sensor.spec, settings);
  if (!analysis.ok())
    return within(fmt::format("analysing the sine experiment ({})", run.name), analysis.error());
  run.analysis = std::move(*analysis);
  return run;
}

}  // namespace rlw::conformance

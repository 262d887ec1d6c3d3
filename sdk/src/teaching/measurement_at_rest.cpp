// measurement_at_rest.cpp — one sensor result at rest, and waiting for rest
// (rlw/teaching/measurement_at_rest.hpp).
#include "rlw/teaching/measurement_at_rest.hpp"

#include <array>
#include <unordered_set>

#include "rlw/experiments/robot_drive.hpp"
#include "rlw/interfaces/trigger_schedule.hpp"
#include "rlw/motion/stop_reason.hpp"

namespace rlw {

Result<SensorFeatures> measureAtRest(IRobot& robot, ISensor& sensor, IClock& clock,
                                     const MeasurementAtRestSettings& settings) {
  std::array<TriggerEvent, 64> triggers;
  std::array<SensorResult, 16> results;
  // Forget the results and triggers that came before.
  for (;;) {
    const Result<std::size_t> n = robot.drainTriggerEvents(triggers);
    if (!n.ok()) return n.error();
    if (*n < triggers.size()) break;
  }
  for (;;) {
    const Result<std::size_t> n = sensor.drainResults(results);
    if (!n.ok()) return n.error();
    if (*n < results.size()) break;
  }
  TriggerSchedule schedule;
  schedule.enabled = true;
  schedule.rate_hz = settings.trigger_rate_hz;
  if (const Status s = robot.setTriggerSchedule(schedule); !s) return s.error();
  const auto finish = [&](Result<SensorFeatures> outcome) -> Result<SensorFeatures> {
    const Status off = robot.setTriggerSchedule(TriggerSchedule{});
    if (outcome.ok() && !off) return off.error();
    return outcome;
  };
  std::unordered_set<std::uint64_t> sent;  // the triggers of this measurement
  const Nanoseconds deadline = clock.now() + settings.timeout_ns;
  while (clock.now() <= deadline) {
    if (const Status s = clock.sleepFor(settings.poll_ns); !s) return finish(s.error());
    const Result<std::size_t> nt = robot.drainTriggerEvents(triggers);
    if (!nt.ok()) return finish(nt.error());
    for (std::size_t i = 0; i < *nt; ++i) sent.insert(triggers[i].index);
    const Result<std::size_t> nr = sensor.drainResults(results);
    if (!nr.ok()) return finish(nr.error());
    for (std::size_t i = 0; i < *nr; ++i) {
      if (!results[i].skipped && sent.count(results[i].trigger_index) != 0) return finish(results[i].features);
    }
  }
  return finish(Error::format(ErrorKind::kTimeout, "no sensor result came back within {:.0f} ms of the trigger",
                              nsToMilliseconds(settings.timeout_ns)));
}

Status waitUntilAtRest(IRobot& robot, IClock& clock, Nanoseconds settle_ns, Nanoseconds timeout_ns) {
  // The SDK's one drive loop, in ticks of one 4 ms cycle (the joint stream drained and dropped);
  // called after a motion command, which the robot reports as moving at once.
  RobotDrive drive(robot, clock, 4'000'000, 1);
  const Result<RobotStatus> status = drive.untilRest(timeout_ns, nullptr);
  if (!status.ok()) return status.error();
  if (status->last_stop != StopReason::kCompleted && status->last_stop != StopReason::kNone) {
    return status->last_error ? *status->last_error
                              : Error::format(ErrorKind::kRefused, "the motion did not complete: the robot stopped ({})",
                                              toString(status->last_stop));
  }
  return settle_ns > 0 ? clock.sleepFor(settle_ns) : Status{};
}

}  // namespace rlw

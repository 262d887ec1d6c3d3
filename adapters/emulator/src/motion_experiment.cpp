// motion_experiment.cpp — the line and corner experiments of thesis 6.4.4 and the procedure that
// runs them on an IRobot (rlw/emulator/motion_experiment.hpp).
#include "rlw/emulator/motion_experiment.hpp"

#include <array>
#include <cmath>

#include "rlw/core/units.hpp"
#include "rlw/job/reference_tools.hpp"
#include "rlw/kinematics/igm.hpp"
#include "rlw/motion/motion_experiments.hpp"
#include "rlw/seam/standard_seam.hpp"

namespace rlw {
namespace {

constexpr Nanoseconds kSettleNs = 500'000'000;  // at rest on L1 before the trajectory starts
constexpr Nanoseconds kLongestMotionNs = 60'000'000'000;

// Drains the joint stream into `out` (when given); returns how many samples were read.
Result<std::size_t> drainAll(IRobot& robot, std::vector<JointSample>* out, JointSample& last) {
  std::array<JointSample, 64> batch;
  std::size_t total = 0;
  for (;;) {
    const Result<std::size_t> n = robot.drainJointSamples(batch);
    if (!n.ok()) return n.error();
    for (std::size_t i = 0; i < *n; ++i) {
      if (out != nullptr) out->push_back(batch[i]);
      last = batch[i];
    }
    total += *n;
    if (*n < batch.size()) return total;
  }
}

// Sleeps one cycle at a time until the robot rests, draining the joint stream into `out`.
Status waitForRest(IRobot& robot, IClock& clock, Nanoseconds cycle_ns, std::vector<JointSample>* out) {
  JointSample last;
  for (Nanoseconds waited = 0;; waited += cycle_ns) {
    if (waited > kLongestMotionNs) {
      return Error::format(ErrorKind::kTimeout, "the robot is still moving after {} s", nsToSeconds(waited));
    }
    if (Status slept = clock.sleepFor(cycle_ns); !slept.ok()) return slept;
    if (const Result<std::size_t> n = drainAll(robot, out, last); !n.ok()) return n.error();
    const Result<RobotStatus> status = robot.status();
    if (!status.ok()) return status.error();
    if (!status->moving) break;
  }
  const Result<RobotStatus> status = robot.status();
  if (!status.ok()) return status.error();
  if (status->samples_dropped > 0) {
    return Error::format(ErrorKind::kInternal,
                         "the robot dropped {} joint samples although they were drained "
                         "every cycle",
                         status->samples_dropped);
  }
  if (status->last_stop != StopReason::kCompleted) {
    if (status->last_error) return *status->last_error;
    return Error::format(ErrorKind::kInternal, "the motion ended with '{}' instead of completing",
                         toString(status->last_stop));
  }
  return {};
}

}  // namespace

std::string_view toString(MotionExperimentKind kind) noexcept {
  switch (kind) {
    case MotionExperimentKind::kLine: return "line";
    case MotionExperimentKind::kCorner: return "corner";
  }
  return "line";
}

Result<MotionExperimentKind> motionExperimentFromName(std::string_view name) {
  for (const MotionExperimentKind k : {MotionExperimentKind::kLine, MotionExperimentKind::kCorner}) {
    if (name == toString(k)) return k;
  }
  return Error::format(ErrorKind::kNotFound, "unknown motion experiment '{}'; allowed: line, corner", name);
}

MotionExperiment MotionExperiment::make(MotionExperimentKind kind) {
  const MotionExperimentPath path =
      kind == MotionExperimentKind::kLine ? lineExperimentPath() : cornerExperimentPath();
  MotionExperiment e;
  e.kind = kind;
  e.tool = {"laser", referenceLaserTool()};
  e.frame = {"H", kDefaultStandardSeamT_B_H * path.T_H_F};
  e.locations.push_back({path.T_F_T_start, path.points.front().motion, {}});
  e.locations.insert(e.locations.end(), path.points.begin(), path.points.end());
  e.geometry = path.geometry;
  return e;
}

Result<MotionRun> runMotionExperiment(IRobot& robot, IClock& clock, const MotionExperiment& experiment) {
  if (experiment.locations.size() < 2) {
    return Error(ErrorKind::kInvalidArgument, "a motion experiment needs at least two locations");
  }
  Result<RobotInfo> info = robot.info();
  if (!info.ok()) return info.error();
  if (Status power = robot.enablePower(); !power.ok()) return power.error();
  const Result<JointVector> q_now = robot.here();
  if (!q_now.ok()) return q_now.error();
  const Pose T_B_N =
      experiment.frame.T_B_F * experiment.locations.front().T_F_T * experiment.tool.T_N_T.inverse();
  const Result<JointVector> q_start = igm(info->spec, T_B_N, Configuration{}, *q_now);
  if (!q_start.ok()) return q_start.error();
  if (Status moved = robot.moveJ(*q_start, JointMotion{}); !moved.ok()) return moved.error();
  const Nanoseconds cycle_ns = info->cycle_time_ns;
  if (Status rest = waitForRest(robot, clock, cycle_ns, nullptr); !rest.ok()) return rest.error();
  if (Status slept = clock.sleepFor(kSettleNs); !slept.ok()) return slept.error();

  MotionRun run;
  run.info = std::move(*info);
  JointSample start;
  const Result<std::size_t> drained = drainAll(robot, nullptr, start);
  if (!drained.ok()) return drained.error();
  if (*drained == 0) return Error(ErrorKind::kInternal, "the robot sent no joint sample while at rest");
  run.samples.push_back(start);
  const std::span<const PathPoint> points(experiment.locations.data() + 1, experiment.locations.size() - 1);
  if (Status started = robot.startTrajectory(experiment.tool, experiment.frame, points); !started.ok()) {
    return started.error();
  }
  if (Status rest = waitForRest(robot, clock, cycle_ns, &run.samples); !rest.ok()) return rest.error();
  return run;
}

}  // namespace rlw

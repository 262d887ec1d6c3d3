// motion_experiment.cpp — the line and corner experiments of thesis 6.4.4 placed and run on an
// IRobot (rlw/experiments/motion_experiment.hpp).
#include "rlw/experiments/motion_experiment.hpp"

#include <span>
#include <string>

#include <fmt/format.h>

#include "rlw/experiments/robot_drive.hpp"
#include "rlw/job/reference_tools.hpp"
#include "rlw/seam/standard_seam.hpp"

namespace rlw {
namespace {

constexpr Nanoseconds kSettleNs = 500'000'000;  // at rest on L1 before the trajectory starts
constexpr Nanoseconds kLongestMotionNs = 60'000'000'000;

Status noneDropped(IRobot& robot) {
  const Result<RobotStatus> status = robot.status();
  if (!status.ok()) return status.error();
  if (status->samples_dropped == 0) return {};
  return Error::format(ErrorKind::kInternal,
                       "the robot dropped {} joint samples although they were drained every cycle",
                       status->samples_dropped);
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
  return make(kind, Frame{"H", kDefaultStandardSeamT_B_H});
}

MotionExperiment MotionExperiment::make(MotionExperimentKind kind, const Frame& H) {
  const MotionExperimentPath path =
      kind == MotionExperimentKind::kLine ? lineExperimentPath() : cornerExperimentPath();
  MotionExperiment e;
  e.kind = kind;
  e.tool = {"laser", referenceLaserTool()};
  e.frame = {H.name, H.T_B_F * path.T_H_F};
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
  RobotDrive drive(robot, clock, info->cycle_time_ns, 1);
  const Pose T_B_N =
      experiment.frame.T_B_F * experiment.locations.front().T_F_T * experiment.tool.T_N_T.inverse();
  const std::string what = fmt::format("L1 of the {} experiment", toString(experiment.kind));
  if (Status moved = drive.moveToRest(info->spec, T_B_N, kLongestMotionNs, what); !moved.ok()) return moved.error();
  if (Status dropped = noneDropped(robot); !dropped.ok()) return dropped.error();
  if (Status slept = clock.sleepFor(kSettleNs); !slept.ok()) return slept.error();

  MotionRun run;
  run.info = std::move(*info);
  JointSample start;
  const Result<std::size_t> drained = drainJointStream(robot, nullptr, &start);
  if (!drained.ok()) return drained.error();
  if (*drained == 0) return Error(ErrorKind::kInternal, "the robot sent no joint sample while at rest");
  run.samples.push_back(start);
  const std::span<const PathPoint> points(experiment.locations.data() + 1, experiment.locations.size() - 1);
  if (Status started = robot.startTrajectory(experiment.tool, experiment.frame, points); !started.ok()) {
    return started.error();
  }
  const Result<RobotStatus> rest = drive.untilRest(kLongestMotionNs, &run.samples);
  if (!rest.ok()) return rest.error();
  if (Status dropped = noneDropped(robot); !dropped.ok()) return dropped.error();
  if (Status completed = completedAtRest(*rest, fmt::format("the {} experiment", toString(experiment.kind)));
      !completed.ok()) {
    return completed.error();
  }
  return run;
}

}  // namespace rlw

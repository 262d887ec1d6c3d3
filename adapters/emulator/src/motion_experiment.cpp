// motion_experiment.cpp — the line and corner experiments of thesis 6.4.4 and the procedure that
// runs them on an IRobot (rlw/emulator/motion_experiment.hpp).
#include "rlw/emulator/motion_experiment.hpp"

#include <array>
#include <cmath>

#include "rlw/core/units.hpp"
#include "rlw/job/reference_tools.hpp"
#include "rlw/kinematics/igm.hpp"
#include "rlw/seam/standard_seam.hpp"

namespace rlw {
namespace {

constexpr Nanoseconds kSettleNs = 500'000'000;  // at rest on L1 before the trajectory starts
constexpr Nanoseconds kLongestMotionNs = 60'000'000'000;

PathPoint location(double x_mm, double y_mm, double heading_deg, const MotionDescriptor& motion) {
  PathPoint p;
  p.T_F_T = Pose::translation(x_mm, y_mm, 0.0) * Pose::rotZ(degToRad(heading_deg));
  p.motion = motion;
  return p;
}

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
  MotionExperiment e;
  e.kind = kind;
  e.tool = {"laser", referenceLaserTool()};
  MotionDescriptor motion;
  motion.linear_acceleration_mm_s2 = 1000.0;
  motion.linear_deceleration_mm_s2 = 1000.0;
  switch (kind) {
    case MotionExperimentKind::kLine: {
      e.frame = {"H", kDefaultStandardSeamT_B_H};
      // No rotation on a line: generous rotation bounds.
      motion.angular_velocity_rad_s = degToRad(180.0);
      motion.angular_acceleration_rad_s2 = degToRad(1800.0);
      motion.angular_deceleration_rad_s2 = degToRad(1800.0);
      const std::array<double, 5> x_mm = {0.0, 50.0, 150.0, 200.0, 300.0};
      const std::array<double, 5> speed_mm_s = {0.0, 50.0, 100.0, 25.0, 100.0};
      for (std::size_t i = 0; i < x_mm.size(); ++i) {
        motion.linear_velocity_mm_s = i == 0 ? 100.0 : speed_mm_s[i];
        e.locations.push_back(location(x_mm[i], 0.0, 0.0, motion));
      }
      break;
    }
    case MotionExperimentKind::kCorner: {
      e.frame = {"H", kDefaultStandardSeamT_B_H * Pose::rotZ(degToRad(-30.0))};
      motion.linear_velocity_mm_s = 100.0;
      motion.angular_velocity_rad_s = degToRad(60.0);
      motion.angular_acceleration_rad_s2 = degToRad(600.0);
      motion.angular_deceleration_rad_s2 = degToRad(600.0);
      constexpr double kLegMm = 100.0;
      constexpr double kRadiusMm = 50.0;
      e.locations.push_back(location(0.0, 0.0, 0.0, motion));
      for (int i = 0; i <= 4; ++i) {  // the arc, centre (leg, radius), in four segments of 22.5°
        const double heading_deg = 22.5 * i;
        const double a = degToRad(heading_deg);
        e.locations.push_back(
            location(kLegMm + kRadiusMm * std::sin(a), kRadiusMm * (1.0 - std::cos(a)), heading_deg, motion));
      }
      e.locations.push_back(location(kLegMm + kRadiusMm, kRadiusMm + kLegMm, 90.0, motion));
      break;
    }
  }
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

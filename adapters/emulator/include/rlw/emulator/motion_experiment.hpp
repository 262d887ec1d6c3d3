// rlw/emulator/motion_experiment.hpp — the two experiments with which thesis 6.4.4 shows the
// real-time setpoint generator at work (their paths: rlw/motion/motion_experiments.hpp), as a
// robot-independent procedure on IRobot and IClock.
//
// Both carry the thesis' laser tool (table 5.2) with tool x along the path and tool z along the
// surface normal (docs/conventions.md), in a product frame H placed like the standard seams
// (kDefaultStandardSeamT_B_H, turned −30° about z for the corner) where an RX90 follows them in
// lefty-above-positive at least 40° from every joint limit and from the wrist and elbow
// singularities. docs/emulator.md has the figures the emulated cell reaches.
#pragma once

#include <string_view>
#include <vector>

#include "rlw/core/result.hpp"
#include "rlw/interfaces/i_clock.hpp"
#include "rlw/interfaces/i_robot.hpp"
#include "rlw/interfaces/joint_sample.hpp"
#include "rlw/motion/frame.hpp"
#include "rlw/motion/motion_experiments.hpp"
#include "rlw/motion/path_point.hpp"
#include "rlw/motion/tool.hpp"

namespace rlw {

enum class MotionExperimentKind { kLine, kCorner };

/// "line", "corner".
std::string_view toString(MotionExperimentKind kind) noexcept;
/// kNotFound listing the names allowed.
Result<MotionExperimentKind> motionExperimentFromName(std::string_view name);

struct MotionExperiment {
  MotionExperimentKind kind = MotionExperimentKind::kLine;
  Tool tool;
  Frame frame;
  /// L1 … Ln, T_F_T. The robot starts at rest on L1, whose motion and equipment are unused.
  std::vector<PathPoint> locations;
  /// The geometry the locations program (in F).
  std::vector<ProgrammedPiece> geometry;

  static MotionExperiment make(MotionExperimentKind kind);
};

/// What a run recorded: the joint samples from the start at rest on L1 (the first) to the first
/// sample at rest on Ln (the last), one per controller cycle.
struct MotionRun {
  std::vector<JointSample> samples;
  RobotInfo info;
};

/// Runs an experiment: enables power, moves the tool to L1 with a joint move (the
/// lefty-above-positive solution, half speed), waits half a second there, then starts the
/// trajectory through L2 … Ln and sleeps one cycle at a time, draining the joint stream, until
/// the robot is at rest. Errors: those of the robot and clock calls; kTimeout when a motion takes
/// more than a minute; kInternal when the robot reports dropped samples.
Result<MotionRun> runMotionExperiment(IRobot& robot, IClock& clock, const MotionExperiment& experiment);

}  // namespace rlw

// rlw/experiments/motion_experiment.hpp — the two experiments with which thesis 6.4.4 shows the
// real-time setpoint generator at work (their paths: rlw/motion/motion_experiments.hpp), placed for
// a robot and run on any IRobot and IClock. Defined once: the emulator's tests, the conformance
// suite's trajectories (rlw/conformance/test_trajectory.hpp) and `rlw sim motion` use these.
//
// Both carry the thesis' laser tool (table 5.2) with tool x along the path and tool z along the
// surface normal (docs/conventions.md), in a product frame H — by default placed like the standard
// seams (kDefaultStandardSeamT_B_H) — turned by the path's T_H_F (−30° about z for the corner),
// where an RX90 follows them in lefty-above-positive at least 40° from every joint limit and from
// the wrist and elbow singularities. docs/emulator.md has the figures the emulated cell reaches.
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

  /// The experiment in the frame "H" at kDefaultStandardSeamT_B_H.
  static MotionExperiment make(MotionExperimentKind kind);
  /// The experiment in the product frame H given (F = H · T_H_F keeps H's name).
  static MotionExperiment make(MotionExperimentKind kind, const Frame& H);
};

/// What a run recorded: the joint samples from the start at rest on L1 (the first) to the first
/// sample at rest on Ln (the last), one per controller cycle.
struct MotionRun {
  std::vector<JointSample> samples;
  RobotInfo info;
};

/// Runs an experiment with a RobotDrive ticking every cycle (rlw/experiments/robot_drive.hpp):
/// moves the tool to L1 (moveToRest: a joint move, lefty-above-positive, half speed), waits half
/// a second there, then starts the trajectory through L2 … Ln and records the joint stream until
/// the robot is at rest. Errors: those of the robot and clock calls; kTimeout when a motion takes
/// more than a minute; kInternal when a motion does not complete or the robot reports dropped
/// samples.
Result<MotionRun> runMotionExperiment(IRobot& robot, IClock& clock, const MotionExperiment& experiment);

}  // namespace rlw

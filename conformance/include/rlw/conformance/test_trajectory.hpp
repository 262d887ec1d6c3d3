// rlw/conformance/test_trajectory.hpp — the trajectories the Robot.Motion suite drives: the
// thesis' line and corner experiments (6.4.4) and seeded random smooth paths, for the thesis' laser
// tool in a product frame H where an RX-series arm reaches them (docs/conformance.md, "Motions").
//
// All lie in the plane z_H = 0 of the standard seams (rlw/seam/standard_seam.hpp) with the tool
// aligned to the seam frame: tool x along the path, tool z the outward normal z_H
// (docs/conventions.md), the random paths tilting it by a few degrees.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "rlw/geometry/pose.hpp"
#include "rlw/kinematics/robot_spec.hpp"
#include "rlw/motion/frame.hpp"
#include "rlw/motion/motion_experiments.hpp"
#include "rlw/motion/path_point.hpp"
#include "rlw/motion/tool.hpp"

namespace rlw::conformance {

struct TestTrajectory {
  std::string name;  ///< "line", "corner", "random-7", ... for messages
  Tool tool;
  Frame frame;
  /// Where the tool stands when the trajectory starts: the start of its first segment.
  Pose T_F_T_start;
  /// The locations, each with the descriptor of the segment that ends there.
  std::vector<PathPoint> points;
  /// The geometry the locations program, in F, where the trajectory has one (the thesis'
  /// experiments); empty for the random paths.
  std::vector<ProgrammedPiece> geometry;
  /// Moved onto the robot's work frame already (MotionSession::place): placing it again is a no-op.
  bool in_work_frame = false;
};

/// The thesis' laser tool L (table 5.2).
Tool conformanceTool();
/// The product frame H: the standard-seam placement kDefaultStandardSeamT_B_H, its position scaled
/// by the arm's reach over the RX90's (so exactly that placement on an RX90).
Frame conformanceFrame(const RobotSpec& spec);

/// The line experiment of 6.4.4 (rlw/motion/motion_experiments.hpp) in H, with its geometry.
TestTrajectory lineTrajectory(const RobotSpec& spec);
/// The corner experiment of 6.4.4 (ibid.) in H turned −30° about z_H (its T_H_F), to keep the arm
/// away from its limits, with its geometry.
TestTrajectory cornerTrajectory(const RobotSpec& spec);
/// A random smooth path from a seed: `locations` steps of 10 to 20 mm, the heading turning up to
/// 20° a step (kept within −15° to 45° of x_H), up to ±4 mm out of the plane, the tool tilted up to
/// ±4° about x and y; speeds 60 to 120 mm/s, 60°/s, 1 m/s², 600°/s². The same seed, the same path.
TestTrajectory randomSmoothTrajectory(const RobotSpec& spec, std::uint64_t seed, std::size_t locations);
/// A straight 200 mm line at 100 mm/s (locations at 150 and 200 mm), for the stop checks.
TestTrajectory stopTrajectory(const RobotSpec& spec);

}  // namespace rlw::conformance

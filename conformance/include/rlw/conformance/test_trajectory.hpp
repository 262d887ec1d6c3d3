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
};

/// The thesis' laser tool L (table 5.2).
Tool conformanceTool();
/// The product frame H: the standard-seam placement kDefaultStandardSeamT_B_H, its position scaled
/// by the arm's reach over the RX90's (so exactly that placement on an RX90).
Frame conformanceFrame(const RobotSpec& spec);

/// The line experiment of 6.4.4 (figures 6.5, 6.6): 5 locations on x_H at 0 (the start), 50, 150,
/// 200 and 300 mm; segment speeds 50, 100, 25 and 100 mm/s; 1 m/s²; no rotation (rotational bounds
/// 180°/s and 1800°/s²).
TestTrajectory lineTrajectory(const RobotSpec& spec);
/// The corner experiment of 6.4.4 (figures 6.7–6.10): 7 locations, 6 segments: 100 mm along x_H, a
/// 90° arc of radius 50 mm in four segments turning the tool 90° about z_H, 100 mm along y_H;
/// 100 mm/s, 60°/s, 1 m/s², 600°/s² (RLW's choice; the thesis gives none). Its frame is H turned
/// −30° about z_H, to keep the arm away from its limits.
TestTrajectory cornerTrajectory(const RobotSpec& spec);
/// A random smooth path from a seed: `locations` steps of 10 to 20 mm, the heading turning up to
/// 20° a step (kept within −15° to 45° of x_H), up to ±4 mm out of the plane, the tool tilted up to
/// ±4° about x and y; speeds 60 to 120 mm/s, 60°/s, 1 m/s², 600°/s². The same seed, the same path.
TestTrajectory randomSmoothTrajectory(const RobotSpec& spec, std::uint64_t seed, std::size_t locations);
/// A straight 200 mm line at 100 mm/s (locations at 150 and 200 mm), for the stop checks.
TestTrajectory stopTrajectory(const RobotSpec& spec);

}  // namespace rlw::conformance

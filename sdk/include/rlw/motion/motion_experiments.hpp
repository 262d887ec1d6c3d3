// rlw/motion/motion_experiments.hpp — the two experiments with which thesis 6.4.4 shows the
// real-time setpoint generator at work, defined once for the SDK's tests, the emulated cell, the
// conformance suite and the `rlw` tool, with the geometry they program, so that a desired path can
// be measured against it:
//
//   line    locations at 0 (the start), 50, 150, 200 and 300 mm along x; segment speeds 50, 100,
//           25 and 100 mm/s; 1 m/s²; no rotation (rotational bounds 180°/s, 1800°/s²)
//           (figures 6.5, 6.6);
//   corner  seven locations: the start, 100 mm along x, a 90° arc of radius 50 mm turning towards
//           +y in four segments of 22.5°, 100 mm along y; the tool turns 90° about z with the arc
//           and keeps its orientation on the legs; 100 mm/s, 60°/s, 1 m/s², 600°/s² (RLW's choice;
//           the thesis gives none) (figures 6.7–6.10).
//
// Both lie in the plane z = 0 of their frame F with the tool aligned to the path: tool x along it,
// tool z the surface normal (docs/conventions.md). Where F sits is the caller's choice; on an RX90
// with the thesis' laser tool, F = H (kDefaultStandardSeamT_B_H) for the line and H turned −30°
// about z for the corner (T_H_F below) keep the arm 40° from its limits (docs/emulator.md).
#pragma once

#include <span>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "rlw/geometry/pose.hpp"
#include "rlw/motion/path_point.hpp"

namespace rlw {

/// A piece of programmed geometry in F: the straight line from `from` to `to`, or the arc of the
/// circle around `centre` through `from` and `to` (the shorter way, in the plane z = 0).
struct ProgrammedPiece {
  enum class Kind { kLine, kArc };
  Kind kind = Kind::kLine;
  Eigen::Vector3d from = Eigen::Vector3d::Zero();
  Eigen::Vector3d to = Eigen::Vector3d::Zero();
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  /// The tool's orientation about z along the piece, from its start to its end (constant on a leg).
  double heading_from_rad = 0.0;
  double heading_to_rad = 0.0;

  /// The distance from p to the piece (to the segment, or to the arc between its ends).
  double distanceTo(const Eigen::Vector3d& p) const noexcept;
  /// Where along the piece p lies, 0 at `from` to 1 at `to` (clamped).
  double fractionAt(const Eigen::Vector3d& p) const noexcept;
  /// Length in mm.
  double length() const noexcept;
};

struct MotionExperimentPath {
  std::string_view name;
  /// The frame F of the experiment in the product frame H.
  Pose T_H_F;
  /// L1: where the tool stands, at rest, when the trajectory starts.
  Pose T_F_T_start;
  /// L2 … Ln, each with the descriptor of the segment that ends there.
  std::vector<PathPoint> points;
  /// The geometry that the locations program, from L1 to Ln.
  std::vector<ProgrammedPiece> geometry;

  /// The distance from p (in F) to the nearest piece of the geometry.
  double distanceToGeometry(const Eigen::Vector3d& p) const noexcept;
};

/// The corner's descriptor at another linear speed: 60°/s, 1 m/s², 600°/s².
MotionDescriptor thesisMotionDescriptor(double linear_velocity_mm_s);

MotionExperimentPath lineExperimentPath();
MotionExperimentPath cornerExperimentPath();

}  // namespace rlw

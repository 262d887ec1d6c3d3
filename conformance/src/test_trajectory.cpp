// test_trajectory.cpp — the Robot.Motion suite's trajectories (rlw/conformance/test_trajectory.hpp).
#include "rlw/conformance/test_trajectory.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "rlw/core/random.hpp"
#include "rlw/core/units.hpp"
#include "rlw/experiments/motion_experiment.hpp"
#include "rlw/job/reference_tools.hpp"
#include "rlw/motion/motion_experiments.hpp"
#include "rlw/seam/standard_seam.hpp"

namespace rlw::conformance {
namespace {

// The tool at (x, y, z) in H, x along `heading` in the plane, z the normal z_H.
Pose inPlane(double x_mm, double y_mm, double z_mm, double heading_rad) {
  return Pose::translation(x_mm, y_mm, z_mm) * Pose::rotZ(heading_rad);
}

TestTrajectory begin(const RobotSpec& spec, std::string name) {
  TestTrajectory t;
  t.name = std::move(name);
  t.tool = conformanceTool();
  t.frame = conformanceFrame(spec);
  t.T_F_T_start = inPlane(0.0, 0.0, 0.0, 0.0);
  return t;
}

}  // namespace

Tool conformanceTool() { return Tool{"laser", referenceLaserTool()}; }

Frame conformanceFrame(const RobotSpec& spec) {
  const double scale = spec.geometry.maxReachMm() / RobotSpec::rx90().geometry.maxReachMm();
  const Pose& placement = kDefaultStandardSeamT_B_H;
  return Frame{"product", Pose(placement.position() * scale, placement.orientation())};
}

namespace {

// One of the thesis' experiments (rlw/experiments/motion_experiment.hpp) placed in the conformance
// frame: its tool, its frame F = H · T_H_F, L1 as the start and L2 … Ln as the points.
TestTrajectory experiment(const RobotSpec& spec, MotionExperimentKind kind) {
  const MotionExperiment e = MotionExperiment::make(kind, conformanceFrame(spec));
  TestTrajectory t;
  t.name = std::string(toString(kind));
  t.tool = e.tool;
  t.frame = e.frame;
  t.T_F_T_start = e.locations.front().T_F_T;
  t.points.assign(e.locations.begin() + 1, e.locations.end());
  t.geometry = e.geometry;
  return t;
}

}  // namespace

TestTrajectory lineTrajectory(const RobotSpec& spec) { return experiment(spec, MotionExperimentKind::kLine); }

TestTrajectory cornerTrajectory(const RobotSpec& spec) { return experiment(spec, MotionExperimentKind::kCorner); }

TestTrajectory randomSmoothTrajectory(const RobotSpec& spec, std::uint64_t seed, std::size_t locations) {
  TestTrajectory t = begin(spec, fmt::format("random-{}", seed));
  Random random(seed);
  double heading = 0.0;
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < locations; ++i) {
    heading = std::clamp(heading + random.symmetric(degToRad(20.0)), degToRad(-15.0), degToRad(45.0));
    const double step = random.uniform(10.0, 20.0);
    p.x() += step * std::cos(heading);
    p.y() += step * std::sin(heading);
    p.z() = std::clamp(0.6 * p.z() + random.symmetric(2.0), -4.0, 4.0);
    const Pose tilt =
        Pose::rotX(random.symmetric(degToRad(4.0))) * Pose::rotY(random.symmetric(degToRad(4.0)));
    t.points.push_back({Pose::translation(p) * Pose::rotZ(heading) * tilt,
                        thesisMotionDescriptor(random.uniform(60.0, 120.0)),
                        {}});
  }
  return t;
}

TestTrajectory stopTrajectory(const RobotSpec& spec) {
  TestTrajectory t = begin(spec, "stop-line");
  t.points.push_back({inPlane(150.0, 0.0, 0.0, 0.0), thesisMotionDescriptor(100.0), {}});
  t.points.push_back({inPlane(200.0, 0.0, 0.0, 0.0), thesisMotionDescriptor(100.0), {}});
  return t;
}

}  // namespace rlw::conformance

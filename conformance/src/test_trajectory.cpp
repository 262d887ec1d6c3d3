// test_trajectory.cpp — the Robot.Motion suite's trajectories (rlw/conformance/test_trajectory.hpp).
#include "rlw/conformance/test_trajectory.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "rlw/core/random.hpp"
#include "rlw/core/units.hpp"
#include "rlw/job/reference_tools.hpp"
#include "rlw/seam/standard_seam.hpp"

namespace rlw::conformance {
namespace {

// The tool at (x, y, z) in H, x along `heading` in the plane, z the normal z_H.
Pose inPlane(double x_mm, double y_mm, double z_mm, double heading_rad) {
  return Pose::translation(x_mm, y_mm, z_mm) * Pose::rotZ(heading_rad);
}

// The thesis' corner descriptor of 6.4.4: 100 mm/s, 60°/s, 1 m/s²; angular acceleration 600°/s².
MotionDescriptor thesisDescriptor(double linear_velocity_mm_s) {
  MotionDescriptor m;
  m.linear_velocity_mm_s = linear_velocity_mm_s;
  m.linear_acceleration_mm_s2 = 1000.0;
  m.linear_deceleration_mm_s2 = 1000.0;
  m.angular_velocity_rad_s = degToRad(60.0);
  m.angular_acceleration_rad_s2 = degToRad(600.0);
  m.angular_deceleration_rad_s2 = degToRad(600.0);
  return m;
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

TestTrajectory lineTrajectory(const RobotSpec& spec) {
  TestTrajectory t = begin(spec, "line");
  const struct {
    double x_mm;
    double speed_mm_s;
  } ends[] = {{50.0, 50.0}, {150.0, 100.0}, {200.0, 25.0}, {300.0, 100.0}};
  for (const auto& e : ends) {
    MotionDescriptor m = thesisDescriptor(e.speed_mm_s);
    // No rotation on a line: generous rotation bounds.
    m.angular_velocity_rad_s = degToRad(180.0);
    m.angular_acceleration_rad_s2 = degToRad(1800.0);
    m.angular_deceleration_rad_s2 = degToRad(1800.0);
    t.points.push_back({inPlane(e.x_mm, 0.0, 0.0, 0.0), m, {}});
  }
  return t;
}

TestTrajectory cornerTrajectory(const RobotSpec& spec) {
  TestTrajectory t = begin(spec, "corner");
  t.frame.T_B_F = t.frame.T_B_F * Pose::rotZ(degToRad(-30.0));
  constexpr double kLeg = 100.0;
  constexpr double kRadius = 50.0;
  for (int i = 0; i <= 4; ++i) {  // the arc, centre (leg, radius), in four segments of 22.5°
    const double heading = degToRad(22.5 * i);
    t.points.push_back(
        {inPlane(kLeg + kRadius * std::sin(heading), kRadius * (1.0 - std::cos(heading)), 0.0, heading),
         thesisDescriptor(100.0),
         {}});
  }
  t.points.push_back(
      {inPlane(kLeg + kRadius, kRadius + kLeg, 0.0, degToRad(90.0)), thesisDescriptor(100.0), {}});
  return t;
}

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
                        thesisDescriptor(random.uniform(60.0, 120.0)),
                        {}});
  }
  return t;
}

TestTrajectory stopTrajectory(const RobotSpec& spec) {
  TestTrajectory t = begin(spec, "stop-line");
  t.points.push_back({inPlane(150.0, 0.0, 0.0, 0.0), thesisDescriptor(100.0), {}});
  t.points.push_back({inPlane(200.0, 0.0, 0.0, 0.0), thesisDescriptor(100.0), {}});
  return t;
}

}  // namespace rlw::conformance

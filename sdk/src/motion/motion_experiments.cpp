// motion_experiments.cpp — the line and corner experiments of thesis 6.4.4 and their programmed
// geometry (rlw/motion/motion_experiments.hpp).
#include "rlw/motion/motion_experiments.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "rlw/core/units.hpp"

namespace rlw {
namespace {

constexpr double kLegMm = 100.0;
constexpr double kRadiusMm = 50.0;

Pose inPlane(double x_mm, double y_mm, double heading_deg) {
  return Pose::translation(x_mm, y_mm, 0.0) * Pose::rotZ(degToRad(heading_deg));
}

ProgrammedPiece line(const Eigen::Vector3d& from, const Eigen::Vector3d& to, double heading_rad) {
  ProgrammedPiece p;
  p.from = from;
  p.to = to;
  p.heading_from_rad = p.heading_to_rad = heading_rad;
  return p;
}

// The angle of v − centre about z.
double angleAbout(const Eigen::Vector3d& centre, const Eigen::Vector3d& v) {
  return std::atan2(v.y() - centre.y(), v.x() - centre.x());
}

// The signed sweep from `from` to `to` about the centre, the shorter way.
double sweep(const ProgrammedPiece& p) {
  double a = angleAbout(p.centre, p.to) - angleAbout(p.centre, p.from);
  while (a > 3.141592653589793) a -= 2.0 * 3.141592653589793;
  while (a < -3.141592653589793) a += 2.0 * 3.141592653589793;
  return a;
}

}  // namespace

MotionDescriptor thesisMotionDescriptor(double linear_velocity_mm_s) {
  MotionDescriptor m;
  m.linear_velocity_mm_s = linear_velocity_mm_s;
  m.linear_acceleration_mm_s2 = 1000.0;
  m.linear_deceleration_mm_s2 = 1000.0;
  m.angular_velocity_rad_s = degToRad(60.0);
  m.angular_acceleration_rad_s2 = degToRad(600.0);
  m.angular_deceleration_rad_s2 = degToRad(600.0);
  return m;
}

double ProgrammedPiece::fractionAt(const Eigen::Vector3d& p) const noexcept {
  if (kind == Kind::kLine) {
    const Eigen::Vector3d d = to - from;
    const double l2 = d.squaredNorm();
    return l2 > 0.0 ? std::clamp((p - from).dot(d) / l2, 0.0, 1.0) : 0.0;
  }
  const double total = sweep(*this);
  double a = angleAbout(centre, p) - angleAbout(centre, from);
  while (a - 0.5 * total > 3.141592653589793) a -= 2.0 * 3.141592653589793;
  while (a - 0.5 * total < -3.141592653589793) a += 2.0 * 3.141592653589793;
  return total != 0.0 ? std::clamp(a / total, 0.0, 1.0) : 0.0;
}

double ProgrammedPiece::distanceTo(const Eigen::Vector3d& p) const noexcept {
  const double f = fractionAt(p);
  if (kind == Kind::kLine) return (from + f * (to - from) - p).norm();
  const double r = (from - centre).norm();
  const double a = angleAbout(centre, from) + f * sweep(*this);
  const Eigen::Vector3d on = centre + Eigen::Vector3d(r * std::cos(a), r * std::sin(a), 0.0);
  return (on - p).norm();
}

double ProgrammedPiece::length() const noexcept {
  if (kind == Kind::kLine) return (to - from).norm();
  return (from - centre).norm() * std::abs(sweep(*this));
}

double MotionExperimentPath::distanceToGeometry(const Eigen::Vector3d& p) const noexcept {
  double best = std::numeric_limits<double>::infinity();
  for (const ProgrammedPiece& piece : geometry) best = std::min(best, piece.distanceTo(p));
  return best;
}

MotionExperimentPath lineExperimentPath() {
  MotionExperimentPath e;
  e.name = "line";
  e.T_F_T_start = inPlane(0.0, 0.0, 0.0);
  const std::array<double, 4> x_mm = {50.0, 150.0, 200.0, 300.0};
  const std::array<double, 4> speed_mm_s = {50.0, 100.0, 25.0, 100.0};
  for (std::size_t i = 0; i < x_mm.size(); ++i) {
    MotionDescriptor m = thesisMotionDescriptor(speed_mm_s[i]);
    m.angular_velocity_rad_s = degToRad(180.0);
    m.angular_acceleration_rad_s2 = degToRad(1800.0);
    m.angular_deceleration_rad_s2 = degToRad(1800.0);
    e.points.push_back({inPlane(x_mm[i], 0.0, 0.0), m, {}});
  }
  e.geometry.push_back(line(Eigen::Vector3d::Zero(), Eigen::Vector3d(300.0, 0.0, 0.0), 0.0));
  return e;
}

MotionExperimentPath cornerExperimentPath() {
  MotionExperimentPath e;
  e.name = "corner";
  e.T_H_F = Pose::rotZ(degToRad(-30.0));
  e.T_F_T_start = inPlane(0.0, 0.0, 0.0);
  for (int i = 0; i <= 4; ++i) {  // the arc, centre (leg, radius), in four segments of 22.5°
    const double heading_deg = 22.5 * i;
    const double a = degToRad(heading_deg);
    e.points.push_back({inPlane(kLegMm + kRadiusMm * std::sin(a), kRadiusMm * (1.0 - std::cos(a)), heading_deg),
                        thesisMotionDescriptor(100.0),
                        {}});
  }
  e.points.push_back({inPlane(kLegMm + kRadiusMm, kRadiusMm + kLegMm, 90.0), thesisMotionDescriptor(100.0), {}});
  const Eigen::Vector3d arc_start(kLegMm, 0.0, 0.0);
  const Eigen::Vector3d arc_end(kLegMm + kRadiusMm, kRadiusMm, 0.0);
  e.geometry.push_back(line(Eigen::Vector3d::Zero(), arc_start, 0.0));
  ProgrammedPiece arc;
  arc.kind = ProgrammedPiece::Kind::kArc;
  arc.from = arc_start;
  arc.to = arc_end;
  arc.centre = Eigen::Vector3d(kLegMm, kRadiusMm, 0.0);
  arc.heading_from_rad = 0.0;
  arc.heading_to_rad = degToRad(90.0);
  e.geometry.push_back(arc);
  e.geometry.push_back(line(arc_end, Eigen::Vector3d(kLegMm + kRadiusMm, kRadiusMm + kLegMm, 0.0), degToRad(90.0)));
  return e;
}

}  // namespace rlw

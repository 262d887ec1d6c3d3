// location_tangents.cpp — tangents and rotation rates at the locations of a trajectory
// (rlw/motion/location_tangents.hpp; thesis 6.4.1–6.4.2; docs/motion.md, "Path shape").
#include "rlw/motion/location_tangents.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rlw {
namespace {

// Curvature changes below this (1/mm) are rounding: the side counts as not changing.
constexpr double kSameCurvature = 1e-9;
// Two side estimates this far apart (their weighted mean shorter than this) mean the path turns
// back at the location: its position comes to rest there.
constexpr double kTurnsBack = 0.5;
constexpr double kUnknown = std::numeric_limits<double>::infinity();

// Weighted mean of two estimates, Akima's rule: `wa` weighs `a`, `wb` weighs `b`. An infinite
// weight (a change the window cannot see) outweighs any finite one; two equal kinds give the mean.
template <typename V>
V akimaMean(const V& a, double wa, const V& b, double wb) noexcept {
  if (std::isinf(wa) || std::isinf(wb)) {
    if (std::isinf(wa) && std::isinf(wb)) return 0.5 * (a + b);
    return std::isinf(wa) ? a : b;
  }
  return (wa * a + wb * b) / (wa + wb);
}

}  // namespace

Eigen::Vector3d circleTangentAt(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                const Eigen::Vector3d& c) noexcept {
  const Eigen::Vector3d u = b - a;
  const Eigen::Vector3d v = c - a;
  // Perpendicular to the radius at a (the centre o satisfies 2 o·u = |u|², 2 o·v = |v|²) and in the
  // plane of the three points; along u when they are collinear with c beyond b.
  const Eigen::Vector3d t = v.squaredNorm() * u - u.squaredNorm() * v;
  const double n = t.norm();
  if (!(n > 0.0) || u.squaredNorm() == 0.0) return Eigen::Vector3d::Zero();
  return t / n;
}

Eigen::Vector3d circleCurvature(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                const Eigen::Vector3d& c) noexcept {
  const Eigen::Vector3d u = b - a;
  const Eigen::Vector3d v = c - b;
  const Eigen::Vector3d w = u.cross(v);
  const double w_norm = w.norm();
  // Collinear (or coinciding) points: relative to the points' spread, the cross product vanishes.
  if (!(w_norm > 1e-12 * u.norm() * v.norm())) return Eigen::Vector3d::Zero();
  // κ = 1/R = 2 sin(angle at b) / |c − a| = 2 |u × v| / (|u| |v| |u + v|), along the plane's normal.
  return (2.0 / (u.norm() * v.norm() * (u + v).norm())) * w;
}

Eigen::Vector3d locationTangent(const TangentWindow& window) noexcept {
  const auto& p = window.p;
  const int before = std::clamp(window.before, 0, 3);
  const int after = std::clamp(window.after, 0, 3);
  if (before < 1 || after < 1) return Eigen::Vector3d::Zero();
  const Eigen::Vector3d chord_in = p[3] - p[2];
  const Eigen::Vector3d chord_out = p[4] - p[3];
  if (chord_in.norm() < kStillChordMm || chord_out.norm() < kStillChordMm) return Eigen::Vector3d::Zero();

  const bool has_left = before >= 2 && (p[2] - p[1]).norm() >= kStillChordMm;
  const bool has_right = after >= 2 && (p[5] - p[4]).norm() >= kStillChordMm;
  const auto collinear = [&](std::size_t a) { return circleCurvature(p[a], p[a + 1], p[a + 2]).norm() < kSameCurvature; };
  // A side is straight when every triple the window holds on it is collinear: n lies on or at the
  // end of a straight run, which stays straight.
  const bool left_straight = has_left && collinear(1) && (before < 3 || collinear(0));
  const bool right_straight = has_right && collinear(3) && (after < 3 || collinear(4));
  const Eigen::Vector3d t_left = has_left ? Eigen::Vector3d(-circleTangentAt(p[3], p[2], p[1])) : Eigen::Vector3d::Zero();
  const Eigen::Vector3d t_right = has_right ? circleTangentAt(p[3], p[4], p[5]) : Eigen::Vector3d::Zero();
  Eigen::Vector3d t;
  if (left_straight || right_straight) {
    t = left_straight && right_straight ? Eigen::Vector3d(0.5 * (t_left + t_right)) : (left_straight ? t_left : t_right);
  } else if ((!has_left || !has_right) && collinear(2)) {
    t = p[4] - p[2];  // a straight run through n whose one side the window cannot see further
  } else if (!has_left && !has_right) {
    t = circleTangentAt(p[3], p[4], p[2]);  // the circle through n − 1, n, n + 1
  } else if (!has_left || !has_right) {
    // One side's circle is missing: in its place the circle through n − 1, n, n + 1, weighted the
    // same way against the other side's (a constant curvature on the other side wins outright).
    const Eigen::Vector3d t_central = circleTangentAt(p[3], p[4], p[2]);
    const Eigen::Vector3d k_central = circleCurvature(p[2], p[3], p[4]);
    if (!has_left) {
      const Eigen::Vector3d k_right = circleCurvature(p[3], p[4], p[5]);
      const double w_central = after >= 3 ? (k_right - circleCurvature(p[4], p[5], p[6])).norm() : kUnknown;
      t = w_central < kSameCurvature ? t_right : akimaMean(t_central, w_central, t_right, (k_central - k_right).norm());
    } else {
      const Eigen::Vector3d k_left = circleCurvature(p[1], p[2], p[3]);
      const double w_central = before >= 3 ? (k_left - circleCurvature(p[0], p[1], p[2])).norm() : kUnknown;
      t = w_central < kSameCurvature ? t_left : akimaMean(t_central, w_central, t_left, (k_central - k_left).norm());
    }
  } else {
    const Eigen::Vector3d k_left = circleCurvature(p[1], p[2], p[3]);
    const Eigen::Vector3d k_right = circleCurvature(p[3], p[4], p[5]);
    // Weight of the left estimate: how much the curvature changes on the right, and vice versa.
    const double w_left = after >= 3 ? (k_right - circleCurvature(p[4], p[5], p[6])).norm() : kUnknown;
    const double w_right = before >= 3 ? (k_left - circleCurvature(p[0], p[1], p[2])).norm() : kUnknown;
    if (w_left < kSameCurvature && w_right < kSameCurvature) {
      // Neither side changes: two arcs of constant curvature meet here. The flatter one keeps its
      // shape; two equally curved ones share the mean.
      const double left = k_left.norm();
      const double right = k_right.norm();
      if (left + kSameCurvature < right) {
        t = t_left;
      } else if (right + kSameCurvature < left) {
        t = t_right;
      } else {
        t = 0.5 * (t_left + t_right);
      }
    } else {
      t = akimaMean(t_left, w_left, t_right, w_right);
    }
  }
  const double n = t.norm();
  if (!(n > kTurnsBack) || t.dot(chord_in) <= 0.0 || t.dot(chord_out) <= 0.0) return Eigen::Vector3d::Zero();
  return t / n;
}

Eigen::Vector3d endTangent(const Eigen::Vector3d& chord, const Eigen::Vector3d& neighbour_tangent) noexcept {
  const double c = chord.norm();
  if (c < kStillChordMm) return Eigen::Vector3d::Zero();
  const Eigen::Vector3d u = chord / c;
  const Eigen::Vector3d& t1 = neighbour_tangent;
  // The neighbour's tangent off the chord, from the cross product, which stays accurate when t1
  // lies (almost) along the chord; mirrored to the chord's other side.
  const double alpha = std::atan2(u.cross(t1).norm(), u.dot(t1));
  if (t1.squaredNorm() == 0.0 || alpha < 1e-12) return u;
  const Eigen::Vector3d v = (t1 - t1.dot(u) * u).normalized();
  return std::cos(alpha) * u - std::sin(alpha) * v;
}

double hermiteTangentLength(const Eigen::Vector3d& chord, const Eigen::Vector3d& t0,
                            const Eigen::Vector3d& t1) noexcept {
  const double c = chord.norm();
  if (!(c > 0.0)) return 0.0;
  const Eigen::Vector3d u = chord / c;
  const auto offChord = [&](const Eigen::Vector3d& t) { return std::acos(std::clamp(t.dot(u), -1.0, 1.0)); };
  const bool has0 = t0.squaredNorm() > 0.0;
  const bool has1 = t1.squaredNorm() > 0.0;
  double phi = 0.0;
  if (has0 && has1) {
    phi = offChord(t0) + offChord(t1);
  } else if (has0 || has1) {
    phi = 2.0 * offChord(has0 ? t0 : t1);
  }
  phi = std::min(phi, 3.141592653589793);
  const double cq = std::cos(0.25 * phi);
  return c / (cq * cq);
}

Eigen::Vector3d locationRate(const RateWindow& window) noexcept {
  const RateWindow& w = window;
  if ((w.has_in && !w.turns_in) || (w.has_out && !w.turns_out)) return Eigen::Vector3d::Zero();
  if (!w.has_in) return w.has_out ? w.w_out : Eigen::Vector3d::Zero();
  if (!w.has_out) return w.w_in;
  return (w.h_out * w.w_in + w.h_in * w.w_out) / (w.h_in + w.h_out);
}

}  // namespace rlw

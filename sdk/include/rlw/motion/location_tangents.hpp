// rlw/motion/location_tangents.hpp — the tangents and rotation rates that the setpoint generator
// (thesis 6.4.1–6.4.2, eq. 6.6–6.8 and 6.13) gives its path at the locations: for the position, the
// tangent of the circle (or line) through three consecutive locations on either side, weighted
// Akima-style by how much the curvature changes on the other side; for the orientation, the
// three-point rate of the segments on either side, except that a still segment's rate of zero wins. Both are exact on lines and circles, so a run of collinear locations is
// a straight line and an arc through its locations stays on its circle (docs/motion.md, "Path
// shape", has the derivation and the figures).
#pragma once

#include <array>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace rlw {

/// A segment whose chord is shorter than this does not translate: its locations are one place,
/// and the tool's position comes to rest at both (the segment only turns the tool).
inline constexpr double kStillChordMm = 1e-3;
/// A segment that turns less than this does not rotate: the orientation stays still along it.
inline constexpr double kStillTurnRad = 1e-7;

/// The unit tangent at `a` of the circle through a, b and c, pointing toward b (the direction of
/// a→b when the three are collinear): |c−a|² (b−a) − |b−a|² (c−a), normalised. Zero when two of
/// the points coincide.
Eigen::Vector3d circleTangentAt(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                const Eigen::Vector3d& c) noexcept;

/// The curvature of the circle through a, b and c as a vector: 1/R along the normal of the circle's
/// plane, oriented by the travel a → b → c — the same for any three points of one circle in the
/// order of travel, and zero on a line (or when two points coincide).
Eigen::Vector3d circleCurvature(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                const Eigen::Vector3d& c) noexcept;

/// Location n and up to three locations on either side of it: p[3] is location n, p[3 − i] the
/// i-th before it (i ≤ before), p[3 + i] the i-th after it (i ≤ after).
struct TangentWindow {
  std::array<Eigen::Vector3d, 7> p{};
  int before = 0;
  int after = 0;
};

/// The unit tangent dp/ds at an inner location (before ≥ 1 and after ≥ 1), or zero where the
/// position comes to rest: next to a segment that does not translate, or where the path turns
/// back. The left estimate is the tangent of the circle through locations n−2, n−1, n; the right
/// one that through n, n+1, n+2; the left is weighted by the change of curvature on the right
/// (|κ(n, n+1, n+2) − κ(n+1, n+2, n+3)|) and the right by the change on the left, a change that
/// the window cannot tell counting as large. Where neither side changes, the straighter estimate
/// wins (a straight run stays straight); where only one estimate exists, it is used; with one
/// location on either side only, the circle through the three.
Eigen::Vector3d locationTangent(const TangentWindow& window) noexcept;

/// The tangent at the first or the last location: the neighbouring location's tangent mirrored
/// about the chord between them, so that the end segment is the circular arc (or line) through its
/// two locations that meets that tangent. `chord` points along the path (from the first location
/// to the second, or from the last but one to the last). (Tilting it by the trend of the curvature
/// over the next locations, as a curve of linearly changing curvature would, gained a few
/// micrometres on the sine seams but bent the end segments of the random paths of Robot.Motion,
/// whose curvature has no trend, past their joint acceleration limits.)
Eigen::Vector3d endTangent(const Eigen::Vector3d& chord, const Eigen::Vector3d& neighbour_tangent) noexcept;

/// The length of dp/dλ at both ends of a Hermite segment with the unit (or zero) tangents t0, t1
/// and the chord c: |c| / cos²(φ/4), with φ the sum of the tangents' angles to the chord. For an
/// arc of angle φ (both tangents φ/2 off the chord) this is 4R tan(φ/4), with which the cubic stays
/// within 1e-7 R of the circle for φ = 22.5°; for a line it is the chord and the cubic is the line.
double hermiteTangentLength(const Eigen::Vector3d& chord, const Eigen::Vector3d& t0,
                            const Eigen::Vector3d& t1) noexcept;

/// The rotation rates per unit path parameter of the segments ending and starting at location n, in
/// one frame, with their knot spacings, where the location has them.
struct RateWindow {
  Eigen::Vector3d w_in = Eigen::Vector3d::Zero();
  Eigen::Vector3d w_out = Eigen::Vector3d::Zero();
  double h_in = 0.0;
  double h_out = 0.0;
  bool has_in = false;
  bool has_out = false;
  /// Whether the segment turns at all (at least kStillTurnRad).
  bool turns_in = false;
  bool turns_out = false;
};

/// The rotation rate dr/ds at location n: zero when a segment beside it does not turn (a still
/// leg keeps its orientation to its end); at the first or last location the one segment's rate;
/// otherwise the three-point formula (h_out w_in + h_in w_out) / (h_in + h_out), the rate at the
/// middle key of the parabola through the three. (Weighting the two Akima-style, as the position
/// does, picks one side's rate where the other changes, and the squad of the other side must then
/// turn faster: on the random paths of Robot.Motion that raised the angular acceleration the
/// profile has to absorb, with no gain on lines or arcs, where both sides agree.)
Eigen::Vector3d locationRate(const RateWindow& window) noexcept;

}  // namespace rlw

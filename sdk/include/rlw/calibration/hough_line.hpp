// rlw/calibration/hough_line.hpp — the Hough transform for the line source of the combined
// calibration (thesis 4.4.2, eq. 4.72–4.73, figure 4.35).
//
// A line at angle φ (its direction (cos φ, sin φ) in pixel coordinates (u, v)) and distance r is
// u sin φ − v cos φ + r = 0 (4.72); the lines through a point (u0, v0) satisfy
// r(φ) = v0 cos φ − u0 sin φ — the printed 4.73 has the opposite sign of r, which only mirrors the
// accumulator. Every white pixel votes along its sinusoid over the angle range at the given
// resolution (the thesis: ±10° at 0.1°) and r bins of 1 pixel; the cell with most votes is the
// line. Its angle is then refined by a straight-line fit (total least squares) through the
// pixels within `band_px` of it, which the accumulator's resolution does not limit.
#pragma once

#include <optional>

#include "rlw/calibration/binary_image.hpp"

namespace rlw {

struct HoughLine {
  double angle_rad = 0.0;  ///< φ of eq. 4.72
  double r_px = 0.0;
  int votes = 0;
};

/// The strongest line with φ in [angle_min, angle_max] (radians, span below π); nullopt when the
/// image has no white pixel or the range or resolution is not positive.
std::optional<HoughLine> houghLine(const BinaryImage& points, double angle_min_rad, double angle_max_rad,
                                   double resolution_rad);

/// The line through the white pixels within `band_px` of `line`, by total least squares; `line`
/// unchanged when fewer than two pixels are that near.
HoughLine refineLine(const BinaryImage& points, const HoughLine& line, double band_px);

}  // namespace rlw

// rlw/conformance/cartesian_figures.hpp — the tool's linear and rotational speed and acceleration
// against the Motion Descriptors, segment by segment (thesis 6.4.1–6.4.3: eq. 6.9, 6.10, 6.14, 6.16
// and the bounds of eq. 6.18–6.21).
//
// From the desired joints: the tool pose T_F_T,k by the nominal DGM; speeds from consecutive
// setpoints, v = |p_k − p_k−1| / T_s and w = ∠(R_k−1, R_k) / T_s; accelerations as the rate of
// change of those speeds, (v_k+1 − v_k) / T_s, compared with the acceleration bound when positive
// and the deceleration bound when negative. Each value is compared with the descriptor of the
// segment it lies in — the descriptor of the location that ends the segment, segments delimited by
// the location passes; a value whose samples straddle a pass takes the larger bound of the
// segments it touches. The figures are the worst ratio of value to bound, against 1 plus a
// discretisation tolerance; the speeds themselves come along as series, for the report's plots.
#pragma once

#include <span>

#include "rlw/conformance/figure.hpp"
#include "rlw/conformance/location_passes.hpp"
#include "rlw/conformance/motion_record.hpp"
#include "rlw/conformance/series.hpp"

namespace rlw::conformance {

/// Speeds from setpoints are chords: never above the speed along the path; 1 % covers rounding
/// and a generator planning at its bounds.
inline constexpr double kSpeedTolerance = 0.01;
/// Rates of change of speed over one period average the acceleration over two; 5 % also covers
/// the term λ̇² d|dp/dλ|/dλ that eq. 6.10 and 6.16 neglect.
inline constexpr double kAccelerationTolerance = 0.05;

struct CartesianFigures {
  Figure linear_speed;          ///< "linear_speed_ratio"
  Figure angular_speed;         ///< "angular_speed_ratio"
  Figure linear_acceleration;   ///< "linear_acceleration_ratio"
  Figure angular_acceleration;  ///< "angular_acceleration_ratio"
  /// v and ω (deg/s) against the time since the start command, at the middle of each period
  /// (NaN across a lost sample), labelled with the motion: plots "linear tool speed" and
  /// "rotational tool speed".
  Series linear_speed_series;
  Series angular_speed_series;
};

/// `passes` from locationPasses(record).
CartesianFigures cartesianFigures(const MotionRecord& record, std::span<const LocationPass> passes);

}  // namespace rlw::conformance

// rlw/sync/delay_estimation.hpp — estimating the synchronisation delay ΔT from a motion measured by
// both the robot and the sensor (thesis 6.5.2).
//
// y^R(t_k^R): the sensor tool's displacement computed from the robot's joint measurements, at the
// robot's sample times; y^S(t_i^T): the same displacement as the sensor measured it, stamped with
// its trigger times. Both are resampled to a common grid t_j = j · 0.2 ms (5 kHz) by linear
// interpolation, their means over the compared window removed, and
//   MSE(ΔT) = (1/n) Σ_j (y^S(t_j) − y^R(t_j + ΔT))²          (eq. 6.28–6.29, see below)
// evaluated for ΔT on a 0.2 ms grid; a parabola fitted by least squares (QR) through the five
// values around the smallest gives ΔT to a fraction of the grid.
//
// How sure the estimate is. Near the minimum MSE(ΔT) ≈ MSE_min + S (ΔT − ΔT₀)², S the mean square
// of the robot series' rate of change (the parabola's curvature), and the minimum's own value is
// the noise left when the two series are aligned. With N sensor values in the compared window, the
// least-squares ΔT has the standard error
//   σ_ΔT = sqrt(1.5 · MSE_min / (N · S))
// (linear interpolation between independent noisy values leaves 2/3 of their variance in the
// resampled series, hence 1.5). The estimate is refused (kInconclusive), rather than returned,
// when there are fewer than DelaySearch::min_values sensor values; when the MSE rises over the
// search by less than min_depth_to_noise times its minimum (the signal is below the noise: no
// minimum stands out of it); when the parabola has no positive curvature; or when σ_ΔT exceeds
// max_standard_error_ns (by default the grid step: a ΔT less sure than the grid it is read from is
// noise). docs/sync.md, "How sure the estimate is".
//
// Erratum: eq. 6.28 prints e = y^S(t_j + ΔT) − y^R(t_j). With y^S stamped at the trigger time t^T,
// a measurement taken at t^T + ΔT matches y^R(t^T + ΔT), so the residual that is smallest at the
// true, positive ΔT is y^S(t_j) − y^R(t_j + ΔT); the printed form finds −ΔT. The test
// DelayEstimation.FindsAKnownDelay would fail with the printed sign.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "rlw/core/result.hpp"
#include "rlw/core/units.hpp"

namespace rlw {

struct TimedValue {
  Nanoseconds t_ns = 0;
  double value = 0.0;
};

struct DelaySearch {
  Nanoseconds min_ns = 0;
  Nanoseconds max_ns = 20'000'000;       ///< search up to 20 ms
  Nanoseconds step_ns = 200'000;         ///< the MSE grid (thesis: 0.2 ms)
  Nanoseconds resample_ns = 200'000;     ///< the common time grid (thesis: 5 kHz)
  /// The fewest sensor values in the compared window: with fewer, the noise estimate behind the
  /// standard error is itself off by more than a quarter (its relative error is sqrt(2 / N)).
  std::size_t min_values = 32;
  /// The smallest rise of the MSE over the search, in multiples of its minimum.
  double min_depth_to_noise = 1.0;
  /// The largest standard error of ΔT accepted.
  Nanoseconds max_standard_error_ns = 200'000;

  /// The bounds of the work: at most kMaxGridValues values of ΔT.
  static constexpr std::int64_t kMaxGridValues = 100'001;
  /// At most this many comparisons (values of ΔT times points of the common time grid; the 4 s
  /// experiment makes 2 million, 30 s of it 15 million): about a second of work.
  static constexpr std::int64_t kMaxComparisons = 100'000'000;

  /// kInvalidArgument unless min < max, the steps are positive, the grid has at most
  /// kMaxGridValues values, min_values >= 4, min_depth_to_noise >= 0 and max_standard_error_ns > 0.
  Status validate() const noexcept;
};

struct DelayEstimate {
  Nanoseconds delay_ns = 0;        ///< ΔT at the minimum of the fitted parabola
  Nanoseconds grid_delay_ns = 0;   ///< ΔT of the smallest MSE on the grid
  double mse_min = 0.0;            ///< the smallest MSE on the grid (value units squared): the noise
  double mse_depth = 0.0;          ///< the largest MSE of the search less the smallest
  double mse_curvature_per_ms2 = 0.0;  ///< S: the fitted parabola's x² coefficient, per ms²
  std::size_t values = 0;          ///< N: the sensor values in the compared window
  Nanoseconds standard_error_ns = 0;   ///< σ_ΔT = sqrt(1.5 · mse_min / (N · S))
  std::vector<std::pair<Nanoseconds, double>> mse;  ///< the MSE curve, (ΔT, MSE)

  /// mse_depth / mse_min (infinite for a noiseless minimum).
  double depthToNoise() const noexcept;
};

/// Estimates ΔT. Fails with kInvalidArgument for a bad search, fewer than 4 values in a series,
/// series that do not overlap by more than the search range, or a window too long for the common
/// grid; with kInconclusive when the estimate is not sure enough (too few sensor values, the
/// signal below the noise, no curvature, a standard error beyond the allowed: the message says
/// which and by how much); with kNotFound when the smallest MSE lies on the edge of the search
/// range.
Result<DelayEstimate> estimateDelay(std::span<const TimedValue> robot, std::span<const TimedValue> sensor,
                                    const DelaySearch& search = {});

/// Linear interpolation of a time series (sorted by time) at t; false outside its span.
bool interpolateSeries(std::span<const TimedValue> series, Nanoseconds t, double& value) noexcept;

}  // namespace rlw

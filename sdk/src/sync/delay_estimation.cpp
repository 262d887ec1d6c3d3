// delay_estimation.cpp — MSE over ΔT on resampled series and the parabola through its minimum
// (rlw/sync/delay_estimation.hpp; thesis 6.5.2).
#include "rlw/sync/delay_estimation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/QR>

namespace rlw {

Status DelaySearch::validate() const noexcept {
  if (step_ns <= 0 || resample_ns <= 0 || max_ns <= min_ns) {
    return Error::format(ErrorKind::kInvalidArgument,
                         "delay search [{}, {}] ns in steps of {} ns, resampled every {} ns: give min < max and "
                         "positive steps",
                         min_ns, max_ns, step_ns, resample_ns);
  }
  // max − min in ns cannot overflow for searches within ±1e18 ns; wider ones are refused first.
  constexpr Nanoseconds kLimit = 1'000'000'000'000'000'000;
  if (min_ns < -kLimit || max_ns > kLimit || step_ns > kLimit || resample_ns > kLimit || (max_ns - min_ns) / step_ns + 1 > kMaxGridValues) {
    return Error::format(ErrorKind::kInvalidArgument,
                         "delay search [{:.3f}, {:.3f}] ms in steps of {:.3f} ms has more than {} values of ΔT",
                         nsToMilliseconds(min_ns), nsToMilliseconds(max_ns), nsToMilliseconds(step_ns),
                         kMaxGridValues);
  }
  if (min_values < 4 || !(min_depth_to_noise >= 0.0) || max_standard_error_ns <= 0) {
    return Error::format(ErrorKind::kInvalidArgument,
                         "delay search: min_values {} (at least 4), min_depth_to_noise {} (at least 0) and "
                         "max_standard_error_ns {} (positive)",
                         min_values, min_depth_to_noise, max_standard_error_ns);
  }
  return {};
}

double DelayEstimate::depthToNoise() const noexcept {
  return mse_min > 0.0 ? mse_depth / mse_min : std::numeric_limits<double>::infinity();
}

bool interpolateSeries(std::span<const TimedValue> series, Nanoseconds t, double& value) noexcept {
  if (series.empty() || t < series.front().t_ns || t > series.back().t_ns) return false;
  const auto it = std::lower_bound(series.begin(), series.end(), t,
                                   [](const TimedValue& v, Nanoseconds x) { return v.t_ns < x; });
  if (it->t_ns == t || it == series.begin()) {
    value = it->value;
    return true;
  }
  const TimedValue& b = *it;
  const TimedValue& a = *(it - 1);
  const double w = static_cast<double>(t - a.t_ns) / static_cast<double>(b.t_ns - a.t_ns);
  value = (1.0 - w) * a.value + w * b.value;
  return true;
}

Result<DelayEstimate> estimateDelay(std::span<const TimedValue> robot, std::span<const TimedValue> sensor,
                                    const DelaySearch& search) {
  if (const Status valid = search.validate(); !valid) return valid.error();
  if (robot.size() < 4 || sensor.size() < 4) {
    return Error::format(ErrorKind::kInvalidArgument,
                         "delay estimation needs at least 4 values in each series; got {} robot and {} sensor",
                         robot.size(), sensor.size());
  }
  // The common grid: sensor times t_j for which y^R(t_j + ΔT) exists for every ΔT searched.
  const Nanoseconds start = std::max(sensor.front().t_ns, robot.front().t_ns - search.min_ns);
  const Nanoseconds end = std::min(sensor.back().t_ns, robot.back().t_ns - search.max_ns);
  if (end - start < 4 * search.resample_ns) {
    return Error(ErrorKind::kInvalidArgument,
                 "the robot and sensor series do not overlap by more than the delay search range");
  }
  const std::int64_t grid_values = (search.max_ns - search.min_ns) / search.step_ns + 1;
  const std::int64_t time_points = (end - start) / search.resample_ns + 1;
  if (time_points > DelaySearch::kMaxComparisons / grid_values) {
    return Error::format(ErrorKind::kInvalidArgument,
                         "the series overlap by {:.1f} s: {} points every {:.3f} ms times {} values of ΔT is more "
                         "than the {} comparisons allowed",
                         nsToSeconds(end - start), time_points, nsToMilliseconds(search.resample_ns), grid_values,
                         DelaySearch::kMaxComparisons);
  }
  DelayEstimate out;
  for (const TimedValue& v : sensor) out.values += (v.t_ns >= start && v.t_ns <= end) ? 1U : 0U;
  if (out.values < search.min_values) {
    return Error::format(ErrorKind::kInconclusive,
                         "too few results to estimate ΔT: {} sensor values in the compared {:.2f} s; at least {} "
                         "are needed",
                         out.values, nsToSeconds(end - start), search.min_values);
  }
  std::vector<double> ys;
  std::vector<Nanoseconds> ts;
  for (Nanoseconds t = start; t <= end; t += search.resample_ns) {
    double v = 0;
    if (interpolateSeries(sensor, t, v)) {
      ts.push_back(t);
      ys.push_back(v);
    }
  }
  double mean_s = 0;
  for (const double v : ys) mean_s += v;
  mean_s /= static_cast<double>(ys.size());

  std::vector<double> yr(ys.size());
  for (Nanoseconds delay = search.min_ns; delay <= search.max_ns; delay += search.step_ns) {
    double mean_r = 0;
    // The times t_j + ΔT rise with j: a cursor into the robot series replaces a bisection per
    // point (the same interpolation as interpolateSeries, in a fifth of the time).
    std::size_t k = 0;
    for (std::size_t j = 0; j < ts.size(); ++j) {
      const Nanoseconds t = ts[j] + delay;
      while (k + 1 < robot.size() && robot[k + 1].t_ns <= t) ++k;
      if (k + 1 < robot.size()) {
        const TimedValue& a = robot[k];
        const TimedValue& b = robot[k + 1];
        const double w = static_cast<double>(t - a.t_ns) / static_cast<double>(b.t_ns - a.t_ns);
        yr[j] = (1.0 - w) * a.value + w * b.value;
      } else {
        yr[j] = robot[k].value;  // t is the last sample's time (the window ends there at most)
      }
      mean_r += yr[j];
    }
    mean_r /= static_cast<double>(ts.size());
    double sum = 0;
    for (std::size_t j = 0; j < ts.size(); ++j) {
      const double e = (ys[j] - mean_s) - (yr[j] - mean_r);  // eq. 6.28, corrected
      sum += e * e;
    }
    out.mse.emplace_back(delay, sum / static_cast<double>(ts.size()));  // eq. 6.29
  }
  if (out.mse.size() < 5) {
    return Error::format(ErrorKind::kInvalidArgument,
                         "the delay search [{:.1f}, {:.1f}] ms in steps of {:.2f} ms has {} values; the parabola "
                         "needs at least 5",
                         nsToMilliseconds(search.min_ns), nsToMilliseconds(search.max_ns),
                         nsToMilliseconds(search.step_ns), out.mse.size());
  }
  const auto [lowest, highest] = std::minmax_element(out.mse.begin(), out.mse.end(),
                                                     [](const auto& a, const auto& b) { return a.second < b.second; });
  const std::ptrdiff_t m = lowest - out.mse.begin();
  out.grid_delay_ns = lowest->first;
  out.mse_min = lowest->second;
  out.mse_depth = highest->second - lowest->second;
  // Does a minimum stand out of the noise at all? (Before the edge test: a search over noise
  // alone has its smallest value anywhere, often on an edge, and "widen the range" would mislead.)
  if (!(out.mse_depth > search.min_depth_to_noise * out.mse_min)) {
    return Error::format(ErrorKind::kInconclusive,
                         "the signal is below the noise, or the series do not belong together: the MSE rises by "
                         "only {:.3g} over the search against {:.3g} at its minimum (it must rise by {:g} times that)",
                         out.mse_depth, out.mse_min, search.min_depth_to_noise);
  }
  if (m < 2 || m + 2 >= static_cast<std::ptrdiff_t>(out.mse.size())) {
    return Error::format(ErrorKind::kNotFound,
                         "the smallest MSE lies at the edge of the search, ΔT = {:.2f} ms; widen the range [{:.1f}, "
                         "{:.1f}] ms",
                         nsToMilliseconds(lowest->first), nsToMilliseconds(search.min_ns),
                         nsToMilliseconds(search.max_ns));
  }
  // Least-squares parabola MSE ≈ c0 + c1 x + c2 x² through the five values around the minimum,
  // x in grid steps from it.
  Eigen::Matrix<double, 5, 3> a;
  Eigen::Matrix<double, 5, 1> b;
  for (int i = -2; i <= 2; ++i) {
    a.row(i + 2) << 1.0, i, i * i;
    b[i + 2] = out.mse[static_cast<std::size_t>(m + i)].second;
  }
  const Eigen::Vector3d c = a.householderQr().solve(b);
  const double step_ms = nsToMilliseconds(search.step_ns);
  out.mse_curvature_per_ms2 = c[2] / (step_ms * step_ms);
  if (!(out.mse_curvature_per_ms2 > 0.0)) {
    return Error::format(ErrorKind::kInconclusive,
                         "the MSE has no minimum at ΔT = {:.2f} ms: its curvature there is {:.3g} per ms², not positive",
                         nsToMilliseconds(lowest->first), out.mse_curvature_per_ms2);
  }
  const double standard_error_ms =
      std::sqrt(1.5 * out.mse_min / (static_cast<double>(out.values) * out.mse_curvature_per_ms2));
  out.standard_error_ns = millisecondsToNs(std::min(standard_error_ms, 1e9));
  if (out.standard_error_ns > search.max_standard_error_ns) {
    return Error::format(ErrorKind::kInconclusive,
                         "ΔT is not determined: its standard error would be {:.3f} ms (noise {:.3g} RMS, MSE curvature "
                         "{:.3g} per ms², {} values), more than the {:.3f} ms allowed",
                         standard_error_ms, std::sqrt(out.mse_min), out.mse_curvature_per_ms2, out.values,
                         nsToMilliseconds(search.max_standard_error_ns));
  }
  const double x = std::clamp(-c[1] / (2.0 * c[2]), -2.0, 2.0);
  out.delay_ns = lowest->first + static_cast<Nanoseconds>(std::llround(x * static_cast<double>(search.step_ns)));
  return out;
}

}  // namespace rlw

// delay_estimation.cpp — MSE over ΔT on resampled series and the parabola through its minimum
// (rlw/sync/delay_estimation.hpp; thesis 6.5.2).
#include "rlw/sync/delay_estimation.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/QR>

namespace rlw {

Status DelaySearch::validate() const noexcept {
  if (step_ns <= 0 || resample_ns <= 0 || max_ns <= min_ns) {
    return Error::format(ErrorKind::kInvalidArgument,
                         "delay search [{}, {}] ns in steps of {} ns, resampled every {} ns: give min < max and "
                         "positive steps",
                         min_ns, max_ns, step_ns, resample_ns);
  }
  return {};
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

  DelayEstimate out;
  std::vector<double> yr(ys.size());
  for (Nanoseconds delay = search.min_ns; delay <= search.max_ns; delay += search.step_ns) {
    double mean_r = 0;
    for (std::size_t j = 0; j < ts.size(); ++j) {
      interpolateSeries(robot, ts[j] + delay, yr[j]);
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
  const auto best = std::min_element(out.mse.begin(), out.mse.end(),
                                     [](const auto& a, const auto& b) { return a.second < b.second; });
  const std::ptrdiff_t m = best - out.mse.begin();
  out.grid_delay_ns = best->first;
  out.mse_min = best->second;
  if (m < 2 || m + 2 >= static_cast<std::ptrdiff_t>(out.mse.size())) {
    return Error::format(ErrorKind::kNotFound,
                         "the smallest MSE lies at the edge of the search, ΔT = {:.2f} ms; widen the range [{:.1f}, "
                         "{:.1f}] ms",
                         nsToMilliseconds(best->first), nsToMilliseconds(search.min_ns), nsToMilliseconds(search.max_ns));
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
  const double x = c[2] > 0.0 ? std::clamp(-c[1] / (2.0 * c[2]), -2.0, 2.0) : 0.0;
  out.delay_ns = best->first + static_cast<Nanoseconds>(std::llround(x * static_cast<double>(search.step_ns)));
  return out;
}

}  // namespace rlw

// cartesian_figures.cpp — tool speeds and accelerations against the descriptors
// (rlw/conformance/cartesian_figures.hpp).
#include "rlw/conformance/cartesian_figures.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <utility>

#include <fmt/format.h>

#include "rlw/core/units.hpp"
#include "rlw/experiments/motion_figures.hpp"

namespace rlw::conformance {
namespace {

// The worst ratio of a value to its bound.
struct WorstRatio {
  Figure figure;

  WorstRatio(std::string name, double tolerance, const std::string& motion)
      : figure{std::move(name), 0.0, 1.0 + tolerance, motion} {}

  void add(double value, double bound, const std::string_view what, const std::string_view unit,
           std::size_t segment, double t_s, const std::string& motion) {
    const double ratio = std::abs(value) / bound;
    if (!(ratio <= figure.value)) {
      figure.value = std::isnan(ratio) ? std::numeric_limits<double>::infinity() : ratio;
      figure.where = fmt::format("{}, segment {}, t = {:.3f} s: {} {:.4g} {} against {:.4g}", motion,
                                 segment + 1, t_s, what, std::abs(value), unit, bound);
    }
  }
};

// Which segments the controller times [t0, t1] touch: segment s ends at location s, whose pass is at
// passes[s].t_ns; after the last pass the tool is at rest, counted in the last segment.
struct Segments {
  std::size_t first;
  std::size_t last;
};

Segments segmentsBetween(std::span<const LocationPass> passes, double t0_ns, double t1_ns) {
  const auto segmentAt = [&](double t) {
    std::size_t s = 0;
    while (s + 1 < passes.size() && passes[s].t_ns <= t) ++s;
    return s;
  };
  return {segmentAt(t0_ns), segmentAt(t1_ns)};
}

// The largest bound of the segments touched.
template <typename Bound>
double largestBound(const MotionRecord& record, Segments segments, Bound bound) {
  double b = 0.0;
  for (std::size_t s = segments.first; s <= segments.last; ++s)
    b = std::max(b, bound(record.points[s].motion));
  return b;
}

}  // namespace

CartesianFigures cartesianFigures(const MotionRecord& record, std::span<const LocationPass> passes) {
  WorstRatio linear_speed("linear_speed_ratio", kSpeedTolerance, record.motion);
  WorstRatio angular_speed("angular_speed_ratio", kSpeedTolerance, record.motion);
  WorstRatio linear_acceleration("linear_acceleration_ratio", kAccelerationTolerance, record.motion);
  WorstRatio angular_acceleration("angular_acceleration_ratio", kAccelerationTolerance, record.motion);
  const std::size_t n = record.samples.size();
  if (passes.empty() || passes.size() != record.points.size() || n < 2) {
    for (WorstRatio* r : {&linear_speed, &angular_speed, &linear_acceleration, &angular_acceleration}) {
      r->figure.value = std::numeric_limits<double>::infinity();
      r->figure.where = fmt::format("{}: no motion recorded", record.motion);
    }
    return {linear_speed.figure, angular_speed.figure, linear_acceleration.figure,
            angular_acceleration.figure, {}, {}};
  }
  const std::vector<SpeedsOverCycle> speeds =
      desiredToolSpeeds(record.spec.geometry, record.tool, record.frame, record.samples, record.cycle_ns);
  const double ts = nsToSeconds(record.cycle_ns);
  const auto time = [&](std::size_t k) { return static_cast<double>(record.samples[k].t_ns); };
  const auto seconds = [&](double t_ns) { return (t_ns - static_cast<double>(record.t_start_ns)) * 1e-9; };

  // Speeds over the periods k−1 → k (valid where the samples are consecutive).
  std::vector<double> v(n, std::nan(""));
  std::vector<double> w(n, std::nan(""));
  for (std::size_t k = 1; k < n; ++k) {
    if (std::isnan(speeds[k].linear_mm_s)) continue;  // not the cycle after k − 1
    v[k] = speeds[k].linear_mm_s;
    w[k] = speeds[k].angular_rad_s;
    const Segments seg = segmentsBetween(passes, time(k - 1), time(k));
    const double t_s = seconds(0.5 * (time(k - 1) + time(k)));
    linear_speed.add(
        v[k], largestBound(record, seg, [](const MotionDescriptor& m) { return m.linear_velocity_mm_s; }),
        "linear speed", "mm/s", seg.last, t_s, record.motion);
    angular_speed.add(
        w[k], largestBound(record, seg, [](const MotionDescriptor& m) { return m.angular_velocity_rad_s; }),
        "angular speed", "rad/s", seg.last, t_s, record.motion);
  }
  Series v_series{"linear tool speed", record.motion, "time since the start (s)", "linear speed (mm/s)", {}, {}, false};
  Series w_series{"rotational tool speed", record.motion, "time since the start (s)", "rotational speed (deg/s)",
                  {}, {}, false};
  for (std::size_t k = 1; k < n; ++k) {
    const double t_s = seconds(0.5 * (time(k - 1) + time(k)));
    v_series.x.push_back(t_s);
    v_series.y.push_back(v[k]);
    w_series.x.push_back(t_s);
    w_series.y.push_back(radToDeg(w[k]));
  }
  // Rates of change of speed over the samples k−1 … k+1.
  for (std::size_t k = 1; k + 1 < n; ++k) {
    if (std::isnan(v[k]) || std::isnan(v[k + 1])) continue;
    const Segments seg = segmentsBetween(passes, time(k - 1), time(k + 1));
    const double t_s = seconds(time(k));
    const double a = (v[k + 1] - v[k]) / ts;
    const double alpha = (w[k + 1] - w[k]) / ts;
    if (a >= 0.0) {
      linear_acceleration.add(
          a, largestBound(record, seg, [](const MotionDescriptor& m) { return m.linear_acceleration_mm_s2; }),
          "linear acceleration", "mm/s^2", seg.last, t_s, record.motion);
    } else {
      linear_acceleration.add(
          a, largestBound(record, seg, [](const MotionDescriptor& m) { return m.linear_deceleration_mm_s2; }),
          "linear deceleration", "mm/s^2", seg.last, t_s, record.motion);
    }
    if (alpha >= 0.0) {
      angular_acceleration.add(
          alpha,
          largestBound(record, seg, [](const MotionDescriptor& m) { return m.angular_acceleration_rad_s2; }),
          "angular acceleration", "rad/s^2", seg.last, t_s, record.motion);
    } else {
      angular_acceleration.add(
          alpha,
          largestBound(record, seg, [](const MotionDescriptor& m) { return m.angular_deceleration_rad_s2; }),
          "angular deceleration", "rad/s^2", seg.last, t_s, record.motion);
    }
  }
  return {linear_speed.figure,        angular_speed.figure,  linear_acceleration.figure,
          angular_acceleration.figure, std::move(v_series), std::move(w_series)};
}

}  // namespace rlw::conformance

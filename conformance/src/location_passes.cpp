// location_passes.cpp — closest approaches of the desired path to the locations
// (rlw/conformance/location_passes.hpp).
#include "rlw/conformance/location_passes.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "rlw/geometry/cubic_segment.hpp"

namespace rlw::conformance {
namespace {

struct Closest {
  double distance_mm = std::numeric_limits<double>::infinity();
  double lambda = 0.0;
};

// The point of the segment nearest to `target`, by golden-section search on λ ∈ [0, 1]. Over the
// few tenths of a millimetre a period spans, the distance to a location has one minimum.
Closest closestOnSegment(const CubicSegment& segment, const Eigen::Vector3d& target) {
  const double ratio = (std::sqrt(5.0) - 1.0) / 2.0;
  double lo = 0.0;
  double hi = 1.0;
  const auto distance = [&](double lambda) { return (segment.value(lambda) - target).norm(); };
  double x1 = hi - ratio * (hi - lo);
  double x2 = lo + ratio * (hi - lo);
  double f1 = distance(x1);
  double f2 = distance(x2);
  for (int i = 0; i < 80; ++i) {
    if (f1 < f2) {
      hi = x2;
      x2 = x1;
      f2 = f1;
      x1 = hi - ratio * (hi - lo);
      f1 = distance(x1);
    } else {
      lo = x1;
      x1 = x2;
      f1 = f2;
      x2 = lo + ratio * (hi - lo);
      f2 = distance(x2);
    }
  }
  Closest best{distance(0.5 * (lo + hi)), 0.5 * (lo + hi)};
  // The ends are candidates too (the search only narrows to an interior point).
  for (const double end : {0.0, 1.0}) {
    if (distance(end) < best.distance_mm) best = {distance(end), end};
  }
  return best;
}

}  // namespace

std::vector<LocationPass> locationPasses(const MotionRecord& record) {
  const std::vector<Pose> poses = record.desiredToolPoses();
  std::vector<LocationPass> passes;
  if (poses.empty()) return passes;
  const std::size_t n = poses.size();
  const auto at = [&](std::ptrdiff_t k) -> const Eigen::Vector3d& {
    return poses[static_cast<std::size_t>(
                     std::clamp<std::ptrdiff_t>(k, 0, static_cast<std::ptrdiff_t>(n) - 1))]
        .position();
  };
  std::size_t from = 0;
  for (std::size_t i = 0; i < record.points.size(); ++i) {
    const Eigen::Vector3d& target = record.points[i].T_F_T.position();
    std::size_t nearest = from;
    for (std::size_t k = from; k < n; ++k) {
      if ((poses[k].position() - target).norm() < (poses[nearest].position() - target).norm()) nearest = k;
    }
    // The periods on either side of the nearest sample.
    LocationPass pass{i, (poses[nearest].position() - target).norm(),
                      static_cast<double>(record.samples[nearest].t_ns)};
    const auto k0 = static_cast<std::ptrdiff_t>(nearest);
    for (std::ptrdiff_t k = std::max<std::ptrdiff_t>(k0 - 1, 0);
         k <= k0 && k + 1 < static_cast<std::ptrdiff_t>(n); ++k) {
      const CubicSegment segment = CubicSegment::catmullRom(at(k - 1), at(k), at(k + 1), at(k + 2));
      const Closest c = closestOnSegment(segment, target);
      if (c.distance_mm < pass.distance_mm) {
        const auto ks = static_cast<std::size_t>(k);
        const double t0 = static_cast<double>(record.samples[ks].t_ns);
        pass.distance_mm = c.distance_mm;
        pass.t_ns = t0 + c.lambda * (static_cast<double>(record.samples[ks + 1].t_ns) - t0);
      }
    }
    passes.push_back(pass);
    from = nearest;
  }
  return passes;
}

Figure locationMiss(const MotionRecord& record, std::span<const LocationPass> passes) {
  Figure f{"max_location_miss_um", 0.0, 1.0, record.motion};
  for (const LocationPass& p : passes) {
    const double miss_um = p.distance_mm * 1e3;
    if (!(miss_um <= f.value)) {
      f.value = miss_um;
      f.where = fmt::format("{}, location {} of {}, closest at t = {:.3f} s", record.motion, p.location + 1,
                            record.points.size(), (p.t_ns - static_cast<double>(record.t_start_ns)) * 1e-9);
    }
  }
  if (passes.size() < record.points.size()) {
    f.value = std::numeric_limits<double>::infinity();
    f.where = fmt::format("{}: no samples", record.motion);
  }
  return f;
}

}  // namespace rlw::conformance

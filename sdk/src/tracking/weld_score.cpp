// weld_score.cpp — the lateral and focal error of the actual focal points against the true seam
// (rlw/tracking/weld_score.hpp).
#include "rlw/tracking/weld_score.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "rlw/seam/closest_point.hpp"

namespace rlw {

ErrorStatistics errorStatistics(std::span<const double> values) {
  ErrorStatistics out;
  out.samples = values.size();
  if (values.empty()) return out;
  std::vector<double> magnitudes(values.size());
  double sum2 = 0.0;
  for (std::size_t i = 0; i < values.size(); ++i) {
    magnitudes[i] = std::abs(values[i]);
    sum2 += values[i] * values[i];
  }
  std::sort(magnitudes.begin(), magnitudes.end());
  out.max_mm = magnitudes.back();
  out.rms_mm = std::sqrt(sum2 / static_cast<double>(values.size()));
  // Nearest rank: the smallest value with at least 95 % of the samples at or below it.
  const auto rank = static_cast<std::size_t>(std::ceil(0.95 * static_cast<double>(values.size())));
  out.p95_mm = magnitudes[std::max<std::size_t>(rank, 1) - 1];
  return out;
}

Result<WeldScore> scoreWeld(std::span<const FocalSample> focal_points, const SeamModel& true_seam) {
  if (focal_points.empty()) return Error(ErrorKind::kInvalidArgument, "no focal points to score: the laser never fired");
  WeldScore out;
  out.samples = focal_points.size();
  out.seam_length_mm = true_seam.length();
  out.along.reserve(focal_points.size());
  std::vector<double> lateral;
  std::vector<double> focal;
  lateral.reserve(focal_points.size());
  focal.reserve(focal_points.size());
  // Start the search at the seam point nearest to the first sample, wherever the weld begins.
  ClosestPointHint hint = nearestBasePointHint(true_seam, focal_points.front().focal_point_mm);
  double s_min = std::numeric_limits<double>::infinity();
  double s_max = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < focal_points.size(); ++i) {
    const Eigen::Vector3d& p = focal_points[i].focal_point_mm;
    if (!p.allFinite()) return Error::format(ErrorKind::kInvalidArgument, "focal point {} is not finite", i);
    const SeamProjection foot = closestPoint(true_seam, p, hint);
    const Pose T_F_G = true_seam.frame(foot.location);
    const Eigen::Vector3d offset_G = T_F_G.orientation().conjugate() * (p - foot.point_mm);
    WeldScoreSample sample;
    sample.t_ns = focal_points[i].t_ns;
    sample.seam_at_mm = true_seam.arcLength(foot.location);
    sample.seam_point_mm = foot.point_mm;
    sample.focal_point_mm = p;
    sample.lateral_mm = offset_G.y();
    sample.focal_mm = offset_G.z();
    // Beyond an end: the offset has a part along the seam there (more than a micrometre).
    sample.on_seam = !((foot.before_start || foot.beyond_end) && std::abs(offset_G.x()) > 1e-3);
    if (sample.on_seam) {
      lateral.push_back(sample.lateral_mm);
      focal.push_back(sample.focal_mm);
      s_min = std::min(s_min, sample.seam_at_mm);
      s_max = std::max(s_max, sample.seam_at_mm);
    } else {
      ++out.beyond_ends;
    }
    out.along.push_back(sample);
  }
  out.lateral = errorStatistics(lateral);
  out.focal = errorStatistics(focal);
  out.length_welded_mm = lateral.empty() ? 0.0 : s_max - s_min;
  return out;
}

}  // namespace rlw

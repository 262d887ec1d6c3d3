// rlw/tracking/weld_score.hpp — scoring a weld by where the laser really fired: the actual focal
// point while firing against the true seam (the emulated cell's truth: the score comes from the
// truth, never from what the tracker believes; thesis 5.6, 6.6.6).
//
// Each focal point is projected on the true seam (closest_point.hpp); in the seam frame G there,
// its offset is split into the lateral error (along y_G, across the seam in the sheet) and the
// focal error (along z_G, the outward normal: positive above the sheet). The length welded is the
// stretch of the true seam the projections cover. Points whose projection is an end of the seam
// with an offset along it (the laser beyond the seam's ends) are counted, not scored. Not for the
// real-time path: it allocates the per-sample record.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "rlw/core/result.hpp"
#include "rlw/core/units.hpp"
#include "rlw/seam/seam_model.hpp"

namespace rlw {

/// One place the laser's focal point really was while it fired.
struct FocalSample {
  Nanoseconds t_ns = 0;
  Eigen::Vector3d focal_point_mm = Eigen::Vector3d::Zero();  ///< in the true seam's frame
};

/// Max, RMS and 95th percentile (nearest rank) of the magnitudes of an error along the weld.
struct ErrorStatistics {
  double max_mm = 0.0;
  double rms_mm = 0.0;
  double p95_mm = 0.0;
  std::size_t samples = 0;
};
/// The statistics of |values|; zeros for none.
ErrorStatistics errorStatistics(std::span<const double> values);

struct WeldScoreSample {
  Nanoseconds t_ns = 0;
  double seam_at_mm = 0.0;                                   ///< arc length of the foot point on the true seam
  Eigen::Vector3d seam_point_mm = Eigen::Vector3d::Zero();   ///< the foot point
  Eigen::Vector3d focal_point_mm = Eigen::Vector3d::Zero();
  double lateral_mm = 0.0;  ///< along y_G
  double focal_mm = 0.0;    ///< along z_G
  bool on_seam = true;      ///< false beyond the seam's ends (not scored)
};

struct WeldScore {
  ErrorStatistics lateral;
  ErrorStatistics focal;
  double length_welded_mm = 0.0;  ///< the stretch of the true seam covered
  double seam_length_mm = 0.0;
  std::size_t samples = 0;        ///< focal points given
  std::size_t beyond_ends = 0;    ///< of which beyond the seam's ends
  std::vector<WeldScoreSample> along;  ///< every sample, in the order given
};

/// The score of the focal points against the true seam. kInvalidArgument when there are none or
/// one is not finite.
Result<WeldScore> scoreWeld(std::span<const FocalSample> focal_points, const SeamModel& true_seam);

}  // namespace rlw

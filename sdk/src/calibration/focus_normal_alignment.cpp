// focus_normal_alignment.cpp — the alignment over the mirror (focus_normal_alignment.hpp).
#include "focus_normal_alignment.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include <fmt/format.h>

#include "rlw/calibration/focus_normal_fit.hpp"
#include "rlw/calibration/spot_detection.hpp"
#include "rlw/core/units.hpp"

namespace rlw::calibration_detail {
namespace {

constexpr CalibrationStep kStep = CalibrationStep::kFocusNormal;

// The heights of a scan: centre ± half range at the step, both ends included.
std::vector<double> scanHeights(double half_range_mm, double step_mm) {
  std::vector<double> out;
  const auto n = static_cast<int>(std::floor(half_range_mm / step_mm + 1e-9));
  for (int k = -n; k <= n; ++k) out.push_back(k * step_mm);
  return out;
}

// The smallest spot of the coarse scan (the thesis takes it as it is), moved to the vertex of the
// parabola through it and its neighbours when they are on both sides: the scan's step no longer
// limits the first correction.
double refinedSmallest(const std::vector<double>& dz, const std::vector<double>& areas, std::size_t i) {
  if (i == 0 || i + 1 >= dz.size()) return dz[i];
  const double h1 = dz[i] - dz[i - 1];
  const double h2 = dz[i + 1] - dz[i];
  const double s1 = (areas[i] - areas[i - 1]) / h1;
  const double s2 = (areas[i + 1] - areas[i]) / h2;
  const double curvature = (s2 - s1) / (0.5 * (h1 + h2));
  if (!(curvature > 0.0)) return dz[i];
  // The vertex of the parabola through the three points.
  const double vertex = 0.5 * (dz[i - 1] + dz[i]) - s1 / curvature;
  return std::clamp(vertex, dz[i - 1], dz[i + 1]);
}

// The minimal rotation taking z onto the unit vector m.
Pose tiltOnto(const Eigen::Vector3d& m) {
  const Eigen::Vector3d axis = Eigen::Vector3d::UnitZ().cross(m);
  const double s = axis.norm();
  if (s < 1e-15) return Pose();
  return Pose::rotation(axis / s, std::atan2(s, m.z()));
}

}  // namespace

StepStatus alignOverMirror(Session& session, const Tool& pilot, const CoaxialCameraModel& camera,
                           const FocusNormalScan& scan, const Pose& T_B_P_start, const std::string& label,
                           MirrorAlignment& out) {
  if (session.cell().laser == nullptr) {
    return Session::failure(kStep, CalibrationFailure::kInvalidConfig,
                            Error(ErrorKind::kInvalidArgument, "the calibration cell has no laser (for the pilot)"));
  }
  if (const Status pilot_on = session.cell().laser->setPilot(true); !pilot_on) {
    return deviceFailure(kStep, "ILaser::setPilot", pilot_on.error());
  }
  Pose centre = T_B_P_start;
  if (StepStatus moved = session.moveTo(kStep, pilot, centre)) return moved;
  bool converged = false;
  for (int iteration = 1; iteration <= scan.max_iterations && !converged; ++iteration) {
    const bool coarse = iteration == 1;
    const std::vector<double> heights = coarse ? scanHeights(scan.coarse_half_range_mm, scan.coarse_step_mm)
                                               : scanHeights(scan.fine_half_range_mm, scan.fine_step_mm);
    std::vector<double> dz;
    std::vector<double> areas;
    std::vector<Eigen::Vector2d> positions;
    for (std::size_t j = 0; j < heights.size(); ++j) {
      if (StepStatus moved = session.moveTo(kStep, pilot, centre * Pose::translation(0.0, 0.0, heights[j]))) {
        return moved;
      }
      Image image;
      if (StepStatus captured = session.capture(kStep, fmt::format("{}-{}-{}", label, iteration, j), image)) {
        return captured;
      }
      // Over the mirror the reflection is the one spot: the largest.
      const std::vector<Spot> spots = findSpots(image, scan.spot_threshold);
      if (spots.empty()) continue;  // out of the camera's reach at this height: leave it out of the fits
      dz.push_back(heights[j]);
      areas.push_back(static_cast<double>(spots.front().area_px));
      positions.push_back(camera.pointInPilot(spots.front().centre_px));
    }
    if (dz.size() < 5) {
      return Session::failure(
          kStep, CalibrationFailure::kSpotNotFound,
          Error::format(ErrorKind::kNotFound,
                        "the pilot's reflection showed in {} of {} images of scan {} (gray level {} or more); "
                        "is the head over the mirror and the pilot on?",
                        dz.size(), heights.size(), iteration, scan.spot_threshold));
    }
    double dz_min = 0.0;
    if (coarse) {
      const Result<std::size_t> smallest = smallestSpot(areas);
      if (!smallest.ok()) return Session::failure(kStep, CalibrationFailure::kDegenerate, smallest.error());
      dz_min = refinedSmallest(dz, areas, *smallest);
    } else {
      const Result<FocusFit> fit = cubicFocusFit(dz, areas);
      if (!fit.ok()) return Session::failure(kStep, CalibrationFailure::kDegenerate, fit.error());
      dz_min = fit->dz_min_mm;
    }
    const Result<DriftFit> drift = driftFit(dz, positions);
    if (!drift.ok()) return Session::failure(kStep, CalibrationFailure::kDegenerate, drift.error());
    const Eigen::Vector3d m = mirrorNormalFromDrift(drift->drift_mm_per_mm, scan.drift_per_tilt);
    const double tilt = std::atan2(m.head<2>().norm(), m.z());
    // Focus first (along the current axis), then turn about the focus onto the normal.
    centre = centre * Pose::translation(0.0, 0.0, dz_min) * tiltOnto(m);
    CalibrationIteration record;
    record.step = kStep;
    record.iteration = iteration;
    record.correction_mm = std::abs(dz_min);
    record.correction_rad = tilt;
    record.residual = drift->residual_rms_mm;
    record.residual_unit = "mm";
    session.report(record);
    converged = !coarse && std::abs(dz_min) < scan.focus_threshold_mm && tilt < scan.normal_threshold_rad;
  }
  if (!converged) {
    return Session::failure(kStep, CalibrationFailure::kNoConvergence,
                            Error::format(ErrorKind::kTimeout,
                                          "the focus and normal corrections were still above {} mm and {} deg "
                                          "after {} scans",
                                          scan.focus_threshold_mm, radToDeg(scan.normal_threshold_rad),
                                          scan.max_iterations));
  }
  if (StepStatus moved = session.moveTo(kStep, pilot, centre)) return moved;
  Image image;
  if (StepStatus captured = session.capture(kStep, label + "-aligned", image)) return captured;
  const std::vector<Spot> spots = findSpots(image, scan.spot_threshold);
  if (spots.empty()) {
    return Session::failure(kStep, CalibrationFailure::kSpotNotFound,
                            Error(ErrorKind::kNotFound, "the pilot's reflection did not show at the focus"));
  }
  out.T_B_P = centre;
  out.axis_px = spots.front().centre_px;
  if (StepStatus h = session.here(kStep, Tool{"flange", Pose()}, out.T_B_N)) return h;
  return std::nullopt;
}

}  // namespace rlw::calibration_detail

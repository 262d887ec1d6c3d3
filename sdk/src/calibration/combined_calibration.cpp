// combined_calibration.cpp — the combined laser and sensor calibration of thesis 4.4
// (rlw/calibration/combined_calibration.hpp).
#include "rlw/calibration/combined_calibration.hpp"

#include <cmath>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "calibration_session.hpp"
#include "edge_profile_measurement.hpp"
#include "focus_normal_alignment.hpp"
#include "rlw/calibration/binary_image.hpp"
#include "rlw/calibration/hough_line.hpp"
#include "rlw/geometry/quaternion.hpp"

namespace rlw {
namespace {

using calibration_detail::deviceFailure;
using calibration_detail::MirrorAlignment;
using calibration_detail::Session;
using calibration_detail::StepStatus;

constexpr CalibrationStep kMeasure = CalibrationStep::kCombinedMeasure;

// A displacement in R's plane as a displacement in the x-y plane of frame F.
Eigen::Vector3d inPlane(const Pose& T_B_F, const Pose& T_B_R, const Eigen::Vector2d& d_R) {
  const Eigen::Vector3d d_B = T_B_R.transformVector(Eigen::Vector3d(d_R.x(), d_R.y(), 0.0));
  Eigen::Vector3d d_F = T_B_F.inverse().transformVector(d_B);
  d_F.z() = 0.0;
  return d_F;
}

// What one image of the spot and the line gives (4.4.2).
struct SpotAndLine {
  Eigen::Vector2d spot_px = Eigen::Vector2d::Zero();
  double line_angle_in_pilot_rad = 0.0;
  int line_votes = 0;
};

// Threshold, erosion and centre of gravity for the spot; the rest dilated, skeletonised and
// Hough-transformed for the line (figures 4.32–4.35).
StepStatus spotAndLine(Session& session, const Image& image, const CombinedImageProcessing& ip,
                       const CoaxialCameraModel& camera, double expected_angle_in_pilot_rad,
                       const std::string& label, SpotAndLine& out) {
  const BinaryImage thresholded = threshold(image, ip.threshold);
  const BinaryImage eroded = erode(thresholded, ip.erosion_diameter_px);
  session.show(label + "-thresholded", toImage(thresholded));
  session.show(label + "-eroded", toImage(eroded));
  const std::optional<CentreOfGravity> spot = centreOfGravity(eroded);
  if (!spot) {
    return Session::failure(kMeasure, CalibrationFailure::kSpotNotFound,
                            Error::format(ErrorKind::kNotFound,
                                          "nothing of gray level {} or more survives the erosion with a {} px mask "
                                          "in image {}: no spot wider than the mask",
                                          ip.threshold, ip.erosion_diameter_px, label));
  }
  out.spot_px = spot->centre_px;
  // The spot out of the line's way: its radius is the eroded one plus half the mask.
  const double spot_radius = std::sqrt(static_cast<double>(spot->count) / kPi) + 0.5 * ip.erosion_diameter_px + 3.0;
  BinaryImage line_only = thresholded;
  for (int v = 0; v < line_only.height_px; ++v) {
    for (int u = 0; u < line_only.width_px; ++u) {
      if ((Eigen::Vector2d(static_cast<double>(u), static_cast<double>(v)) - out.spot_px).norm() <= spot_radius) {
        line_only.pixels[static_cast<std::size_t>(v) * static_cast<std::size_t>(line_only.width_px) +
                         static_cast<std::size_t>(u)] = 0;
      }
    }
  }
  const BinaryImage dilated = dilate3x3(line_only);
  session.show(label + "-dilated", toImage(dilated));
  const BinaryImage skeleton = skeletonise(dilated);
  session.show(label + "-skeleton", toImage(skeleton));
  // The expected direction of x_R in the image, and the Hough range about it.
  const Eigen::Vector2d dir_px = camera.pixelOf(Eigen::Vector2d(std::cos(expected_angle_in_pilot_rad),
                                                                std::sin(expected_angle_in_pilot_rad))) -
                                 camera.pixelOf(Eigen::Vector2d::Zero());
  const double expected = std::atan2(dir_px.y(), dir_px.x());
  const std::optional<HoughLine> hough =
      houghLine(skeleton, expected - ip.hough_half_range_rad, expected + ip.hough_half_range_rad, ip.hough_resolution_rad);
  if (!hough || hough->votes < 20) {
    return Session::failure(kMeasure, CalibrationFailure::kLineNotFound,
                            Error::format(ErrorKind::kNotFound,
                                          "no line within {:.1f} deg of the expected direction in image {} ({} "
                                          "pixels on the strongest)",
                                          radToDeg(ip.hough_half_range_rad), label, hough ? hough->votes : 0));
  }
  // The angle refined on the thresholded line itself (symmetric about its axis), not on the
  // skeleton, whose ends bend.
  const HoughLine line = refineLine(line_only, *hough, ip.refine_band_px);
  // The line runs from the spot along +x_R: its direction is the one pointing away from the spot.
  Eigen::Vector2d d(std::cos(line.angle_rad), std::sin(line.angle_rad));
  double along = 0.0;
  int n = 0;
  for (int v = 0; v < skeleton.height_px; ++v) {
    for (int u = 0; u < skeleton.width_px; ++u) {
      if (!skeleton.at(u, v)) continue;
      along += (Eigen::Vector2d(static_cast<double>(u), static_cast<double>(v)) - out.spot_px).dot(d);
      ++n;
    }
  }
  if (n > 0 && along < 0.0) d = -d;
  out.line_angle_in_pilot_rad = camera.angleInPilot(d);
  out.line_votes = line.votes;
  return std::nullopt;
}

}  // namespace

Status CombinedImageProcessing::validate() const noexcept {
  if (threshold < 1 || threshold > 255) {
    return Error::format(ErrorKind::kInvalidArgument, "image.threshold {} is out of range; allowed 1 to 255", threshold);
  }
  if (erosion_diameter_px < 1 || erosion_diameter_px > 101) {
    return Error::format(ErrorKind::kInvalidArgument,
                         "image.erosion_diameter_px {} is out of range; allowed 1 to 101", erosion_diameter_px);
  }
  if (!(hough_half_range_rad > 0.0 && hough_half_range_rad <= degToRad(45.0))) {
    return Error::format(ErrorKind::kInvalidArgument,
                         "image.hough_half_range_rad {} is out of range; allowed (0, 45 deg]", hough_half_range_rad);
  }
  if (!(hough_resolution_rad > 0.0 && hough_resolution_rad <= hough_half_range_rad)) {
    return Error::format(ErrorKind::kInvalidArgument,
                         "image.hough_resolution_rad {} is out of range; allowed (0, the half range]",
                         hough_resolution_rad);
  }
  if (!(refine_band_px >= 0.0 && refine_band_px <= 20.0)) {
    return Error::format(ErrorKind::kInvalidArgument, "image.refine_band_px {} is out of range; allowed [0, 20]",
                         refine_band_px);
  }
  return {};
}

Status CombinedCalibrationConfig::validate() const noexcept {
  if (Status s = motion.validate(); !s) return s;
  if (Status s = focus.validate(); !s) return s;
  if (Status s = image.validate(); !s) return s;
  if (head_offsets_mm.empty() || head_offsets_mm.size() > 100) {
    return Error::format(ErrorKind::kInvalidArgument, "head_offsets_mm: {} positions; allowed 1 to 100",
                         head_offsets_mm.size());
  }
  for (const Eigen::Vector2d& o : head_offsets_mm) {
    if (!(o.norm() <= 3.0)) {
      return Error(ErrorKind::kInvalidArgument,
                   "head_offsets_mm: every offset within 3 mm of the spot, or the spot leaves the image");
    }
  }
  if (profiles_per_position < 1 || profiles_per_position > 100) {
    return Error::format(ErrorKind::kInvalidArgument, "profiles_per_position {} is out of range; allowed 1 to 100",
                         profiles_per_position);
  }
  if (!(laser.camera.c_x_px_per_mm > 0.0 && laser.camera.c_y_px_per_mm > 0.0)) {
    return Error(ErrorKind::kInvalidArgument,
                 "laser.camera: c_x and c_y must be positive (from a laser tool calibration)");
  }
  if (!object.surface.hasLine()) {
    return Error(ErrorKind::kInvalidArgument, "object: the combined object needs its line source");
  }
  return {};
}

Result<std::unique_ptr<CombinedCalibration>> CombinedCalibration::create(const CombinedCalibrationConfig& config) {
  if (Status valid = config.validate(); !valid) return valid.error();
  return std::unique_ptr<CombinedCalibration>(new CombinedCalibration(config));
}

CalibrationResult CombinedCalibration::run(const CalibrationCell& cell, const CalibrationControl& control) {
  CalibrationResult result;
  result.procedure = CalibrationProcedure::kCombined;
  result.implementation = std::string(implementation());
  result.nominal = config_.T_L_S_nominal;
  result.estimate = config_.T_L_S_nominal;
  Session session(cell, control, config_.motion, result);
  const auto finish = [&](const StepStatus& status) {
    if (cell.laser != nullptr) (void)cell.laser->setPilot(false);
    result.error = status;
    result.converged = !status.has_value();
    return result;
  };
  if (StepStatus s = session.start(CalibrationStep::kSetup)) return finish(s);
  if (cell.sensor == nullptr || cell.camera == nullptr) {
    return finish(Session::failure(CalibrationStep::kSetup, CalibrationFailure::kInvalidConfig,
                                   Error(ErrorKind::kInvalidArgument,
                                         "the combined calibration needs the coaxial camera and the sensor")));
  }
  const Result<SensorInfo> info = cell.sensor->info();
  if (!info.ok()) return finish(deviceFailure(CalibrationStep::kSetup, "ISensor::info", info.error()));
  const double alpha = info->spec.diode_angle_rad;
  const double d = config_.laser.focal_offset_mm;
  const Tool pilot{"pilot", config_.laser.T_N_P()};
  CoaxialCameraModel camera = config_.laser.camera;

  // Alignment over the mirror (conditions 1 and 3 of 4.4.1).
  const Pose over_mirror = config_.T_B_R *
                           Pose::translation(config_.object.surface.mirror_centre_mm.x(),
                                             config_.object.surface.mirror_centre_mm.y(), 0.0) *
                           Pose::rotZ(config_.head_rz_rad);
  if (StepStatus s = session.approach(CalibrationStep::kFocusNormal, pilot, over_mirror)) return finish(s);
  MirrorAlignment aligned;
  if (StepStatus s = calibration_detail::alignOverMirror(session, pilot, camera, config_.focus, over_mirror,
                                                        "combined-focus", aligned)) {
    return finish(s);
  }
  camera.axis_u_px = aligned.axis_px.x();
  camera.axis_v_px = aligned.axis_px.y();
  (void)cell.laser->setPilot(false);
  const Pose surface = aligned.T_B_N * pilot.T_N_T;

  // Over the spot, centred on it.
  Eigen::Vector3d to_spot = inPlane(surface, config_.T_B_R, -config_.object.surface.mirror_centre_mm);
  // The line's expected angle in P: x_R seen from the head turned by head_rz about z_R.
  const double expected_angle = -config_.head_rz_rad;
  {
    if (StepStatus s = session.moveTo(kMeasure, pilot, surface * Pose::translation(to_spot))) return finish(s);
    Image image;
    if (StepStatus s = session.capture(kMeasure, "combined-centre", image)) return finish(s);
    SpotAndLine seen;
    if (StepStatus s = spotAndLine(session, image, config_.image, camera, expected_angle, "combined-centre", seen)) {
      return finish(s);
    }
    const Eigen::Vector2d q = camera.pointInPilot(seen.spot_px);
    to_spot += Eigen::Vector3d(q.x(), q.y(), 0.0);
  }
  const Pose T_R_E = config_.object.T_R_E;
  std::vector<Pose> found;
  for (std::size_t k = 0; k < config_.head_offsets_mm.size(); ++k) {
    const Eigen::Vector2d& o = config_.head_offsets_mm[k];
    if (StepStatus s = session.moveTo(kMeasure, pilot, surface * Pose::translation(to_spot + Eigen::Vector3d(o.x(), o.y(), 0.0)))) {
      return finish(s);
    }
    const std::string label = fmt::format("combined-{}", k);
    Image image;
    if (StepStatus s = session.capture(kMeasure, label, image)) return finish(s);
    SpotAndLine seen;
    if (StepStatus s = spotAndLine(session, image, config_.image, camera, expected_angle, label, seen)) return finish(s);
    // T_L_R (eq. 4.71): ^P R = (x, y, 0) on the surface at the pilot focus, ^L R = ^P R − (0, 0, d).
    const Eigen::Vector2d xy = camera.pointInPilot(seen.spot_px);
    const Pose T_L_R = Pose::translation(xy.x(), xy.y(), -d) * Pose::rotZ(seen.line_angle_in_pilot_rad);
    const Pose T_E_S_guess = (T_L_R * T_R_E).inverse() * config_.T_L_S_nominal;
    calibration_detail::EdgeMeasurement measured;
    if (StepStatus s = calibration_detail::measureEdgeObject(session, kMeasure, config_.profiles_per_position,
                                                             config_.object.sensor_object, alpha, T_E_S_guess,
                                                             config_.kink_margin_mm,
                                                             fmt::format("head position {}", k), measured)) {
      return finish(s);
    }
    found.push_back(T_L_R * T_R_E * measured.T_E_S);  // eq. 4.70
  }
  // The average over the head positions, and how far each lies from it.
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  std::vector<Eigen::Quaterniond> q;
  for (const Pose& p : found) {
    mean += p.position();
    q.push_back(p.orientation());
  }
  mean /= static_cast<double>(found.size());
  const Result<Eigen::Quaterniond> mean_q = averageQuaternions(q);
  if (!mean_q.ok()) return finish(Session::failure(kMeasure, CalibrationFailure::kDegenerate, mean_q.error()));
  const Pose average(mean, *mean_q);
  double spread_mm = 0.0;
  double spread_rad = 0.0;
  for (const Pose& p : found) {
    spread_mm = std::max(spread_mm, p.distanceTo(average));
    spread_rad = std::max(spread_rad, p.angleTo(average));
  }
  CalibrationIteration record;
  record.step = kMeasure;
  record.iteration = 1;
  record.correction_mm = config_.T_L_S_nominal.distanceTo(average);
  record.correction_rad = config_.T_L_S_nominal.angleTo(average);
  record.residual = spread_mm;
  record.residual_unit = "mm";
  session.report(record);
  result.estimate = average;
  result.residuals.push_back({"head_position_spread_mm", spread_mm, 0.05});
  result.residuals.push_back({"head_position_spread_deg", radToDeg(spread_rad), 0.3});
  return finish(std::nullopt);
}

}  // namespace rlw

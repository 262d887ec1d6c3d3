// laser_tool_calibration.cpp — the laser tool calibration of thesis 4.2
// (rlw/calibration/laser_tool_calibration.hpp): orientation, focus and normal, position, the
// pilot-to-YAG focal offset.
#include "rlw/calibration/laser_tool_calibration.hpp"

#include <cmath>
#include <iterator>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "calibration_session.hpp"
#include "focus_normal_alignment.hpp"
#include "rlw/calibration/least_squares.hpp"
#include "rlw/calibration/pilot_orientation.hpp"
#include "rlw/calibration/pilot_position.hpp"
#include "rlw/calibration/spot_detection.hpp"

namespace rlw {
namespace {

using calibration_detail::deviceFailure;
using calibration_detail::MirrorAlignment;
using calibration_detail::Session;
using calibration_detail::StepStatus;

// A displacement in R's plane as a displacement in the x-y plane of the (aligned) frame F.
Eigen::Vector3d inPlaneOf(const Pose& T_B_F, const Pose& T_B_R, const Eigen::Vector2d& d_R) {
  const Eigen::Vector3d d_B = T_B_R.transformVector(Eigen::Vector3d(d_R.x(), d_R.y(), 0.0));
  Eigen::Vector3d d_F = T_B_F.inverse().transformVector(d_B);
  d_F.z() = 0.0;
  return d_F;
}

// The procedure's state while it runs.
class LaserToolRun {
 public:
  LaserToolRun(const LaserToolCalibrationConfig& config, Session& session)
      : config_(config),
        session_(session),
        pilot_{"pilot", config.T_N_L_nominal * Pose::translation(0.0, 0.0, -config.focal_offset_nominal_mm)},
        focal_offset_mm_(config.focal_offset_nominal_mm),
        T_B_Pn_pinhole_(config.T_B_R * Pose::rotZ(config.head_rz_rad)) {}

  StepStatus run() {
    if (session_.cell().camera == nullptr) {
      return Session::failure(CalibrationStep::kSetup, CalibrationFailure::kInvalidConfig,
                              Error(ErrorKind::kInvalidArgument, "the laser tool calibration needs the coaxial camera"));
    }
    if (StepStatus s = session_.start(CalibrationStep::kSetup)) return s;
    if (StepStatus s = orientation()) return s;
    if (StepStatus s = focusAndNormal()) return s;
    if (StepStatus s = position()) return s;
    if (config_.measure_focal_offset) {
      if (StepStatus s = measureFocalOffset()) return s;
    }
    return std::nullopt;
  }

  Pose T_N_L() const { return pilot_.T_N_T * Pose::translation(0.0, 0.0, focal_offset_mm_); }
  const CoaxialCameraModel& camera() const { return camera_; }
  double focalOffset() const { return focal_offset_mm_; }

 private:
  // A spot in an image near `near_px`, or the failure naming what was looked for.
  StepStatus findSpot(CalibrationStep step, const Image& image, const Eigen::Vector2d& near_px, const std::string& what,
                      Spot& spot) const {
    const std::optional<Spot> found = spotNearest(image, config_.spot_threshold, near_px);
    if (!found) {
      return Session::failure(step, CalibrationFailure::kSpotNotFound,
                              Error::format(ErrorKind::kNotFound, "no spot of gray level {} or more in the image {}",
                                            config_.spot_threshold, what));
    }
    spot = *found;
    return std::nullopt;
  }

  // Step 1: pure translations of P^n over the pinhole (eq. 4.15–4.32).
  StepStatus orientation() {
    constexpr CalibrationStep kStep = CalibrationStep::kOrientation;
    if (StepStatus s = session_.approach(kStep, pilot_, T_B_Pn_pinhole_)) return s;
    const double b = config_.translation_z_mm;
    Eigen::Vector2d near_px(320.0, 240.0);
    for (int iteration = 1; iteration <= config_.orientation_max_iterations; ++iteration) {
      // The first iteration moves little (the pinhole may sit anywhere in the image); once the camera
      // is known roughly the pinhole is brought to the image's centre and the moves grow.
      const double a = iteration == 1 ? config_.translation_xy_mm : config_.translation_xy_centred_mm;
      const double c = a * std::sqrt(0.5);
      const std::vector<Eigen::Vector3d> moves = {
          {a, 0, 0}, {-a, 0, 0}, {0, a, 0}, {0, -a, 0}, {c, c, 0}, {-c, -c, 0}, {c, -c, 0}, {-c, c, 0},
          {0, 0, 0.5 * b}, {0, 0, -0.5 * b}, {0, 0, b}, {0, 0, -b}};
      std::vector<Eigen::Vector3d> translations;
      std::vector<Eigen::Vector2d> displacements;
      Pose T_B_P0;
      Eigen::Vector2d px0 = Eigen::Vector2d::Zero();
      for (int j = -1; j < static_cast<int>(moves.size()); ++j) {
        const Pose target = j < 0 ? T_B_Pn_pinhole_ : T_B_Pn_pinhole_ * Pose::translation(moves[static_cast<std::size_t>(j)]);
        if (StepStatus s = session_.moveTo(kStep, pilot_, target)) return s;
        Image image;
        if (StepStatus s = session_.capture(kStep, fmt::format("laser-orientation-{}-{}", iteration, j + 1), image)) {
          return s;
        }
        Spot spot;
        if (StepStatus s = findSpot(kStep, image, near_px, fmt::format("of the pinhole at translation {}", j + 1), spot)) {
          return s;
        }
        Pose T_B_P;
        if (StepStatus s = session_.here(kStep, pilot_, T_B_P)) return s;
        if (j < 0) {
          T_B_P0 = T_B_P;
          px0 = spot.centre_px;
          image_width_ = image.width_px;
          image_height_ = image.height_px;
          near_px = px0;
          continue;
        }
        translations.push_back((T_B_P0.inverse() * T_B_P).position());  // measured Δ_i in P^n
        displacements.push_back(spot.centre_px - px0);
      }
      const Result<PilotOrientationFit> fit = fitPilotOrientation(translations, displacements);
      if (!fit.ok()) return Session::failure(kStep, CalibrationFailure::kDegenerate, fit.error());
      const Eigen::Matrix3d R_N_Pn = pilot_.T_N_T.rotationMatrix();
      const Eigen::Matrix3d R_N_Pa = actualPilotOrientation(R_N_Pn, fit->R_C_Pn);
      camera_.c_x_px_per_mm = fit->c_x_px_per_mm;
      camera_.c_y_px_per_mm = fit->c_y_px_per_mm;
      camera_.v_sign = fit->v_sign;
      camera_.phi_rad = cameraRotation(R_N_Pn, R_N_Pa, fit->R_C_Pn);
      const Pose updated(pilot_.T_N_T.position(), R_N_Pa);
      CalibrationIteration record;
      record.step = kStep;
      record.iteration = iteration;
      record.correction_rad = pilot_.T_N_T.angleTo(updated);
      record.residual = fit->residual_rms_px;
      record.residual_unit = "px";
      pilot_.T_N_T = updated;
      session_.report(record);
      orientation_residual_px_ = fit->residual_rms_px;
      if (record.correction_rad < config_.orientation_threshold_rad) return std::nullopt;
      // The pinhole to the image's centre: the head moves against the pinhole's offset in P.
      const Eigen::Vector2d off = camera_.displacementInPilot(px0 - Eigen::Vector2d(0.5 * image_width_, 0.5 * image_height_));
      T_B_Pn_pinhole_ = T_B_Pn_pinhole_ * Pose::translation(off.x(), off.y(), 0.0);
      near_px = Eigen::Vector2d(0.5 * image_width_, 0.5 * image_height_);
    }
    return Session::failure(kStep, CalibrationFailure::kNoConvergence,
                            Error::format(ErrorKind::kTimeout,
                                          "the orientation correction was still {} deg or more after {} iterations",
                                          radToDeg(config_.orientation_threshold_rad),
                                          config_.orientation_max_iterations));
  }

  // Step 2: over the mirror (eq. 4.33–4.38).
  StepStatus focusAndNormal() {
    const Pose over_mirror = config_.T_B_R * Pose::translation(config_.object.mirror_centre_mm.x(),
                                                               config_.object.mirror_centre_mm.y(), 0.0) *
                             Pose::rotZ(config_.head_rz_rad);
    if (StepStatus s = calibration_detail::alignOverMirror(session_, pilot_, camera_, config_.focus, over_mirror,
                                                          "laser-focus", aligned_)) {
      return s;
    }
    camera_.axis_u_px = aligned_.axis_px.x();
    camera_.axis_v_px = aligned_.axis_px.y();
    (void)session_.cell().laser->setPilot(false);
    return std::nullopt;
  }

  // The surface frame: where the actual focus was when aligned over the mirror, as far as the
  // pilot tool is known now.
  Pose surface() const { return aligned_.T_B_N * pilot_.T_N_T; }

  // Step 3: rotations about the nominal pilot origin over the pinhole (eq. 4.39–4.46).
  StepStatus position() {
    constexpr CalibrationStep kStep = CalibrationStep::kPosition;
    const Eigen::Vector2d to_pinhole = -config_.object.mirror_centre_mm;
    Eigen::Vector3d offset = inPlaneOf(surface(), config_.T_B_R, to_pinhole);
    // Over the pinhole, then centred on it.
    {
      if (StepStatus s = session_.moveTo(kStep, pilot_, surface() * Pose::translation(offset))) return s;
      Image image;
      if (StepStatus s = session_.capture(kStep, "laser-position-centre", image)) return s;
      Spot spot;
      if (StepStatus s = findSpot(kStep, image, aligned_.axis_px, "of the pinhole over it", spot)) return s;
      const Eigen::Vector2d q = camera_.pointInPilot(spot.centre_px);
      offset += Eigen::Vector3d(q.x(), q.y(), 0.0);
    }
    pinhole_offset_ = offset;
    for (int iteration = 1; iteration <= config_.position_max_iterations; ++iteration) {
      const Pose base = surface() * Pose::translation(offset);
      std::vector<Pose> motions;
      std::vector<Eigen::Vector2d> pinhole;
      Pose T_B_P0;
      // The tilts (eight directions, the thesis) and, RLW's addition, turns about the axis itself: a
      // tilt by θ shows the focus' height through sin θ but its lateral position only through
      // 1 − cos θ (0.06 at 20°); a turn about the axis shows the lateral position through sin θ.
      const int tilts = config_.rotation_count;
      const int turns = config_.axial_rotation_rad > 0.0 ? 2 : 0;
      for (int j = 0; j <= tilts + turns; ++j) {
        Pose target = base;
        if (j > 0 && j <= tilts) {
          const double direction = 2.0 * kPi * (j - 1) / tilts;
          target = base * Pose::rotation(Eigen::Vector3d(std::cos(direction), std::sin(direction), 0.0),
                                         config_.rotation_angle_rad);
        } else if (j > tilts) {
          target = base * Pose::rotZ(j == tilts + 1 ? config_.axial_rotation_rad : -config_.axial_rotation_rad);
        }
        if (StepStatus s = session_.moveTo(kStep, pilot_, target)) return s;
        Image image;
        if (StepStatus s = session_.capture(kStep, fmt::format("laser-position-{}-{}", iteration, j), image)) return s;
        Spot spot;
        if (StepStatus s = findSpot(kStep, image, aligned_.axis_px, fmt::format("of the pinhole at rotation {}", j), spot)) {
          return s;
        }
        Pose T_B_P;
        if (StepStatus s = session_.here(kStep, pilot_, T_B_P)) return s;
        if (j == 0) {
          T_B_P0 = T_B_P;
        } else {
          motions.push_back(T_B_P0.inverse() * T_B_P);
        }
        pinhole.push_back(camera_.pointInPilot(spot.centre_px));
      }
      const Result<PilotPositionFit> fit = fitPilotPosition(motions, pinhole, 0.0);
      if (!fit.ok()) return Session::failure(kStep, CalibrationFailure::kDegenerate, fit.error());
      pilot_.T_N_T = pilot_.T_N_T * Pose::translation(fit->p_mm);
      CalibrationIteration record;
      record.step = kStep;
      record.iteration = iteration;
      record.correction_mm = fit->p_mm.norm();
      record.residual = fit->residual_rms_mm;
      record.residual_unit = "mm";
      session_.report(record);
      position_residual_mm_ = fit->residual_rms_mm;
      if (record.correction_mm < config_.position_threshold_mm) return std::nullopt;
    }
    return Session::failure(kStep, CalibrationFailure::kNoConvergence,
                            Error::format(ErrorKind::kTimeout,
                                          "the position correction was still {} mm or more after {} iterations",
                                          config_.position_threshold_mm, config_.position_max_iterations));
  }

  // Step 4: spot welds at several heights on the plate, then their sizes in focus.
  StepStatus measureFocalOffset() {
    constexpr CalibrationStep kStep = CalibrationStep::kFocalOffset;
    ILaser* laser = session_.cell().laser;
    if (laser == nullptr) {
      return Session::failure(kStep, CalibrationFailure::kInvalidConfig,
                              Error(ErrorKind::kInvalidArgument, "the focal offset needs the laser"));
    }
    if (const Status s = laser->selectStation(config_.laser_station); !s) {
      return deviceFailure(kStep, "ILaser::selectStation", s.error());
    }
    if (const Status s = laser->setPower(config_.spot_power_w); !s) return deviceFailure(kStep, "ILaser::setPower", s.error());
    const Eigen::Vector2d plate_centre = 0.5 * (config_.object.plate_min_mm + config_.object.plate_max_mm);
    // The pinhole found in step 3 corrects where the object stands: the plate is that far off too.
    const Eigen::Vector3d nominal_pinhole = inPlaneOf(surface(), config_.T_B_R, -config_.object.mirror_centre_mm);
    const Eigen::Vector3d placement_error = pinhole_offset_ - nominal_pinhole;
    const int n = config_.spot_count;
    std::vector<Eigen::Vector3d> spot_offsets;
    std::vector<double> heights;
    for (int k = 0; k < n; ++k) {
      const Eigen::Vector2d at_R =
          plate_centre + Eigen::Vector2d((k - 0.5 * (n - 1)) * config_.spot_spacing_mm, 0.0);
      spot_offsets.push_back(inPlaneOf(surface(), config_.T_B_R, at_R - config_.object.mirror_centre_mm) +
                             placement_error);
      heights.push_back(-config_.spot_half_range_mm + 2.0 * config_.spot_half_range_mm * k / (n - 1));
    }
    const Nanoseconds duration_ns = static_cast<Nanoseconds>(std::llround(config_.spot_duration_s * 1e9));
    for (int k = 0; k < n; ++k) {
      const Pose target = surface() * Pose::translation(spot_offsets[static_cast<std::size_t>(k)]) *
                          Pose::translation(0.0, 0.0, heights[static_cast<std::size_t>(k)]);
      if (StepStatus s = session_.moveTo(kStep, pilot_, target)) return s;
      if (const Status s = laser->fire(true); !s) return deviceFailure(kStep, "ILaser::fire", s.error());
      const Status slept = session_.cell().clock->sleepFor(duration_ns);
      const Status off = laser->fire(false);
      if (!slept) return deviceFailure(kStep, "IClock::sleepFor", slept.error());
      if (!off) return deviceFailure(kStep, "ILaser::fire(false)", off.error());
    }
    std::vector<double> dz;
    std::vector<double> areas;
    for (int k = 0; k < n; ++k) {
      const Pose target = surface() * Pose::translation(spot_offsets[static_cast<std::size_t>(k)]);
      if (StepStatus s = session_.moveTo(kStep, pilot_, target)) return s;
      Image image;
      if (StepStatus s = session_.capture(kStep, fmt::format("laser-spot-{}", k), image)) return s;
      const Eigen::Vector2d axis(camera_.axis_u_px, camera_.axis_v_px);
      const std::optional<Spot> spot = spotNearest(image, config_.spot_threshold, axis);
      // A spot far from the axis is a neighbour: this shot left no mark.
      if (!spot || (spot->centre_px - axis).norm() > 0.4 * config_.spot_spacing_mm * camera_.c_x_px_per_mm) continue;
      dz.push_back(heights[static_cast<std::size_t>(k)]);
      areas.push_back(static_cast<double>(spot->area_px));
    }
    if (dz.size() < 5) {
      return Session::failure(kStep, CalibrationFailure::kSpotNotFound,
                              Error::format(ErrorKind::kNotFound,
                                            "{} of {} weld spots found on the plate; at least 5 are needed",
                                            dz.size(), n));
    }
    // The spot's area against the height: a parabola (the beam's cross-section), smallest where the
    // YAG focus met the plate, Δz* = −d.
    const Result<LeastSquaresSolution> fit = polynomialFit(dz, areas, 2);
    if (!fit.ok()) return Session::failure(kStep, CalibrationFailure::kDegenerate, fit.error());
    if (!(fit->x(2) > 0.0)) {
      return Session::failure(kStep, CalibrationFailure::kDegenerate,
                              Error(ErrorKind::kSingular,
                                    "the weld spots do not grow away from a smallest one: is the YAG focus within "
                                    "the heights scanned?"));
    }
    const double dz_star = -fit->x(1) / (2.0 * fit->x(2));
    const double smallest = polynomialValue(fit->x, dz_star);
    const double d = -dz_star;
    CalibrationIteration record;
    record.step = kStep;
    record.iteration = 1;
    record.correction_mm = std::abs(d - focal_offset_mm_);
    record.residual = smallest > 0.0 ? 100.0 * fit->residual_rms / smallest : 100.0;
    record.residual_unit = "%";
    focal_offset_mm_ = d;
    focal_residual_pct_ = record.residual;
    session_.report(record);
    if (dz_star < dz.front() || dz_star > dz.back()) {
      return Session::failure(kStep, CalibrationFailure::kDegenerate,
                              Error::format(ErrorKind::kSingular,
                                            "the smallest weld spot lies at {:.2f} mm, outside the heights scanned "
                                            "({} to {} mm)",
                                            dz_star, dz.front(), dz.back()));
    }
    return std::nullopt;
  }

 public:
  double orientation_residual_px_ = 0.0;
  double position_residual_mm_ = 0.0;
  double focal_residual_pct_ = 0.0;

 private:
  const LaserToolCalibrationConfig& config_;
  Session& session_;
  Tool pilot_;
  double focal_offset_mm_;
  Pose T_B_Pn_pinhole_;
  CoaxialCameraModel camera_;
  MirrorAlignment aligned_;
  Eigen::Vector3d pinhole_offset_ = Eigen::Vector3d::Zero();
  double image_width_ = 640.0;
  double image_height_ = 480.0;
};

Status positive(const char* name, double value, double hi) {
  if (value > 0.0 && value <= hi) return {};
  return Error::format(ErrorKind::kInvalidArgument, "{} {} is out of range; allowed (0, {}]", name, value, hi);
}

Status iterations(const char* name, int value) {
  if (value >= 1 && value <= 50) return {};
  return Error::format(ErrorKind::kInvalidArgument, "{} {} is out of range; allowed 1 to 50", name, value);
}

}  // namespace

Status LaserToolCalibrationConfig::validate() const noexcept {
  if (Status s = motion.validate(); !s) return s;
  if (Status s = focus.validate(); !s) return s;
  if (!(std::abs(focal_offset_nominal_mm) <= 50.0)) {
    return Error::format(ErrorKind::kInvalidArgument,
                         "focal_offset_nominal_mm {} is out of range; allowed [-50, 50] mm", focal_offset_nominal_mm);
  }
  if (Status s = positive("translation_xy_mm", translation_xy_mm, 20.0); !s) return s;
  if (Status s = positive("translation_xy_centred_mm", translation_xy_centred_mm, 20.0); !s) return s;
  if (Status s = positive("translation_z_mm", translation_z_mm, 20.0); !s) return s;
  if (Status s = iterations("orientation_max_iterations", orientation_max_iterations); !s) return s;
  if (Status s = positive("orientation_threshold_rad", orientation_threshold_rad, 0.1); !s) return s;
  if (rotation_count < 3 || rotation_count > 64) {
    return Error::format(ErrorKind::kInvalidArgument, "rotation_count {} is out of range; allowed 3 to 64",
                         rotation_count);
  }
  if (Status s = positive("rotation_angle_rad", rotation_angle_rad, degToRad(45.0)); !s) return s;
  if (!(axial_rotation_rad >= 0.0 && axial_rotation_rad <= degToRad(45.0))) {
    return Error::format(ErrorKind::kInvalidArgument, "axial_rotation_rad {} is out of range; allowed [0, 45 deg]",
                         axial_rotation_rad);
  }
  if (Status s = iterations("position_max_iterations", position_max_iterations); !s) return s;
  if (Status s = positive("position_threshold_mm", position_threshold_mm, 1.0); !s) return s;
  if (spot_count < 5 || spot_count > 50) {
    return Error::format(ErrorKind::kInvalidArgument, "spot_count {} is out of range; allowed 5 to 50", spot_count);
  }
  if (Status s = positive("spot_half_range_mm", spot_half_range_mm, 20.0); !s) return s;
  if (Status s = positive("spot_spacing_mm", spot_spacing_mm, 50.0); !s) return s;
  if (Status s = positive("spot_power_w", spot_power_w, 1e5); !s) return s;
  if (Status s = positive("spot_duration_s", spot_duration_s, 10.0); !s) return s;
  if (spot_threshold < 1 || spot_threshold > 255) {
    return Error::format(ErrorKind::kInvalidArgument, "spot_threshold {} is out of range; allowed 1 to 255",
                         spot_threshold);
  }
  if (!(object.pinhole_radius_mm > 0.0 && object.mirror_radius_mm > 0.0)) {
    return Error(ErrorKind::kInvalidArgument, "object: the pinhole and the mirror need positive radii");
  }
  return {};
}

Result<std::unique_ptr<LaserToolCalibration>> LaserToolCalibration::create(const LaserToolCalibrationConfig& config) {
  if (Status valid = config.validate(); !valid) return valid.error();
  return std::unique_ptr<LaserToolCalibration>(new LaserToolCalibration(config));
}

CalibrationResult LaserToolCalibration::run(const CalibrationCell& cell, const CalibrationControl& control) {
  CalibrationResult result;
  result.procedure = CalibrationProcedure::kLaserTool;
  result.implementation = std::string(implementation());
  result.nominal = config_.T_N_L_nominal;
  result.estimate = config_.T_N_L_nominal;
  Session session(cell, control, config_.motion, result);
  LaserToolRun run(config_, session);
  const StepStatus status = run.run();
  if (cell.laser != nullptr) (void)cell.laser->setPilot(false);
  result.estimate = run.T_N_L();
  result.camera = run.camera();
  result.focal_offset_mm = run.focalOffset();
  result.residuals.push_back({"orientation_fit_rms_px", run.orientation_residual_px_, 0.5});
  for (auto it = result.iterations.rbegin(); it != result.iterations.rend(); ++it) {
    if (it->step != CalibrationStep::kFocusNormal) continue;
    result.residuals.push_back({"focus_drift_fit_rms_mm", it->residual, 0.005});
    break;
  }
  result.residuals.push_back({"position_fit_rms_mm", run.position_residual_mm_, 0.01});
  if (config_.measure_focal_offset) result.residuals.push_back({"focal_offset_fit_rms_pct", run.focal_residual_pct_, 5.0});
  result.error = status;
  result.converged = !status.has_value();
  return result;
}

}  // namespace rlw

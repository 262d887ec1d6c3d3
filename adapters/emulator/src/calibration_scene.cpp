// calibration_scene.cpp — the calibration objects and the marks on their plates
// (rlw/emulator/calibration_scene.hpp).
#include "rlw/emulator/calibration_scene.hpp"

#include <cmath>

namespace rlw {
namespace {

ConvexSolid solidOf(const TwoEdgeObject& object, const Pose& T_B_E) {
  ConvexSolid in_E;
  for (const Eigen::Vector4d& h : object.halfSpaces()) in_E.half_spaces.push_back(h);
  return in_E.transformed(T_B_E);
}

bool onPlate(const LaserToolObject& o, const Eigen::Vector2d& p) {
  return p.x() >= o.plate_min_mm.x() && p.x() <= o.plate_max_mm.x() && p.y() >= o.plate_min_mm.y() &&
         p.y() <= o.plate_max_mm.y();
}

}  // namespace

Status CalibrationSceneConfig::validate() const noexcept {
  if (!(yag_waist_radius_mm > 0.0 && yag_waist_radius_mm <= 5.0)) {
    return Error::format(ErrorKind::kInvalidArgument, "scene: yag_waist_radius_mm {} is out of range; allowed (0, 5]",
                         yag_waist_radius_mm);
  }
  if (!(yag_half_angle_rad > 0.0 && yag_half_angle_rad <= 0.5)) {
    return Error::format(ErrorKind::kInvalidArgument, "scene: yag_half_angle_rad {} is out of range; allowed (0, 0.5]",
                         yag_half_angle_rad);
  }
  if (!(mark_min_power_w >= 0.0)) return Error(ErrorKind::kInvalidArgument, "scene: mark_min_power_w must be >= 0");
  if (!combined_object.surface.hasLine()) {
    return Error(ErrorKind::kInvalidArgument, "scene: the combined object needs its line source");
  }
  return {};
}

CalibrationScene::CalibrationScene(const CalibrationSceneConfig& config) : config_(config) {
  surfaces_.push_back({config.T_B_R_laser, config.laser_object, {}});
  surfaces_.push_back({config.T_B_R_combined, config.combined_object.surface, {}});
}

std::vector<ConvexSolid> CalibrationScene::solids() const {
  return {solidOf(config_.sensor_object, config_.T_B_E_sensor),
          solidOf(config_.combined_object.sensor_object, config_.T_B_R_combined * config_.combined_object.T_R_E)};
}

void CalibrationScene::burn(std::span<const WeldSample> record) {
  for (const WeldSample& w : record) {
    if (w.t_ns <= burnt_until_ns_) continue;
    burnt_until_ns_ = w.t_ns;
    if (w.power_w < config_.mark_min_power_w) continue;
    for (CalibrationSurface& s : surfaces_) {
      const Pose T_R_B = s.T_B_R.inverse();
      const Eigen::Vector3d p = T_R_B.transformPoint(w.focal_point_mm);
      const Eigen::Vector3d d = T_R_B.transformVector(w.beam_direction);
      if (d.z() >= -1e-6) continue;  // the beam does not come down onto this plane
      const double along = -p.z() / d.z();  // from the focus to the plane along the beam
      const Eigen::Vector2d hit = (p + along * d).head<2>();
      if (!onPlate(s.object, hit)) continue;
      const double radius = std::hypot(config_.yag_waist_radius_mm, along * config_.yag_half_angle_rad);
      // A beam at rest burns the same disk every cycle: one mark.
      if (!s.marks.empty() && (s.marks.back().centre_mm - hit).norm() < 1e-3) {
        s.marks.back().radius_mm = std::max(s.marks.back().radius_mm, radius);
      } else {
        s.marks.push_back({hit, radius});
      }
    }
  }
}

}  // namespace rlw

// edge_profile_measurement.cpp — averaged profiles to the sensor's pose on the two-edge object
// (edge_profile_measurement.hpp).
#include "edge_profile_measurement.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include <fmt/format.h>

#include "rlw/calibration/edge_object_pose.hpp"
#include "rlw/calibration/profile_intersections.hpp"

namespace rlw::calibration_detail {

StepStatus measureEdgeObject(Session& session, CalibrationStep step, int count, const TwoEdgeObject& object,
                             double diode_angle_rad, const Pose& T_E_S_guess, double margin_mm,
                             const std::string& where, EdgeMeasurement& out) {
  std::vector<std::vector<Eigen::Vector2d>> profiles;
  if (StepStatus s = session.profiles(step, count, profiles)) return s;
  // Which side edge 2 shows on: where the guessed laser plane cuts it, in the guessed sensor frame.
  const Eigen::Vector3d n2 = object.edge(2);
  const Eigen::Vector3d r = T_E_S_guess.transformVector(
      Eigen::Vector3d(std::cos(diode_angle_rad), 0.0, -std::sin(diode_angle_rad)));
  const double t2 = r.dot(T_E_S_guess.position()) / r.dot(n2);
  const bool edge2_positive = T_E_S_guess.inverse().transformPoint(t2 * n2).y() > 0.0;
  std::vector<std::array<Eigen::Vector3d, 3>> points;
  std::string last_error;
  out.fit_rms_mm = 0.0;
  for (const std::vector<Eigen::Vector2d>& profile : profiles) {
    const Result<ProfileIntersections> p = profileIntersections(profile, diode_angle_rad, edge2_positive, margin_mm);
    if (!p.ok()) {
      last_error = std::string(p.error().message());
      continue;
    }
    points.push_back(p->P_S);
    out.fit_rms_mm = std::max(out.fit_rms_mm, p->fit_rms_mm);
  }
  if (points.size() * 2 < profiles.size() || points.empty()) {
    return Session::failure(step, CalibrationFailure::kObjectNotInView,
                            Error::format(ErrorKind::kNotFound,
                                          "at {} {} of {} profiles showed the two-edge object's three faces ({})",
                                          where, points.size(), profiles.size(), last_error));
  }
  std::array<Eigen::Vector3d, 3> mean = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  for (const auto& p : points) {
    for (std::size_t k = 0; k < 3; ++k) mean[k] += p[k];
  }
  for (Eigen::Vector3d& m : mean) m /= static_cast<double>(points.size());
  out.spread_mm = 0.0;
  for (const auto& p : points) {
    for (std::size_t k = 0; k < 3; ++k) out.spread_mm = std::max(out.spread_mm, (p[k] - mean[k]).norm());
  }
  const Result<Pose> pose = sensorPoseOnObject(mean, object, diode_angle_rad, T_E_S_guess);
  if (!pose.ok()) {
    return Session::failure(step, CalibrationFailure::kDegenerate,
                            Error::format(pose.error().kind(), "at {}: {}", where, pose.error().message()));
  }
  out.T_E_S = *pose;
  return std::nullopt;
}

}  // namespace rlw::calibration_detail

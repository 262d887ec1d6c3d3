// tool_mounting.cpp — the seeded mounting of the head's tools (rlw/emulator/tool_mounting.hpp).
#include "rlw/emulator/tool_mounting.hpp"

#include <cmath>

#include "rlw/calibration/pilot_orientation.hpp"
#include "rlw/core/random.hpp"
#include "rlw/geometry/rotation.hpp"

namespace rlw {
namespace {

// A uniformly distributed unit vector.
Eigen::Vector3d randomDirection(Random& rng) {
  const double z = rng.uniform(-1.0, 1.0);
  const double a = rng.uniform(0.0, 2.0 * kPi);
  const double r = std::sqrt(1.0 - z * z);
  return {r * std::cos(a), r * std::sin(a), z};
}

}  // namespace

Status ToolMountDeviations::validate() const noexcept {
  if (!(laser_tilt_rad >= 0.0 && laser_tilt_rad <= degToRad(5.0)) ||
      !(sensor_rotation_rad >= 0.0 && sensor_rotation_rad <= degToRad(5.0))) {
    return Error(ErrorKind::kInvalidArgument, "tool mounting: the tilt and rotation are 0 to 5 deg");
  }
  if (!(laser_offset_mm >= 0.0 && laser_offset_mm <= 10.0) || !(sensor_offset_mm >= 0.0 && sensor_offset_mm <= 10.0)) {
    return Error(ErrorKind::kInvalidArgument, "tool mounting: the offsets are 0 to 10 mm");
  }
  if (!(std::abs(focal_offset_mm) <= 5.0)) {
    return Error::format(ErrorKind::kInvalidArgument, "tool mounting: focal_offset_mm {} is out of range; allowed [-5, 5] mm",
                         focal_offset_mm);
  }
  return {};
}

MountedTools mountTools(const Pose& T_N_L_nominal, const Pose& T_N_S_nominal, const ToolMountDeviations& d) {
  Random rng(d.seed);
  MountedTools out;
  // The laser: the beam tilted about an axis in the nominal x-y plane; x by the rule.
  const double tilt_direction = rng.uniform(0.0, 2.0 * kPi);
  const Eigen::Matrix3d R_L = T_N_L_nominal.rotationMatrix();
  const Eigen::Vector3d tilt_axis = R_L * Eigen::Vector3d(std::cos(tilt_direction), std::sin(tilt_direction), 0.0);
  const Eigen::Vector3d z_L = rot(tilt_axis, d.laser_tilt_rad) * R_L.col(2);
  const Eigen::Vector3d p_L = T_N_L_nominal.position() + d.laser_offset_mm * randomDirection(rng);
  out.T_N_L = Pose(p_L, frameWithAxis(R_L, z_L));
  // The sensor: turned about a random axis through its origin, and moved.
  const Eigen::Vector3d axis = randomDirection(rng);
  const Eigen::Vector3d p_S = T_N_S_nominal.position() + d.sensor_offset_mm * randomDirection(rng);
  out.T_N_S = Pose(p_S, Eigen::Matrix3d(rot(axis, d.sensor_rotation_rad) * T_N_S_nominal.rotationMatrix()));
  out.focal_offset_mm = d.focal_offset_mm;
  return out;
}

}  // namespace rlw

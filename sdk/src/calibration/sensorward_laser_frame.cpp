// sensorward_laser_frame.cpp — the laser frame turned toward the sensor, thesis 3.4
// (rlw/calibration/sensorward_laser_frame.hpp).
#include "rlw/calibration/sensorward_laser_frame.hpp"

#include <cmath>

namespace rlw {

double sensorwardTurn(const Pose& T_L_S) noexcept {
  const Eigen::Vector3d p = T_L_S.position();
  if (p.x() == 0.0 && p.y() == 0.0) return 0.0;
  return std::atan2(p.y(), p.x());
}

Pose inSensorwardLaserFrame(const Pose& T_L_S) noexcept { return Pose::rotZ(-sensorwardTurn(T_L_S)) * T_L_S; }

Pose sensorwardLaserTool(const Pose& T_N_L, const Pose& T_L_S) noexcept {
  return T_N_L * Pose::rotZ(sensorwardTurn(T_L_S));
}

}  // namespace rlw

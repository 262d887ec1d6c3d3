// rest_figures.cpp — how a trajectory ends (rlw/conformance/rest_figures.hpp).
#include "rlw/conformance/rest_figures.hpp"

#include <limits>

#include <fmt/format.h>

namespace rlw::conformance {

RestFigures restFigures(const MotionRecord& record) {
  RestFigures r{{"final_position_error_um", 0.0, 1.0, record.motion},
                {"final_orientation_error_urad", 0.0, 1.0, record.motion},
                {"final_joint_speed_rad_s", 0.0, 1e-9, record.motion},
                {"settled_measured_position_error_mm", 0.0,
                 kSettledMeasuredErrorMm + 6.0 * record.encoderResolutionRad() * record.spec.geometry.maxReachMm(),
                 record.motion}};
  if (record.samples.empty() || record.points.empty()) {
    for (Figure* f : {&r.position_error, &r.orientation_error, &r.joint_speed, &r.measured_position_error}) {
      f->value = std::numeric_limits<double>::infinity();
      f->where = fmt::format("{}: no motion recorded", record.motion);
    }
    return r;
  }
  const JointSample& last = record.samples.back();
  const Pose& target = record.points.back().T_F_T;
  const Pose desired = record.toolPose(last.q_desired_rad);
  r.position_error.value = desired.distanceTo(target) * 1e3;
  r.orientation_error.value = desired.angleTo(target) * 1e6;
  r.measured_position_error.value = record.toolPose(last.q_measured_rad).distanceTo(target);
  for (auto it = record.samples.rbegin(); it != record.samples.rend() && last.t_ns - it->t_ns < kSettleNs;
       ++it) {
    const double speed = it->qd_desired_rad_s.cwiseAbs().maxCoeff();
    if (!(speed <= r.joint_speed.value)) {
      r.joint_speed.value = speed;
      r.joint_speed.where =
          fmt::format("{}, t = {:.3f} s", record.motion, record.secondsSinceStart(it->t_ns));
    }
  }
  return r;
}

}  // namespace rlw::conformance

// wrist_unwinding.cpp — a full turn of joints 4 and 6 at rest (rlw/teaching/wrist_unwinding.hpp).
#include "rlw/teaching/wrist_unwinding.hpp"

#include <algorithm>

#include "rlw/teaching/measurement_at_rest.hpp"

namespace rlw {

Result<int> unwindWrist(IRobot& robot, IClock& clock, const JointMotion& motion, Nanoseconds settle_ns,
                        double margin_rad) {
  const Result<RobotInfo> info = robot.info();
  if (!info.ok()) return info.error();
  const Result<JointVector> here = robot.here();
  if (!here.ok()) return here.error();
  const JointLimits& lim = info->spec.limits;
  JointVector target = *here;
  int turned = 0;
  for (const Eigen::Index j : {Eigen::Index{3}, Eigen::Index{5}}) {
    const double lo = lim.min_rad[j];
    const double hi = lim.max_rad[j];
    const double q = (*here)[j];
    const auto room = [&](double x) { return std::min(x - lo, hi - x); };
    if (room(q) >= margin_rad) continue;
    const double other = q < 0.5 * (lo + hi) ? q + 2.0 * kPi : q - 2.0 * kPi;
    if (other < lo || other > hi || room(other) <= room(q)) continue;
    target[j] = other;
    ++turned;
  }
  if (turned == 0) return 0;
  if (const Status s = robot.moveJ(target, motion); !s) return s.error();
  if (const Status s = waitUntilAtRest(robot, clock, settle_ns); !s) return s.error();
  return turned;
}

}  // namespace rlw

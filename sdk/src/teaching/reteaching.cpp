// reteaching.cpp — replaying a trajectory point to point, measuring at each location
// (rlw/teaching/reteaching.hpp; thesis 5.2.2, 5.6.1).
#include "rlw/teaching/reteaching.hpp"

#include "rlw/sensor/seam_pose_in_sensor.hpp"
#include "rlw/teaching/measurement_at_rest.hpp"
#include "rlw/teaching/wrist_unwinding.hpp"

namespace rlw {

Result<std::vector<ReteachPoint>> reteachSeam(IRobot& robot, IClock& clock, const ReteachingJob& job) {
  if (job.locations.empty()) return Error(ErrorKind::kInvalidArgument, "re-teaching needs at least one location");
  if (const Status s = job.step_motion.validate(); !s) return s.error();
  if (const Status s = job.approach.validate(); !s) return s.error();
  if (const Status s = robot.enablePower(); !s) return s.error();
  std::vector<ReteachPoint> out;
  out.reserve(job.locations.size());
  for (std::size_t i = 0; i < job.locations.size(); ++i) {
    const auto step = [&] {
      const Status moved = i == 0 ? robot.moveJ(job.locations[i], job.tool, job.frame, job.approach)
                                  : robot.moveL(job.locations[i], job.tool, job.frame, job.step_motion);
      return moved ? waitUntilAtRest(robot, clock, job.settle_ns) : moved;
    };
    Status stepped = step();
    if (!stepped && i > 0 && stepped.error().kind() == ErrorKind::kJointLimit) {
      // As in teaching: the wrist a turn the other way at rest, then the step again.
      const Result<int> turned = unwindWrist(robot, clock, job.approach, job.settle_ns);
      if (!turned.ok()) return turned.error();
      if (*turned > 0) stepped = step();
    }
    if (!stepped) return stepped.error();
    ReteachPoint point;
    const Result<Pose> here = robot.here(job.tool, job.frame);
    if (!here.ok()) return here.error();
    point.T_F_T = *here;
    if (job.sensor != nullptr) {
      const Result<SensorFeatures> features = measureAtRest(robot, *job.sensor, clock, job.measurement);
      if (!features.ok()) return features.error();
      point.features = *features;
      if (features->onsheet) point.T_F_G = *here * seamPoseInSensor(*features, job.sensor_spec);
    }
    if (job.at_rest) job.at_rest(i);
    out.push_back(point);
  }
  return out;
}

}  // namespace rlw

// point_to_point_teaching.cpp — the teaching phase on a robot with a seam sensor
// (rlw/teaching/point_to_point_teaching.hpp; thesis 5.2.1).
#include "rlw/teaching/point_to_point_teaching.hpp"

#include <algorithm>
#include <cmath>

#include "rlw/sensor/seam_pose_in_sensor.hpp"
#include "rlw/teaching/polyfit.hpp"
#include "rlw/teaching/tractrix.hpp"
#include "rlw/teaching/wrist_unwinding.hpp"

namespace rlw {

Status TeachingJob::validate() const noexcept {
  if (const Status s = algorithm == TeachingAlgorithm::kTractrix ? tractrix.validate() : polyfit.validate(); !s) return s;
  if (!(std::isfinite(length_mm) && length_mm > 0.0)) {
    return Error::format(ErrorKind::kInvalidArgument, "teaching length {} mm must be positive", length_mm);
  }
  if (max_steps < 1) return Error(ErrorKind::kInvalidArgument, "teaching needs at least one step");
  if (const Status s = step_motion.validate(); !s) return s;
  if (const Status s = approach.validate(); !s) return s;
  if (settle_ns < 0) return Error(ErrorKind::kInvalidArgument, "the settling time must not be negative");
  return {};
}

Result<TaughtSeam> teachSeam(IRobot& robot, ISensor& sensor, IClock& clock, const LaserLineSensorSpec& spec,
                             const TeachingJob& job) {
  if (const Status s = job.validate(); !s) return s.error();
  if (const Status s = spec.validate(); !s) return s.error();
  if (const Status s = robot.enablePower(); !s) return s.error();
  if (const Status s = robot.moveJ(job.T_F_S_start, job.sensor_tool, job.frame, job.approach); !s) return s.error();
  if (const Status s = waitUntilAtRest(robot, clock, job.settle_ns); !s) return s.error();
  if (const Status s = sensor.start(SensorMode::kTriggered); !s) return s.error();
  const auto finish = [&](Result<TaughtSeam> outcome) -> Result<TaughtSeam> {
    const Status off = sensor.stop();
    if (outcome.ok() && !off) return off.error();
    return outcome;
  };
  TaughtSeam taught;
  TeachingBuffers& buffers = taught.buffers;
  const Nanoseconds t_start = clock.now();
  double step_mm = job.algorithm == TeachingAlgorithm::kTractrix ? job.tractrix.step_mm : job.polyfit.step_mm;
  std::vector<Pose> seam;  // T_F_G,1 … T_F_G,p, for the polyfit window
  for (std::size_t p = 0; p < job.max_steps; ++p) {
    // 1. Where the sensor is, and what it sees there (eq. 5.1–5.3).
    const Result<Pose> T_F_S = robot.here(job.sensor_tool, job.frame);
    if (!T_F_S.ok()) return finish(T_F_S.error());
    const Result<SensorFeatures> features = measureAtRest(robot, sensor, clock, job.measurement);
    if (!features.ok()) return finish(features.error());
    // 2. The seam must stay in view.
    if (!features->onsheet) {
      return finish(Error::format(ErrorKind::kNotFound,
                                  "the seam left the sensor's field of view at teach step {}, after {:.1f} of {:.1f} "
                                  "mm: teaching ended with the robot at rest",
                                  p, taught.length_mm, job.length_mm));
    }
    const Pose T_S_G = seamPoseInSensor(*features, spec);
    buffers.sensor_trajectory.push_back(*T_F_S);
    buffers.sensor_measurements.push_back(T_S_G);
    buffers.features.push_back(*features);
    seam.push_back(*T_F_S * T_S_G);
    if (seam.size() > 1) taught.length_mm += seam[seam.size() - 1].distanceTo(seam[seam.size() - 2]);
    taught.duration_ns = clock.now() - t_start;
    if (job.on_step) job.on_step(p, taught.length_mm);
    const double remaining = job.length_mm - taught.length_mm;
    if (remaining <= 1e-3) return finish(std::move(taught));
    // 3. The prediction, and the move there; the last step is shortened to end on the length.
    step_mm = std::min(step_mm, remaining);
    Pose next;
    if (job.algorithm == TeachingAlgorithm::kTractrix) {
      TractrixParameters parameters = job.tractrix;
      parameters.step_mm = step_mm;
      next = tractrixPrediction(seam.back(), *features, spec, parameters);
    } else {
      PolyfitParameters parameters = job.polyfit;
      parameters.step_mm = step_mm;
      const Result<Pose> predicted = polyfitPrediction(seam, *T_F_S, parameters);
      if (!predicted.ok()) return finish(predicted.error());
      next = *predicted;
    }
    const auto step = [&] {
      const Status moved = robot.moveL(next, job.sensor_tool, job.frame, job.step_motion);
      return moved ? waitUntilAtRest(robot, clock, job.settle_ns) : moved;
    };
    Status stepped = step();
    if (!stepped && stepped.error().kind() == ErrorKind::kJointLimit) {
      // Joint 4 or 6 would pass its limit: the generator stopped the robot before it (or refused
      // the move). The same pose with the wrist a turn the other way, then the step again.
      const Result<int> turned = unwindWrist(robot, clock, job.approach, job.settle_ns);
      if (!turned.ok()) return finish(turned.error());
      if (*turned > 0) {
        ++taught.wrist_unwindings;
        stepped = step();
      }
    }
    if (!stepped) return finish(stepped.error());
  }
  return finish(Error::format(ErrorKind::kRefused, "teaching took {} steps and taught {:.1f} of {:.1f} mm: stopped",
                              job.max_steps, taught.length_mm, job.length_mm));
}

}  // namespace rlw

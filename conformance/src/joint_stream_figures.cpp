// joint_stream_figures.cpp — figures of the joint stream (rlw/conformance/joint_stream_figures.hpp).
#include "rlw/conformance/joint_stream_figures.hpp"

#include <cmath>
#include <cstddef>
#include <limits>

#include <fmt/format.h>

namespace rlw::conformance {
namespace {

// The worst joint value over the stream, by fraction of a per-joint threshold.
class WorstJoint {
 public:
  WorstJoint(std::string name, const JointVector& thresholds)
      : name_(std::move(name)), thresholds_(thresholds) {}

  void add(const MotionRecord& record, const JointSample& sample, const JointVector& values) {
    for (int j = 0; j < kJointCount; ++j) {
      const double ratio = std::isnan(values[j]) ? kInfinite : values[j] / thresholds_[j];
      if (!(ratio <= worst_ratio_)) {
        worst_ratio_ = ratio;
        joint_ = j;
        value_ = values[j];
        where_ = fmt::format("{}, joint {}, t = {:.3f} s", record.motion, j + 1,
                             record.secondsSinceStart(sample.t_ns));
      }
    }
  }

  Figure figure() const { return Figure{name_, value_, thresholds_[joint_], where_}; }

 private:
  static constexpr double kInfinite = std::numeric_limits<double>::infinity();
  std::string name_;
  JointVector thresholds_;
  double worst_ratio_ = -1.0;
  int joint_ = 0;
  double value_ = 0.0;
  std::string where_;
};

bool consecutive(const JointSample& a, const JointSample& b) noexcept { return b.cycle == a.cycle + 1; }

double periodSeconds(const MotionRecord& record) noexcept { return nsToSeconds(record.cycle_ns); }

}  // namespace

Figure trapezoidResidual(const MotionRecord& record, JointStream stream) {
  const double ts = periodSeconds(record);
  const JointVector& acceleration = record.spec.limits.max_acceleration_rad_s2;
  const bool desired = stream == JointStream::kDesired;
  const JointVector thresholds =
      desired ? JointVector(ts * ts * acceleration / 4.0)
              : JointVector(ts * ts * acceleration / 2.0 + JointVector::Constant(10.0 * record.encoderResolutionRad()));
  WorstJoint worst(desired ? "desired_trapezoid_residual_rad" : "measured_trapezoid_residual_rad",
                   thresholds);
  for (std::size_t k = 1; k < record.samples.size(); ++k) {
    const JointSample& a = record.samples[k - 1];
    const JointSample& b = record.samples[k];
    if (!consecutive(a, b)) continue;
    const JointVector residual = desired
                                     ? JointVector(b.q_desired_rad - a.q_desired_rad -
                                                   ts * (b.qd_desired_rad_s + a.qd_desired_rad_s) / 2.0)
                                     : JointVector(b.q_measured_rad - a.q_measured_rad -
                                                   ts * (b.qd_measured_rad_s + a.qd_measured_rad_s) / 2.0);
    worst.add(record, b, residual.cwiseAbs());
  }
  return worst.figure();
}

Figure velocityJump(const MotionRecord& record) {
  const JointVector thresholds = record.spec.limits.max_acceleration_rad_s2 * periodSeconds(record);
  WorstJoint worst("max_joint_velocity_jump_rad_s", thresholds);
  for (std::size_t k = 1; k < record.samples.size(); ++k) {
    const JointSample& a = record.samples[k - 1];
    const JointSample& b = record.samples[k];
    if (consecutive(a, b)) worst.add(record, b, (b.qd_desired_rad_s - a.qd_desired_rad_s).cwiseAbs());
  }
  return worst.figure();
}

Figure jointSpeed(const MotionRecord& record) {
  WorstJoint worst("max_joint_speed_rad_s", record.spec.limits.max_velocity_rad_s);
  for (const JointSample& s : record.samples) worst.add(record, s, s.qd_desired_rad_s.cwiseAbs());
  return worst.figure();
}

Figure desiredJointMotion(const MotionRecord& record) {
  Figure f{"max_desired_joint_motion_rad", 0.0, 0.0, record.motion};
  for (const JointSample& s : record.samples) {
    const double motion = (s.q_desired_rad - record.samples.front().q_desired_rad).cwiseAbs().maxCoeff();
    if (!(motion <= f.value)) {
      f.value = motion;
      f.where = fmt::format("{}, t = {:.3f} s", record.motion, record.secondsSinceStart(s.t_ns));
    }
  }
  return f;
}

Figure samplesLost(const MotionRecord& record) {
  double lost = 0.0;
  std::string where;
  for (std::size_t k = 1; k < record.samples.size(); ++k) {
    const JointSample& a = record.samples[k - 1];
    const JointSample& b = record.samples[k];
    if (consecutive(a, b)) continue;
    // A gap loses the cycles in between; a cycle index that does not increase counts as one.
    lost += b.cycle > a.cycle ? static_cast<double>(b.cycle - a.cycle - 1) : 1.0;
    if (where.empty())
      where = fmt::format("{}, first after t = {:.3f} s", record.motion, record.secondsSinceStart(a.t_ns));
  }
  return Figure{"samples_lost", lost, 0.0, where.empty() ? record.motion : where};
}

}  // namespace rlw::conformance

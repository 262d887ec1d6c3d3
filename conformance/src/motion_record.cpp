// motion_record.cpp — the tool pose of a motion record (rlw/conformance/motion_record.hpp).
#include "rlw/conformance/motion_record.hpp"

#include "rlw/experiments/motion_figures.hpp"

namespace rlw::conformance {

Pose MotionRecord::toolPose(const JointVector& q) const noexcept {
  return rlw::toolPose(spec.geometry, tool, frame, q);
}

std::vector<Pose> MotionRecord::desiredToolPoses() const {
  std::vector<Pose> poses;
  poses.reserve(samples.size());
  for (const JointSample& s : samples) poses.push_back(toolPose(s.q_desired_rad));
  return poses;
}

}  // namespace rlw::conformance

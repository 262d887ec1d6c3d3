// motion_test_support.hpp — paths for the motion tests, placed where an RX90 with the thesis'
// laser tool reaches them, and a recorder of the setpoint stream.
#pragma once

#include <memory>
#include <vector>

#include <gtest/gtest.h>

#include "rlw/core/units.hpp"
#include "rlw/geometry/quaternion.hpp"
#include "rlw/job/reference_tools.hpp"
#include "rlw/kinematics/dgm.hpp"
#include "rlw/kinematics/igm.hpp"
#include "rlw/motion/motion_controller.hpp"
#include "rlw/motion/motion_experiments.hpp"
#include "rlw/seam/standard_seam.hpp"

namespace rlw::test {

inline Tool laserTool() { return {"laser", referenceLaserTool()}; }
inline Frame workFrame() { return {"product", kDefaultStandardSeamT_B_H}; }

/// The tool at (x, y, 0) in the work frame, its x axis turned by `yaw_deg` about the frame's z.
inline Pose toolAt(double x, double y, double yaw_deg = 0.0) {
  return Pose::translation(x, y, 0.0) * Pose::rotZ(degToRad(yaw_deg));
}

inline MotionDescriptor descriptor(double v_mm_s, double a_mm_s2 = 1000.0, double w_deg_s = 60.0,
                                   double wd_deg_s2 = 600.0) {
  MotionDescriptor d;
  d.linear_velocity_mm_s = v_mm_s;
  d.linear_acceleration_mm_s2 = d.linear_deceleration_mm_s2 = a_mm_s2;
  d.angular_velocity_rad_s = degToRad(w_deg_s);
  d.angular_acceleration_rad_s2 = d.angular_deceleration_rad_s2 = degToRad(wd_deg_s2);
  return d;
}

/// Joints that put the laser tool at T_F_T in the work frame, lefty-above-positive.
inline JointVector jointsAt(const Pose& T_F_T) {
  const RobotSpec spec = RobotSpec::rx90();
  const Result<JointVector> q = igm(spec, workFrame().T_B_F * T_F_T * laserTool().T_N_T.inverse(),
                                    Configuration{Shoulder::kLefty, Elbow::kAbove, Wrist::kPositive});
  EXPECT_TRUE(q.ok()) << q.error().describe();
  return q.ok() ? *q : JointVector::Zero();
}

inline std::unique_ptr<MotionController> controllerAt(const Pose& T_F_T) {
  Result<std::unique_ptr<MotionController>> c =
      MotionController::create(RobotSpec::rx90(), MotionControllerConfig{}, jointsAt(T_F_T));
  EXPECT_TRUE(c.ok());
  return std::move(*c);
}

/// The thesis' line experiment (6.4.4, rlw/motion/motion_experiments.hpp) from toolAt(0, 0).
inline std::vector<PathPoint> linePath() { return lineExperimentPath().points; }

/// The thesis' corner experiment from toolAt(0, 0), in the work frame (not turned).
inline std::vector<PathPoint> cornerPath() { return cornerExperimentPath().points; }

struct Recorded {
  std::vector<Setpoint> setpoints;
  std::vector<Pose> tool;  // T_F_T from the DGM of the setpoint's joints
};

/// Runs cycles until the motion ends (at most max_cycles) and records them.
inline Recorded runToRest(MotionController& c, int max_cycles = 20000) {
  Recorded r;
  const Pose T_F_B = workFrame().T_B_F.inverse();
  for (int k = 0; k < max_cycles && c.moving(); ++k) {
    const Setpoint sp = c.cycle();
    r.setpoints.push_back(sp);
    r.tool.push_back(T_F_B * dgm(RobotSpec::rx90().geometry, sp.q_rad) * laserTool().T_N_T);
  }
  EXPECT_FALSE(c.moving()) << "the motion did not end within " << max_cycles << " cycles";
  return r;
}

}  // namespace rlw::test

// rlw/tracking/tracking_setup.hpp — TrackingSetup: what a seam tracker needs to know about one
// seam: the nominal seam trajectory, the frame it is in, and the sensor and laser tools (thesis
// 6.6.1–6.6.3). The tools are plain values: nominal ones, or those a calibration found.
#pragma once

#include <memory>

#include "rlw/geometry/pose.hpp"
#include "rlw/motion/frame.hpp"
#include "rlw/seam/seam_model.hpp"

namespace rlw {

struct TrackingSetup {
  /// The nominal seam trajectory in F (a previous teaching, CAD or a program), within a few
  /// millimetres of the actual seam. Required.
  std::shared_ptr<const SeamModel> nominal;
  /// F in the robot base frame; the synchronised seam locations are given in F too.
  Frame frame;
  /// The sensor tool T_N_S and the laser tool T_N_L the host uses.
  Pose T_N_S;
  Pose T_N_L;
  /// Real-time tracking (6.6.2): correct the orientation of every seam location so that the sensor
  /// stays on the nominal trajectory while the laser welds it (6.6.3). Off for real-time teaching
  /// along the nominal trajectory, where the sensor follows the nominal and the locations are only
  /// recorded and filtered (6.6.1).
  bool correct_orientation = true;
};

}  // namespace rlw

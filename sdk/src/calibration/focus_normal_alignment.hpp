// focus_normal_alignment.hpp — the alignment over the mirror (internal to the calibration area):
// step 2 of the laser tool calibration (thesis 4.2.3, eq. 4.33–4.38) and the first part of the
// combined one (4.4.1, conditions 1 and 3).
#pragma once

#include <string>

#include "calibration_session.hpp"
#include "rlw/calibration/coaxial_camera_model.hpp"
#include "rlw/calibration/focus_normal_scan.hpp"

namespace rlw::calibration_detail {

struct MirrorAlignment {
  /// The pilot tool's pose at the end: its axis along the mirror's normal, the actual pilot focus
  /// on the mirror.
  Pose T_B_P;
  /// The flange then, measured: with a better pilot tool T_N_P later, T_B_N · T_N_P is the
  /// surface frame the aligned focus defined.
  Pose T_B_N;
  /// The reflection's centre at the end: the optical axis in the image.
  Eigen::Vector2d axis_px = Eigen::Vector2d::Zero();
};

/// From `T_B_P_start` over the mirror with the pilot on: a coarse scan, then fine scans until the
/// focus and normal corrections are below the thresholds. `camera` needs c_x, c_y, φ and v_sign
/// (step 1); its axis is not used. Each scan is reported as an iteration of kFocusNormal.
StepStatus alignOverMirror(Session& session, const Tool& pilot, const CoaxialCameraModel& camera,
                           const FocusNormalScan& scan, const Pose& T_B_P_start, const std::string& label,
                           MirrorAlignment& out);

}  // namespace rlw::calibration_detail

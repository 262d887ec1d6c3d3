// rlw/emulator/tool_mounting.hpp — how the welding head's tools really sit on the emulated flange:
// the nominal laser and sensor tools turned and shifted by seeded amounts of the size the thesis
// found (4.2.4: "the orientation correction ... is around 0.5 degrees"; "a large deviation of more
// than 2 mm is found in the tool y-direction"), so that a calibration has something to find.
//
// The laser's beam has no x axis of its own: the actual laser tool's z is the nominal one tilted,
// its x the nominal x kept as nearly as the tilt allows — the convention of thesis eq. 4.30–4.32 —
// so that a calibration that finds the beam finds the whole frame. The sensor turns about a seeded
// axis (its line's direction is physical). The pilot's focus lies d below the YAG focus along the
// beam: T_P_L = Trans(0, 0, d) (eq. 4.9).
#pragma once

#include <cstdint>

#include "rlw/core/result.hpp"
#include "rlw/core/units.hpp"
#include "rlw/geometry/pose.hpp"

namespace rlw {

struct ToolMountDeviations {
  /// The laser's beam tilted from the nominal z by this angle, about a seeded axis ⊥ z.
  double laser_tilt_rad = degToRad(0.5);
  /// The laser's focal point moved this far, in a seeded direction, mm.
  double laser_offset_mm = 1.5;
  /// The sensor turned by this angle about a seeded axis.
  double sensor_rotation_rad = degToRad(0.5);
  /// The sensor's origin moved this far, in a seeded direction, mm.
  double sensor_offset_mm = 1.5;
  /// d of eq. 4.9: the YAG focus this far beyond the pilot's focus along z_L, mm.
  double focal_offset_mm = 0.8;
  std::uint64_t seed = 2007;

  /// kInvalidArgument for an angle above 5°, an offset above 10 mm, a |d| above 5 mm.
  Status validate() const noexcept;
};

struct MountedTools {
  Pose T_N_L;  ///< the laser tool as mounted (its origin the YAG focus)
  Pose T_N_S;  ///< the sensor tool as mounted
  double focal_offset_mm = 0.0;
  /// The pilot frame T_N_P = T_N_L · Trans(0, 0, −d).
  Pose T_N_P() const noexcept { return T_N_L * Pose::translation(0.0, 0.0, -focal_offset_mm); }
};

/// The nominal tools as the deviations mount them; the same seed gives the same tools.
MountedTools mountTools(const Pose& T_N_L_nominal, const Pose& T_N_S_nominal, const ToolMountDeviations& deviations);

}  // namespace rlw

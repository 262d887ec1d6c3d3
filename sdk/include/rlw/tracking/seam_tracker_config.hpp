// rlw/tracking/seam_tracker_config.hpp — SeamTrackerConfig: every threshold and parameter of the
// thesis' real-time seam tracker (6.6.2–6.6.4, tables 6.1 and 6.2), each with the thesis' value as
// its default.
#pragma once

#include <cstddef>

#include "rlw/core/result.hpp"
#include "rlw/motion/equipment.hpp"
#include "rlw/motion/motion_descriptor.hpp"
#include "rlw/seam/sphere_intersection.hpp"

namespace rlw {

struct SeamTrackerConfig {
  /// A location closer than this to the previous accepted one is not added (6.6.2: "typically
  /// 0.2 mm"; table 6.1's "seam location distance").
  double min_spacing_mm = 0.2;
  /// Raw and filtered seam locations farther than this from the nominal trajectory are not added
  /// (6.6.2: 3 mm).
  double max_nominal_deviation_mm = 3.0;
  /// Filtered locations go to the Tool Trajectory Buffer no closer than this to the previous one
  /// (table 6.2's "add location distance": 10 mm for the line, 3 mm for the curved sine).
  double add_distance_mm = 3.0;
  /// Order n of the position filter (eq. 6.43; table 6.1: 2).
  int fit_order = 2;
  /// The filter uses m + 1 locations, m/2 on either side (table 6.1: m = 32). Even, ≥ 2.
  int fit_points = 32;
  /// The intersection of the look-ahead sphere with the nominal trajectory (eq. 6.36–6.38): ε is
  /// the thesis' 0.1 mm.
  SphereQuery intersection{};
  /// Capacity of the Seam Trajectory Buffer (locations accepted and not yet filtered away; at least
  /// fit_points + 2) and of the list of path points not yet taken.
  std::size_t seam_buffer_capacity = 256;
  std::size_t path_point_capacity = 256;
  /// The bounds and the equipment every path point carries: the weld speed (table 6.2: 100 mm/s
  /// on the line, 50 on the curved sine) and the laser on.
  MotionDescriptor weld_motion{50.0, 1000.0, 1000.0, 1.0471975511965976, 10.471975511965976, 10.471975511965976};
  Equipment weld_equipment{true, 2000.0, false, false};

  /// kInvalidArgument naming the first value out of range.
  Status validate() const noexcept;
};

}  // namespace rlw

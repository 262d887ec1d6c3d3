// rlw/calibration/laser_tool_object.hpp — LaserToolObject: the geometry of the laser tool
// calibration object (thesis 4.2.2, figure 4.4) and of the laser part of the combined object
// (4.4.1, figure 4.30), in its frame R (docs/calibration.md, "The objects").
//
// R has its origin at the pinhole (with a light behind it) and z_R along the outward surface
// normal; the three surfaces lie in the plane z_R = 0: a black surface with the pinhole, a round
// mirror, and a plate of black anodised aluminium on which spot welds stay. The combined object
// adds a line source along x_R, thinner than the (then larger) light spot (4.4.1–4.4.2).
#pragma once

#include <Eigen/Core>

namespace rlw {

struct LaserToolObject {
  /// The light behind the pinhole: radius of the bright disk it shows, mm.
  double pinhole_radius_mm = 0.1;
  /// The mirror: a disk in the plane z_R = 0.
  Eigen::Vector2d mirror_centre_mm{-20.0, 0.0};
  double mirror_radius_mm = 8.0;
  /// The anodised plate: a rectangle in the plane z_R = 0.
  Eigen::Vector2d plate_min_mm{12.0, -8.0};
  Eigen::Vector2d plate_max_mm{36.0, 8.0};
  /// The line source of the combined object, along +x_R from line_start_mm; length 0: none.
  double line_start_mm = 0.0;
  double line_length_mm = 0.0;
  double line_width_mm = 0.0;

  /// The laser tool calibration object of 4.2.2.
  static LaserToolObject laserTool() noexcept { return {}; }
  /// The laser part of the combined object of 4.4.1: a spot of 0.4 mm and a 0.1 mm line from 1 mm
  /// to 5 mm along x_R ("the diameter of the spot has been purposely made somewhat larger than the
  /// thickness of the line").
  static LaserToolObject combined() noexcept {
    LaserToolObject o;
    o.pinhole_radius_mm = 0.2;
    o.line_start_mm = 1.0;
    o.line_length_mm = 4.0;
    o.line_width_mm = 0.1;
    return o;
  }
  bool hasLine() const noexcept { return line_length_mm > 0.0; }
};

}  // namespace rlw

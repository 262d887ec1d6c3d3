// rlw/calibration/combined_object.hpp — CombinedObject: the combined laser and sensor calibration
// object of thesis 4.4.1 (figure 4.30): the laser tool object (mirror, light spot, plate) extended
// with a line source along x_R, and the two-edge sensor object mounted on it at T_R_E, which is
// known from the object's geometry (4.4.3: the thesis' object had T_R_E = [45, 0, 3 mm, 0, 0, 0]).
//
// RLW's object puts E 49.5 mm along x_R and 3 mm above the surface, so that with the thesis' tools
// (the sensor 55 mm ahead of the laser along x_L, at the same height) the laser plane crosses the
// object at x_E ≈ 5.5 mm within the height range while the pilot is focused on the spot.
#pragma once

#include "rlw/calibration/laser_tool_object.hpp"
#include "rlw/calibration/two_edge_object.hpp"
#include "rlw/geometry/pose.hpp"

namespace rlw {

struct CombinedObject {
  LaserToolObject surface = LaserToolObject::combined();
  Pose T_R_E = Pose::translation(49.5, 0.0, 3.0);
  TwoEdgeObject sensor_object;
};

}  // namespace rlw

// rlw/conformance/location_passes.hpp — where the desired path passes each location of the Tool
// Trajectory Buffer (thesis 6.3: "a list of locations ... that the robot tool T has to pass
// through"), and the figure that it passes within 1 µm.
//
// Method (docs/conformance.md): the tool positions of the desired joints by the nominal DGM at
// every sample; between two samples the Catmull-Rom cubic through them and their neighbours
// (CubicSegment::catmullRom), exact for quadratic motion and within 0.002 T_s² Δa of the path for an
// acceleration jump Δa inside the period (0.03 µm for 1 m/s² at 4 ms). For each location in turn,
// the sample nearest to it from the previous location's pass on, then the closest point of the
// cubics on either side by golden-section search.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "rlw/conformance/figure.hpp"
#include "rlw/conformance/motion_record.hpp"

namespace rlw::conformance {

struct LocationPass {
  std::size_t location = 0;  ///< index in MotionRecord::points
  double distance_mm = 0.0;  ///< closest approach of the desired tool position
  double t_ns = 0.0;         ///< controller time of the closest approach (between samples)
};

/// One pass per location, in order.
std::vector<LocationPass> locationPasses(const MotionRecord& record);

/// "max_location_miss_um": the largest closest approach, against 1 µm.
Figure locationMiss(const MotionRecord& record, std::span<const LocationPass> passes);

}  // namespace rlw::conformance

// rlw/calibration/focus_normal_scan.hpp — FocusNormalScan: the settings of step 2 of the laser tool
// calibration (thesis 4.2.3, 4.2.4: a coarse scan of 10 mm taking the smallest spot — RLW moves it
// to the vertex of the parabola through it and its two neighbours — then fine scans of 2 mm with a
// third-order fit, repeated until the corrections are insignificant), shared by the combined
// procedure's alignment (4.4.1, conditions 1 and 3).
#pragma once

#include "rlw/core/result.hpp"
#include "rlw/core/units.hpp"

namespace rlw {

struct FocusNormalScan {
  double coarse_half_range_mm = 5.0;  ///< the first scan: Δz in [−5, 5] mm ...
  double coarse_step_mm = 1.0;        ///< ... every 1 mm
  double fine_half_range_mm = 1.0;    ///< then Δz in [−1, 1] mm ...
  double fine_step_mm = 0.2;          ///< ... every 0.2 mm
  int max_iterations = 6;             ///< scans in all (the coarse one included)
  double focus_threshold_mm = 0.005;  ///< converged when the focus correction ...
  double normal_threshold_rad = degToRad(0.005);  ///< ... and the normal correction are below these
  /// The reflection's drift per mm of height per radian of mirror tilt: −2 for a telecentric camera
  /// (rlw/calibration/focus_normal_fit.hpp).
  double drift_per_tilt = -2.0;
  /// Gray level at and above which a pixel belongs to the pilot's reflection.
  int spot_threshold = 60;

  Status validate() const noexcept;
};

}  // namespace rlw

// rlw/tracking/tracking_cell_conditions.hpp — TrackingCellConditions: what a seam tracking check
// asks of a fresh tracking cell (thesis 6.6.6; docs/conformance.md, "Cell.Tracking"): the test seam,
// the arm's geometric errors, the IGM correction, faults on the result packets. The one definition
// the conformance suite, the emulator's test cell and the wire protocol's test-cell controls share.
#pragma once

#include "rlw/kinematics/actual_robot_model.hpp"
#include "rlw/seam/standard_seam.hpp"

namespace rlw {

struct TrackingCellConditions {
  /// The test seam: line or curved sine (thesis 6.6.6); the cell places it, a few millimetres off
  /// the nominal trajectory it gives in the job.
  StandardSeam seam = StandardSeam::kCurvedSine;
  /// The arm's geometric errors (an emulator sets them; a real arm has its own: kUnsupported for
  /// anything but kNominal, which then means "as it is").
  ActualModelKind robot_errors = ActualModelKind::kNominal;
  /// The controller's first-order IGM correction with an identified model (thesis 7.2).
  bool compensate = false;
  /// Result packets reordered and lost on the way back, each in [0, 1).
  double reorder_fraction = 0.0;
  double loss_fraction = 0.0;
};

}  // namespace rlw

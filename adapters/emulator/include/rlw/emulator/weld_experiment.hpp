// rlw/emulator/weld_experiment.hpp — the emulated weld end to end, what the whole SDK is for: the
// head's tools mounted off their nominal on a robot whose geometry differs from the controller's
// model, the tools calibrated on that robot (the laser tool, thesis 4.2, then the combined laser–
// sensor transform, 4.4), and the product's seam taught or tracked in real time and welded with the
// calibrated tools (6.6), scored by where the laser really fired against the true seam
// (docs/tracking.md, "The emulated weld").
//
// One robot throughout: the calibration cell and the welding cell share the actual model (kind and
// seed) and the tools' mounting. The host welds with T_N_L as the laser tool calibration found it
// and T_N_S = T_N_L · T_L_S from the combined calibration (eq. 4.2); with `calibrate` false it
// welds with the nominal tools instead, to show what the calibration is worth.
#pragma once

#include <functional>
#include <optional>
#include <string_view>

#include "rlw/core/result.hpp"
#include "rlw/emulator/calibration_experiment.hpp"
#include "rlw/emulator/tool_mounting.hpp"
#include "rlw/emulator/tracking_experiment.hpp"

namespace rlw {

struct WeldExperiment {
  /// The seam, the mode, the robot errors, the seed and the tracker (the tools are set by the run).
  TrackingExperiment tracking = defaultTracking();
  /// How the tools really sit on the flange (thesis-sized by default: 0.5°, 1.5 mm).
  ToolMountDeviations mounting;
  /// Calibrate the tools first (true), or weld with the nominal ones.
  bool calibrate = true;

  /// The README's job: real-time tracking of the curved sine on the robot with encoder offsets.
  static TrackingExperiment defaultTracking();
};

struct WeldExperimentResult {
  /// The combined calibration and the laser tool calibration it started from; empty when the run
  /// welded with the nominal tools.
  std::optional<CalibrationRun> calibration;
  MountedTools mounted;  ///< the truth
  Pose T_N_L_used;       ///< the tools the host welded with
  Pose T_N_S_used;
  TrackingExperimentResult weld;
};

/// Calibrates (unless told not to) and welds. Errors: kInvalidArgument for a configuration that does
/// not validate; kInconclusive when a calibration did not converge (its error says which step and
/// why); the tracking run's errors as runTrackingExperiment gives them.
Result<WeldExperimentResult> runWeldExperiment(const WeldExperiment& experiment,
                                               const std::function<void(std::string_view)>& progress = {});

}  // namespace rlw

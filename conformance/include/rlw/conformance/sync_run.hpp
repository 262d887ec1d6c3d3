// rlw/conformance/sync_run.hpp — SyncRun: one sine experiment of thesis 6.5.2 on a cell under
// test, as the Cell.Sync checks run it: the sensor moved over the seam and left to rest, the
// experiment (runSineExperiment), its analysis (analyseSineExperiment) — the delay ΔT by the MSE
// minimum of eq. 6.28–6.29 and the residual of the synchronised seam (eq. 6.26–6.27, 6.1).
//
// Triggered, ΔT is searched in [0, 20] ms. Free-running, the results carry their arrival time
// only, which follows the image, so the offset sought is negative: it is searched in [−30, 10] ms,
// the best constant a host without triggers could subtract from the arrival time.
#pragma once

#include <string>

#include "rlw/conformance/cell_under_test.hpp"
#include "rlw/core/result.hpp"
#include "rlw/interfaces/i_sensor.hpp"
#include "rlw/interfaces/robot_info.hpp"
#include "rlw/sync/sine_experiment.hpp"

namespace rlw::conformance {

struct SyncRun {
  std::string name;  ///< for the figures' `where`: "1.5 Hz, 2 mm, triggered"
  RobotInfo robot;
  SensorInfo sensor;
  SineExperimentSettings settings;
  SineExperimentRecord record;
  SineExperimentAnalysis analysis;
};

/// The settings of the thesis' experiment, 2 mm at 1.5 Hz along y_S for 6 periods, 200 triggers
/// a second (the sensor's frame rate), in a mode, with the delay search of that mode.
SineExperimentSettings syncSettings(SensorMode mode);

/// Powers the robot, moves the sensor tool (ToolMovej, half speed) to cell.T_B_S_start, waits
/// until it has rested there for 0.25 s, then runs and analyses the experiment. The errors of the
/// calls, with what was being done.
Result<SyncRun> runSync(const CellUnderTest& cell, const SineExperimentSettings& settings);

}  // namespace rlw::conformance

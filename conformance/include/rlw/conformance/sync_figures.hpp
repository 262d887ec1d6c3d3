// rlw/conformance/sync_figures.hpp — the figures of the profile Cell.Sync (thesis 6.5): the delay
// ΔT found against the truth, the residual of the synchronised seam, the pairing of each result
// with its trigger (docs/errata.md, section 6.5: by index, never by arrival; a lost result is dropped,
// never paired with the wrong joints), the accounting of lost and dropped results, and what
// free-running costs; and the residual as a series, for the report's plots. docs/conformance.md ("Cell.Sync") gives the reasons for the thresholds.
#pragma once

#include <cstddef>

#include "rlw/conformance/cell_under_test.hpp"
#include "rlw/conformance/figure.hpp"
#include "rlw/conformance/series.hpp"
#include "rlw/conformance/sync_run.hpp"

namespace rlw::conformance {

/// The delay found must be this close to the truth (ms).
inline constexpr double kDelayToleranceMs = 0.1;
/// The synchronised residual at 1.5 Hz, 2 mm: the thesis found about 30 µm (fig. 6.15) and calls
/// 40 µm the accuracy laser welding needs (6.5.2, the 5 Hz case).
inline constexpr double kResidualMaxUm = 40.0;
/// Free-running must be clearly worse than triggered: the triggered residual at most this
/// fraction of the free-running one (a sensor that ignored its triggers would come out near 1).
inline constexpr double kTriggeredOverFreeRunningMax = 0.5;

/// "estimated_delay_ms": ΔT at the MSE minimum (for information).
Figure estimatedDelay(const SyncRun& run);
/// "delay_error_ms": |ΔT − ΔT_true|, against kDelayToleranceMs.
Figure delayError(const SyncRun& run, Nanoseconds true_delay_ns);
/// "residual_max_um": the largest |e_i| of the synchronised seam, against kResidualMaxUm.
Figure residualMax(const SyncRun& run);
/// "residual_rms_um": its root mean square (for information).
Figure residualRms(const SyncRun& run);
/// e_i of every placed result against its time t_S since the first one's, labelled with the
/// sensor's mode ("triggered", "free-running"): the plot "synchronised residual".
Series residualSeries(const SyncRun& run);

/// Each delivered onsheet result against the acquisition its index names.
struct PairingFigures {
  /// "max_acquisition_time_error_ms": the largest |t_T,i + ΔT − t_acq,i|, against half the
  /// trigger period: a result placed at its own acquisition, not a neighbour's.
  Figure time_error;
  /// "max_feature_error_um": the largest |s_y,i − s_y,i^ideal|, against the sensor's noise plus
  /// half its quantisation step of s_y (table 3.1) plus 0.5 µm: a result that is the measurement
  /// of that acquisition and no other.
  Figure feature_error;
  /// "mispaired_results": results beyond either bound, or whose index names no acquisition,
  /// against 0.
  Figure mispaired;
};

/// Needs truth.acquisition.
PairingFigures pairingFigures(const SyncRun& run, const CellTruth& truth);

/// "unaccounted_results": |results − placed − dropped|, against 0: every result is placed or
/// dropped with a reason.
Figure unaccountedResults(const SyncRun& run);
/// "results_lost": triggers sent minus results received (for information).
Figure resultsLost(const SyncRun& run);
/// "results_lost_miscount": |triggers − results − lost|, `lost_during_run` the results the cell
/// says it lost during the run (truth.results_lost after it minus before it), against 0.
Figure resultsLostMiscount(const SyncRun& run, std::size_t lost_during_run);

/// "triggered_over_free_running_residual": the triggered residual max over the free-running one,
/// against kTriggeredOverFreeRunningMax.
Figure freeRunningCost(const SyncRun& triggered, const SyncRun& free_running);

}  // namespace rlw::conformance

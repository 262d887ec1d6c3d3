// rlw/conformance/cell_sync_checks.hpp — the checks of the profile Cell.Sync (thesis 6.5.1–6.5.2:
// robot–sensor synchronisation and the measurement of its delay), as plain functions of a cell
// factory: each makes a fresh cell under the conditions it needs, runs the sine experiment of 6.5.2
// (sync_run.hpp) and returns its figures (sync_figures.hpp) with any problem. The googletest suite
// CellSync (cell_sync_suite.hpp) runs one per test; docs/conformance.md defines every figure and
// threshold.
//
// A cell that cannot make a condition (kUnsupported from the factory, or from the sensor for the
// free-running mode) leaves the check not verified with the reason; so does a check that needs the
// truth and has none, after reporting its figures. DelayRepeatable, SynchronisedResidual,
// ResultsAccountedFor and FreeRunningIsWorse need no truth: a real cell's certificate has them.
#pragma once

#include <array>

#include "rlw/conformance/cell_under_test.hpp"
#include "rlw/conformance/check_outcome.hpp"

namespace rlw::conformance {

/// The other true delay a cell must be found to have (ms): well away from the default 4.9 ms.
inline constexpr double kOtherDelayMs = 7.3;
/// The fraction of results lost in the loss check.
inline constexpr double kLossFraction = 0.05;
/// The frequencies of the repeatability check's runs (2 mm each; the thesis' experiment is 1.5 Hz).
inline constexpr std::array<double, 3> kRepeatFrequenciesHz = {1.0, 1.5, 2.0};
/// How far the delays found in those runs may spread (ms): twice the accuracy the delay must be
/// found to (kDelayToleranceMs). A delay that moves more with the motion is not one constant that
/// synchronisation can subtract.
inline constexpr double kDelaySpreadMs = 0.2;

/// The cell's own timing, 1.5 Hz, 2 mm: ΔT within kDelayToleranceMs of the truth.
CheckOutcome checkFindsTheDelay(const CellFactory& make);
/// The cell's own timing, 1.5 Hz, 2 mm: the residual synchronised with the estimated ΔT.
CheckOutcome checkSynchronisedResidual(const CellFactory& make);
/// A cell set up for ΔT = kOtherDelayMs: that delay is found, and the residual holds.
CheckOutcome checkFindsAnotherDelay(const CellFactory& make);
/// A cell losing kLossFraction of its results: every result placed at its own acquisition (or
/// dropped with a reason), the loss counted, the delay and the residual unharmed. Not verified
/// without truth.acquisition (no pairing can be checked).
CheckOutcome checkLostResultsNotMispaired(const CellFactory& make);
/// Needs no truth: a fresh cell from the factory per run, at each of kRepeatFrequenciesHz; the
/// delays found spread by at most kDelaySpreadMs.
CheckOutcome checkDelayRepeatable(const CellFactory& make);
/// Needs no truth: the cell's own timing; every result placed or dropped with a reason, none naming
/// a trigger twice or a trigger that was not sent, the loss reported.
CheckOutcome checkResultsAccountedFor(const CellFactory& make);
/// The same experiment free-running, results stamped with their arrival: clearly worse.
CheckOutcome checkFreeRunningIsWorse(const CellFactory& make);

}  // namespace rlw::conformance

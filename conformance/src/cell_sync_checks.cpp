// cell_sync_checks.cpp — the checks of the profile Cell.Sync (rlw/conformance/cell_sync_checks.hpp;
// definitions in docs/conformance.md).
#include "rlw/conformance/cell_sync_checks.hpp"

#include <cstdint>
#include <cstdlib>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_set>

#include <fmt/format.h>

#include "rlw/conformance/sync_figures.hpp"
#include "rlw/conformance/sync_run.hpp"

namespace rlw::conformance {
namespace {

// A fresh cell under the conditions; nullopt after recording why not (a skip for kUnsupported, a
// problem otherwise).
std::optional<CellUnderTest> makeCell(const CellFactory& make, const CellConditions& conditions,
                                      std::string_view what, CheckOutcome& outcome) {
  Result<CellUnderTest> cell = make(conditions);
  if (cell.ok()) return std::move(*cell);
  if (cell.error().kind() == ErrorKind::kUnsupported) {
    outcome.skipped = fmt::format("not verified: the cell cannot make {}: {}", what, cell.error().message());
  } else {
    outcome.problems.push_back(
        fmt::format("the cell factory failed for {}: {}", what, cell.error().describe()));
  }
  return std::nullopt;
}

std::optional<SyncRun> runOrReport(const CellUnderTest& cell, const SineExperimentSettings& settings,
                                   CheckOutcome& outcome) {
  Result<SyncRun> run = runSync(cell, settings);
  if (run.ok()) return std::move(*run);
  if (settings.sensor_mode == SensorMode::kFreeRunning && run.error().kind() == ErrorKind::kUnsupported) {
    outcome.skipped = fmt::format("not verified: the sensor does not run free: {}", run.error().message());
  } else {
    outcome.problems.push_back(run.error().describe());
  }
  return std::nullopt;
}

std::optional<SyncRun> runOrReport(const CellUnderTest& cell, SensorMode mode, CheckOutcome& outcome) {
  return runOrReport(cell, syncSettings(mode), outcome);
}

void addDelay(CheckOutcome& o, const SyncRun& run, std::optional<Nanoseconds> true_delay_ns) {
  o.add(estimatedDelay(run));
  if (true_delay_ns) {
    o.add({"true_delay_ms", nsToMilliseconds(*true_delay_ns), std::nullopt, run.name});
    o.add(delayError(run, *true_delay_ns));
  }
}

void addResidual(CheckOutcome& o, const SyncRun& run) {
  o.add(residualMax(run));
  o.add(residualRms(run));
}

}  // namespace

CheckOutcome checkFindsTheDelay(const CellFactory& make) {
  CheckOutcome o;
  const std::optional<CellUnderTest> cell = makeCell(make, {}, "its own timing", o);
  if (!cell) return o;
  const std::optional<SyncRun> run = runOrReport(*cell, SensorMode::kTriggered, o);
  if (!run) return o;
  addDelay(o, *run, cell->truth.delay_ns);
  if (!cell->truth.delay_ns) {
    o.skipped =
        "not verified: the cell does not know its true delay (an emulator or a reference measurement "
        "does): the "
        "estimated delay is reported, not checked";
  }
  return o;
}

CheckOutcome checkSynchronisedResidual(const CellFactory& make) {
  CheckOutcome o;
  const std::optional<CellUnderTest> cell = makeCell(make, {}, "its own timing", o);
  if (!cell) return o;
  const std::optional<SyncRun> run = runOrReport(*cell, SensorMode::kTriggered, o);
  if (!run) return o;
  o.add(estimatedDelay(*run));
  addResidual(o, *run);
  o.addSeries(residualSeries(*run));
  return o;
}

CheckOutcome checkFindsAnotherDelay(const CellFactory& make) {
  CheckOutcome o;
  CellConditions conditions;
  conditions.delay_ms = kOtherDelayMs;
  const std::optional<CellUnderTest> cell =
      makeCell(make, conditions, fmt::format("a delay of {} ms", kOtherDelayMs), o);
  if (!cell) return o;
  const Nanoseconds asked_ns = millisecondsToNs(kOtherDelayMs);
  // The cell promised the delay asked for; its own truth, where it has one, must agree.
  if (cell->truth.delay_ns && std::abs(*cell->truth.delay_ns - asked_ns) > 1000) {
    o.problems.push_back(
        fmt::format("the cell was asked for a delay of {} ms and says its true delay is {:.4f} ms",
                    kOtherDelayMs, nsToMilliseconds(*cell->truth.delay_ns)));
  }
  const std::optional<SyncRun> run = runOrReport(*cell, SensorMode::kTriggered, o);
  if (!run) return o;
  addDelay(o, *run, cell->truth.delay_ns.value_or(asked_ns));
  addResidual(o, *run);
  return o;
}

CheckOutcome checkLostResultsNotMispaired(const CellFactory& make) {
  CheckOutcome o;
  CellConditions conditions;
  conditions.loss_fraction = kLossFraction;
  const std::optional<CellUnderTest> cell =
      makeCell(make, conditions, fmt::format("a loss of {:g} % of the results", 100.0 * kLossFraction), o);
  if (!cell) return o;
  const CellTruth& truth = cell->truth;
  const std::size_t lost_before = truth.results_lost ? truth.results_lost() : 0;
  const std::optional<SyncRun> run = runOrReport(*cell, SensorMode::kTriggered, o);
  if (!run) return o;
  o.add(unaccountedResults(*run));
  o.add(resultsLost(*run));
  if (truth.results_lost) o.add(resultsLostMiscount(*run, truth.results_lost() - lost_before));
  if (truth.acquisition) {
    const PairingFigures pairing = pairingFigures(*run, truth);
    o.add(pairing.mispaired);
    o.add(pairing.time_error);
    o.add(pairing.feature_error);
  } else {
    o.skipped =
        "not verified: the cell does not know which acquisition each result came from (an emulator "
        "does), so no pairing can be checked; the accounting is reported (ResultsAccountedFor checks it "
        "on any cell)";
  }
  if (run->record.triggers.size() <= run->record.results.size()) {
    o.problems.push_back(
        fmt::format("{} triggers brought {} results: the cell lost none, so the loss was not tested",
                    run->record.triggers.size(), run->record.results.size()));
  }
  addDelay(o, *run, truth.delay_ns);
  addResidual(o, *run);
  return o;
}

CheckOutcome checkDelayRepeatable(const CellFactory& make) {
  CheckOutcome o;
  double low_ms = 0.0;
  double high_ms = 0.0;
  std::string low_where;
  std::string high_where;
  for (std::size_t i = 0; i < kRepeatFrequenciesHz.size(); ++i) {
    const std::optional<CellUnderTest> cell = makeCell(make, {}, "its own timing", o);
    if (!cell) return o;
    SineExperimentSettings settings = syncSettings(SensorMode::kTriggered);
    settings.move.frequency_hz = kRepeatFrequenciesHz[i];
    const std::optional<SyncRun> run = runOrReport(*cell, settings, o);
    if (!run) return o;
    Figure delay = estimatedDelay(*run);
    delay.name = fmt::format("estimated_delay_run{}_ms", i + 1);
    const double ms = delay.value;
    o.add(std::move(delay));
    if (i == 0 || ms < low_ms) {
      low_ms = ms;
      low_where = run->name;
    }
    if (i == 0 || ms > high_ms) {
      high_ms = ms;
      high_where = run->name;
    }
  }
  o.add({"delay_spread_ms", high_ms - low_ms, kDelaySpreadMs,
         fmt::format("{:.4f} ms at {} against {:.4f} ms at {}", high_ms, high_where, low_ms, low_where)});
  return o;
}

CheckOutcome checkResultsAccountedFor(const CellFactory& make) {
  CheckOutcome o;
  const std::optional<CellUnderTest> cell = makeCell(make, {}, "its own timing", o);
  if (!cell) return o;
  const std::optional<SyncRun> run = runOrReport(*cell, SensorMode::kTriggered, o);
  if (!run) return o;
  o.add(unaccountedResults(*run));
  o.add(resultsLost(*run));
  // Every result names a trigger that was sent, and no trigger is named twice: what the
  // synchroniser drops as a duplicate or an unknown index is the cell's fault, not an accounting.
  std::unordered_set<std::uint64_t> sent;
  for (const TriggerEvent& t : run->record.triggers) sent.insert(t.index);
  std::unordered_set<std::uint64_t> seen;
  std::size_t repeated = 0;
  std::size_t unknown = 0;
  for (const SensorResult& r : run->record.results) {
    if (!seen.insert(r.trigger_index).second) ++repeated;
    if (sent.count(r.trigger_index) == 0) ++unknown;
  }
  o.add({"repeated_results", static_cast<double>(repeated), 0.0, run->name});
  o.add({"results_of_no_trigger", static_cast<double>(unknown), 0.0, run->name});
  o.add({"results", static_cast<double>(run->record.results.size()), std::nullopt, run->name});
  o.add({"triggers", static_cast<double>(run->record.triggers.size()), std::nullopt, run->name});
  return o;
}

CheckOutcome checkFreeRunningIsWorse(const CellFactory& make) {
  CheckOutcome o;
  const std::optional<CellUnderTest> cell = makeCell(make, {}, "its own timing", o);
  if (!cell) return o;
  const std::optional<SyncRun> triggered = runOrReport(*cell, SensorMode::kTriggered, o);
  if (!triggered) return o;
  const std::optional<SyncRun> free_running = runOrReport(*cell, SensorMode::kFreeRunning, o);
  if (!free_running) return o;
  o.add(residualMax(*triggered));
  o.add({"free_running_residual_max_um", free_running->analysis.residual_max_um, std::nullopt,
         residualMax(*free_running).where});
  o.add({"free_running_residual_rms_um", free_running->analysis.residual_rms_um, std::nullopt,
         free_running->name});
  o.add(freeRunningCost(*triggered, *free_running));
  o.addSeries(residualSeries(*triggered));
  o.addSeries(residualSeries(*free_running));
  return o;
}

}  // namespace rlw::conformance

// sync_figures.cpp — the figures of the profile Cell.Sync (rlw/conformance/sync_figures.hpp).
#include "rlw/conformance/sync_figures.hpp"

#include <cmath>
#include <cstdint>
#include <optional>
#include <unordered_map>
#include <vector>

#include <fmt/format.h>

namespace rlw::conformance {
namespace {

// The time a result is stamped with: its trigger's (triggered) or its arrival (free-running).
std::unordered_map<std::uint64_t, Nanoseconds> triggerTimes(const SyncRun& run) {
  std::unordered_map<std::uint64_t, Nanoseconds> times;
  for (const TriggerEvent& t : run.record.triggers) times.emplace(t.index, t.t_ns);
  return times;
}

Nanoseconds firstTime(const SyncRun& run) {
  return run.record.joints.empty() ? 0 : run.record.joints.front().t_ns;
}

}  // namespace

Figure estimatedDelay(const SyncRun& run) {
  return {"estimated_delay_ms", nsToMilliseconds(run.analysis.delay.delay_ns), std::nullopt,
          fmt::format("{}; MSE minimum on the grid at {:.1f} ms", run.name,
                      nsToMilliseconds(run.analysis.delay.grid_delay_ns))};
}

Figure delayError(const SyncRun& run, Nanoseconds true_delay_ns) {
  const double found = nsToMilliseconds(run.analysis.delay.delay_ns);
  const double truth = nsToMilliseconds(true_delay_ns);
  return {"delay_error_ms", std::abs(found - truth), kDelayToleranceMs,
          fmt::format("{}: {:.3f} ms found, {:.3f} ms true", run.name, found, truth)};
}

Figure residualMax(const SyncRun& run) {
  const TimedValue* worst = nullptr;
  for (const TimedValue& e : run.analysis.residual_um) {
    if (worst == nullptr || std::abs(e.value) > std::abs(worst->value)) worst = &e;
  }
  const std::string where = worst == nullptr
                                ? run.name
                                : fmt::format("{}, ΔT {:.3f} ms; at t = {:.3f} s of {} results placed",
                                              run.name, nsToMilliseconds(run.analysis.delay.delay_ns),
                                              nsToSeconds(worst->t_ns - firstTime(run)), run.analysis.placed);
  return {"residual_max_um", run.analysis.residual_max_um, kResidualMaxUm, where};
}

Figure residualRms(const SyncRun& run) {
  return {"residual_rms_um", run.analysis.residual_rms_um, std::nullopt, run.name};
}

Series residualSeries(const SyncRun& run) {
  Series s{"synchronised residual",
           run.settings.sensor_mode == SensorMode::kTriggered ? "triggered" : "free-running",
           "time since the first result (s)",
           "residual e_i (um)",
           {},
           {},
           false};
  const std::vector<TimedValue>& e = run.analysis.residual_um;
  for (const TimedValue& v : e) {
    s.x.push_back(nsToSeconds(v.t_ns - e.front().t_ns));
    s.y.push_back(v.value);
  }
  return s;
}

PairingFigures pairingFigures(const SyncRun& run, const CellTruth& truth) {
  PairingFigures out;
  const double half_period_ms = 500.0 / run.settings.trigger_rate_hz;
  const LaserLineSensorSpec& spec = run.sensor.spec;
  const double feature_bound_um = 1000.0 * (spec.noise.sy_mm + 0.5 * spec.quantisation.sy_mm) + 0.5;
  out.time_error = {"max_acquisition_time_error_ms", 0.0, half_period_ms, run.name};
  out.feature_error = {"max_feature_error_um", 0.0, feature_bound_um, run.name};
  out.mispaired = {"mispaired_results", 0.0, 0.0, run.name};
  if (!truth.acquisition) return out;
  const bool triggered = run.settings.sensor_mode == SensorMode::kTriggered;
  const std::unordered_map<std::uint64_t, Nanoseconds> triggers = triggerTimes(run);
  const Nanoseconds delay_ns = run.analysis.delay.delay_ns;
  const Nanoseconds t0 = firstTime(run);
  std::size_t mispaired = 0;
  std::string first_mispaired;
  for (const SensorResult& r : run.record.results) {
    if (r.skipped || !r.features.onsheet) continue;
    Nanoseconds stamp = r.t_received_ns;
    if (triggered) {
      const auto it = triggers.find(r.trigger_index);
      if (it == triggers.end()) continue;  // never placed: dropped as an unknown trigger
      stamp = it->second;
    }
    const Nanoseconds t_sensor = stamp + delay_ns;
    const std::optional<KnownAcquisition> known = truth.acquisition(r.trigger_index);
    bool wrong = !known || !known->ideal_features.onsheet;
    if (known) {
      const double time_error_ms = std::abs(nsToMilliseconds(t_sensor - known->t_acquisition_ns));
      if (time_error_ms > out.time_error.value) {
        out.time_error.value = time_error_ms;
        out.time_error.where = fmt::format("{}: result {} placed at t = {:.4f} s, its image at {:.4f} s",
                                           run.name, r.trigger_index, nsToSeconds(t_sensor - t0),
                                           nsToSeconds(known->t_acquisition_ns - t0));
      }
      wrong = wrong || time_error_ms > half_period_ms;
      if (known->ideal_features.onsheet) {
        const double feature_error_um = 1000.0 * std::abs(r.features.sy_mm - known->ideal_features.sy_mm);
        if (feature_error_um > out.feature_error.value) {
          out.feature_error.value = feature_error_um;
          out.feature_error.where =
              fmt::format("{}: result {}: s_y {:.4f} mm, its image's {:.4f} mm", run.name, r.trigger_index,
                          r.features.sy_mm, known->ideal_features.sy_mm);
        }
        wrong = wrong || feature_error_um > feature_bound_um;
      }
    }
    if (wrong && mispaired++ == 0) {
      first_mispaired = known ? fmt::format("first: result {}", r.trigger_index)
                              : fmt::format("first: result {}, which names no image", r.trigger_index);
    }
  }
  out.mispaired.value = static_cast<double>(mispaired);
  if (mispaired > 0) out.mispaired.where = fmt::format("{}; {}", run.name, first_mispaired);
  return out;
}

Figure unaccountedResults(const SyncRun& run) {
  const SineExperimentAnalysis& a = run.analysis;
  const double unaccounted = std::abs(static_cast<double>(a.results) - static_cast<double>(a.placed) -
                                      static_cast<double>(a.dropped));
  return {"unaccounted_results", unaccounted, 0.0,
          fmt::format("{}: {} results, {} placed, {} dropped", run.name, a.results, a.placed, a.dropped)};
}

Figure resultsLost(const SyncRun& run) {
  const double lost =
      static_cast<double>(run.record.triggers.size()) - static_cast<double>(run.record.results.size());
  return {"results_lost", lost, std::nullopt,
          fmt::format("{}: {} triggers, {} results", run.name, run.record.triggers.size(),
                      run.record.results.size())};
}

Figure resultsLostMiscount(const SyncRun& run, std::size_t lost_during_run) {
  const double seen =
      static_cast<double>(run.record.triggers.size()) - static_cast<double>(run.record.results.size());
  return {"results_lost_miscount", std::abs(seen - static_cast<double>(lost_during_run)), 0.0,
          fmt::format("{}: {} triggers - {} results against {} lost by the cell", run.name,
                      run.record.triggers.size(), run.record.results.size(), lost_during_run)};
}

Figure freeRunningCost(const SyncRun& triggered, const SyncRun& free_running) {
  const double t = triggered.analysis.residual_max_um;
  const double f = free_running.analysis.residual_max_um;
  return {
      "triggered_over_free_running_residual", f > 0.0 ? t / f : std::nan(""), kTriggeredOverFreeRunningMax,
      fmt::format("residual max {:.1f} µm triggered, {:.1f} µm free-running (offset {:.3f} ms from arrival)",
                  t, f, nsToMilliseconds(free_running.analysis.delay.delay_ns))};
}

}  // namespace rlw::conformance

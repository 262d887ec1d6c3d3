// sync_cell.hpp — the emulated cell of `rlw sim sync` and `rlw sim sync-sweep` (thesis 6.5.2;
// docs/sync.md): its sensor timing and faults from the command line (--delay-ms, --jitter-ms,
// --loss, --seed), the sensor tool at rest over the middle of the scene's line seam, and the sine
// experiment's settings for a frequency.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>

#include "arguments.hpp"
#include "rlw/conformance/cell_under_test.hpp"
#include "rlw/conformance/sync_run.hpp"
#include "rlw/core/result.hpp"
#include "rlw/emulator/emulated_cell.hpp"

namespace rlw::cli {

struct SyncCellOptions {
  /// The mean delay ΔT, ms, set through the sensor's fixed latency; nullopt: the default 4.9 ms.
  std::optional<double> delay_ms;
  /// The peak-to-peak jitter of ΔT, ms: the jitter sources (network range, poll period, start
  /// jitter) scaled together to it, the mean kept; nullopt: the default 0.6 ms.
  std::optional<double> jitter_ms;
  /// The fraction of result packets lost, [0, 1).
  double loss_fraction = 0.0;
  std::uint64_t seed = 1;
};

/// Reads --delay-ms, --jitter-ms, --loss and --seed, those the command allows. kInvalidArgument
/// for a value that is no number or out of range (the message says what is allowed).
Result<SyncCellOptions> syncCellOptions(const Arguments& args);

/// The default timing with the jitter sources scaled by J / jitterMs() (all three ranges about
/// zero, so every source keeps its shape; the sensor clock's drift with the poll period, so that
/// its polls still slide through the trigger grid over a run) and the fixed latency set so that
/// meanDelayMs() is D (or stays the default's). kInvalidArgument when a value leaves the
/// emulator's ranges, naming it.
Result<EmulatedSensorTiming> syncTiming(const SyncCellOptions& options);

struct SyncCell {
  std::shared_ptr<EmulatedCell> cell;
  /// The cell through the interfaces, as the Cell.Sync checks see it; its truth from the cell.
  conformance::CellUnderTest under_test;
};

/// A fresh emulated RX90 cell (time_scale 0) with the options' timing, loss and seed.
Result<SyncCell> makeSyncCell(const SyncCellOptions& options);

/// The periods of the sine at a frequency: 4 s of it, at least 3 (6 at 1.5 Hz, as the thesis'
/// figure 6.12 shows).
int syncPeriods(double frequency_hz);

/// The settings of one experiment: the mode's defaults (conformance::syncSettings) with this
/// frequency, amplitude and syncPeriods(frequency).
SineExperimentSettings syncExperimentSettings(double frequency_hz, double amplitude_mm, SensorMode mode);

/// Nanoseconds as milliseconds for output, by division (4'900'000 ns prints as 4.9).
inline double outputMs(Nanoseconds ns) { return static_cast<double>(ns) / 1e6; }

/// The true ΔT of a run: triggered, the timing's mean delay; free-running, the mean over the
/// onsheet results of (image time − arrival time) from the cell's truth (negative).
double trueDelayMs(const SyncCell& cell, const conformance::SyncRun& run);

}  // namespace rlw::cli

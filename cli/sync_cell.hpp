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
#include "rlw/conformance/emulated_cell_under_test.hpp"
#include "rlw/conformance/sync_run.hpp"
#include "rlw/core/result.hpp"
#include "rlw/emulator/emulated_cell.hpp"

namespace rlw::cli {

/// The options the sync commands share, with their ranges and why (docs/cli.md, "Ranges").
inline constexpr OptionSpec kDelayOption =
    OptionSpec::number("delay-ms", "the sensor's mean delay from trigger to image, ms (default 4.9)")
        .within(Range::closed(2.1, 18.0), "ms",
                "at least half the 3.5 ms acquisition and the jitter sources' mean (more with --jitter-ms); at "
                "most what the 0-20 ms search finds with room for the jitter");
inline constexpr OptionSpec kJitterOption =
    OptionSpec::number("jitter-ms",
                       "its peak-to-peak jitter, ms: the jitter sources scaled, the mean kept (default 0.6)")
        .within(Range::closed(0.01, 3.0), "ms",
                "the sensor polls at most at 1 MHz; above 3 ms the sensor skips triggers and the mean delay of the "
                "rest is no longer the one set");
inline constexpr OptionSpec kLossOption =
    OptionSpec::number("loss", "the fraction of result packets lost")
        .within(Range::fromBelow(0.0, 1.0), "",
                "a fraction; when too few results are left the estimate says so and fails (exit 1)")
        .byDefault("0");
/// The range of a sine's frequency, for --freq-hz and --frequencies-hz.
inline constexpr Range kSineFrequencyRange = Range::closed(0.1, 20.0);
inline constexpr std::string_view kSineFrequencyWhy =
    "3 periods in at most 30 s of the cell's time; at 200 triggers a second at least 10 results a period";

struct SyncCellOptions {
  /// The mean delay ΔT, ms, set through the sensor's fixed latency; nullopt: the default 4.9 ms.
  std::optional<double> delay_ms;
  /// The peak-to-peak jitter of ΔT, ms: the jitter sources (network range, poll period, start
  /// jitter) scaled together to it, the mean kept; nullopt: the default 0.6 ms.
  std::optional<double> jitter_ms;
  /// The fraction of result packets lost, [0, 1).
  double loss_fraction = 0.0;
  std::uint64_t seed = 1;
  /// The triggers as UDP datagrams through a loopback socket (EmulatedCell::routeTriggers), not
  /// inside the cell (--trigger-path udp).
  bool trigger_udp = false;
  /// The cell follows the wall clock (time_scale 1, --time realtime), not lockstep.
  bool realtime = false;
};

/// --trigger-path cell|udp and --time lockstep|realtime (`rlw sim sync`).
Status checkTriggerPath(std::string_view name);
Status checkSyncTime(std::string_view name);
inline constexpr OptionSpec kTriggerPathOption =
    OptionSpec::text("trigger-path",
                     "cell: the trigger reaches the sensor inside the cell; udp: as a datagram through a loopback socket",
                     checkTriggerPath)
        .byDefault("cell");
inline constexpr OptionSpec kSyncTimeOption =
    OptionSpec::text("time", "lockstep (as fast as the machine goes) or realtime (the cell follows the wall clock)",
                     checkSyncTime)
        .byDefault("lockstep");

/// Reads --delay-ms, --jitter-ms, --loss and --seed (ranges checked by the option layer), and
/// --trigger-path and --time where the command has them.
SyncCellOptions syncCellOptions(const Arguments& args);

/// The default timing with the jitter sources scaled by J / jitterMs() (all three ranges about
/// zero, so every source keeps its shape; the sensor clock's drift with the poll period, so that
/// its polls still slide through the trigger grid over a run) and the fixed latency set so that
/// meanDelayMs() is D (or stays the default's). kInvalidArgument — a usage error: the two options
/// conflict — when the delay is too short for the jitter (the fixed latency would be negative) or
/// a value leaves the emulator's ranges, naming it.
Result<EmulatedSensorTiming> syncTiming(const SyncCellOptions& options);

struct SyncCell {
  /// The socket pair of --trigger-path udp (first: it outlives the cell that uses it); null
  /// otherwise.
  std::shared_ptr<void> trigger_link;
  std::shared_ptr<EmulatedCell> cell;
  /// The cell through the interfaces, as the Cell.Sync checks see it; its truth from the cell.
  conformance::CellUnderTest under_test;
};

/// A fresh emulated RX90 cell (time_scale 0, or 1 when realtime) with the options' timing, loss
/// and seed; with trigger_udp its triggers routed through a UDP socket pair on 127.0.0.1 (kIo when
/// none can be opened).
Result<SyncCell> makeSyncCell(const SyncCellOptions& options);

/// The periods of the sine at a frequency: 4 s of it, at least 3 (6 at 1.5 Hz, as the thesis'
/// figure 6.12 shows). For a frequency in kSineFrequencyRange: 3 to 80.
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

// trigger_link_output.hpp — the realised delay of the sensor's images (t_S − t_T from the truth,
// thesis 6.5.1: the ΔT the synchroniser must find) and what the triggers met on a real link
// (TriggerRouteCounters), as JSON: `rlw sim sync --trigger-path udp` and the sensor PC's half of
// `rlw serve --sensor-only` print them alike.
#pragma once

#include <span>

#include "json_writer.hpp"
#include "rlw/emulator/acquisition_truth.hpp"
#include "rlw/emulator/trigger_route_counters.hpp"

namespace rlw::cli {

/// "images", "realised_delay_ms", "realised_delay_sd_ms", "realised_jitter_ms" (peak to peak).
void writeRealisedDelay(JsonWriter& w, std::span<const AcquisitionTruth> images);
/// "trigger_link": {"sent", "received", "missing"}, and when `timed` the {mean_ms, sd_ms, min_ms,
/// max_ms} of the latency (t_T to the reading), the cycle's lateness and the link.
void writeTriggerLink(JsonWriter& w, const TriggerRouteCounters& c, bool timed);

}  // namespace rlw::cli

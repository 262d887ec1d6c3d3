// trigger_link_output.cpp — the realised delay and the trigger link as JSON (trigger_link_output.hpp).
#include "trigger_link_output.hpp"

#include <algorithm>
#include <cmath>
#include <string_view>

#include "sync_cell.hpp"

namespace rlw::cli {
namespace {

void writeSpread(JsonWriter& w, std::string_view name, const TriggerRouteCounters::Spread& s) {
  w.key(name).beginObject();
  w.key("mean_ms").value(s.mean_ns / 1e6);
  w.key("sd_ms").value(s.sd_ns / 1e6);
  w.key("min_ms").value(outputMs(s.min_ns));
  w.key("max_ms").value(outputMs(s.max_ns));
  w.endObject();
}

}  // namespace

void writeRealisedDelay(JsonWriter& w, std::span<const AcquisitionTruth> images) {
  double sum = 0.0;
  double sum_sq = 0.0;
  double lo = 0.0;
  double hi = 0.0;
  std::size_t n = 0;
  for (const AcquisitionTruth& a : images) {
    const double d = outputMs(a.t_acquisition_ns - a.t_trigger_ns);
    lo = n == 0 ? d : std::min(lo, d);
    hi = n == 0 ? d : std::max(hi, d);
    sum += d;
    sum_sq += d * d;
    ++n;
  }
  const double mean = n == 0 ? 0.0 : sum / static_cast<double>(n);
  w.key("images").value(static_cast<std::uint64_t>(n));
  w.key("realised_delay_ms").value(mean);
  w.key("realised_delay_sd_ms").value(n == 0 ? 0.0 : std::sqrt(std::max(0.0, sum_sq / static_cast<double>(n) - mean * mean)));
  w.key("realised_jitter_ms").value(hi - lo);
}

void writeTriggerLink(JsonWriter& w, const TriggerRouteCounters& c, bool timed) {
  w.key("trigger_link").beginObject();
  w.key("sent").value(c.sent);
  w.key("received").value(c.received);
  w.key("missing").value(c.missing);
  if (timed) {
    writeSpread(w, "latency", c.latency);
    writeSpread(w, "cycle_lateness", c.cycle_lateness);
    writeSpread(w, "link", c.link);
  }
  w.endObject();
}

}  // namespace rlw::cli

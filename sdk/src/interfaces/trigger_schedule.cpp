// trigger_schedule.cpp — validation of TriggerSchedule (rlw/interfaces/trigger_schedule.hpp).
#include "rlw/interfaces/trigger_schedule.hpp"

#include <cmath>

namespace rlw {

Status TriggerSchedule::validate() const noexcept {
  if (!(rate_hz >= kMinTriggerRateHz && rate_hz <= kMaxTriggerRateHz)) {
    return Error::format(ErrorKind::kInvalidArgument, "trigger rate {} Hz is out of range; allowed {} to {} Hz",
                         rate_hz, kMinTriggerRateHz, kMaxTriggerRateHz);
  }
  if (phase_ns < 0 || phase_ns > kMaxTriggerPhaseNs) {
    return Error::format(ErrorKind::kInvalidArgument, "trigger phase {} ns is out of range; allowed 0 to {} ns (an hour)",
                         phase_ns, kMaxTriggerPhaseNs);
  }
  return {};
}

}  // namespace rlw

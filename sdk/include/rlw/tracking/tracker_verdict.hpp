// rlw/tracking/tracker_verdict.hpp — TrackerVerdict: what a seam tracker did with one synchronised
// sensor result: the seam location accepted into the Seam Trajectory Buffer, or why not (thesis
// 6.6.2, the safety conditions).
#pragma once

#include <cstddef>
#include <string_view>

namespace rlw {

enum class TrackerVerdict {
  kAccepted,            ///< the seam location went into the Seam Trajectory Buffer
  kOffsheet,            ///< Onsheet false: the sensor saw no seam (an invalid measurement, 6.6.2)
  kTooClose,            ///< closer than the minimum spacing to the previous accepted location (0.2 mm)
  kTooFarFromNominal,   ///< farther than the allowed deviation from the nominal trajectory (3 mm)
  kOutOfOrder,          ///< older than the previous accepted one (trigger index or time), or behind it along the nominal
  kPastNominalEnd,      ///< the sensor has passed the end of the nominal trajectory: nothing more is added
  kBufferFull,          ///< the Seam Trajectory Buffer is full (the path points are not being taken)
  kNotTracking,         ///< the tracker has not begun, or has finished
};
inline constexpr std::size_t kTrackerVerdictCount = 8;

/// "accepted", "offsheet", "too_close", "too_far_from_nominal", "out_of_order", "past_nominal_end",
/// "buffer_full", "not_tracking".
std::string_view toString(TrackerVerdict verdict) noexcept;

}  // namespace rlw

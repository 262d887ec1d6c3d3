// rlw/tracking/i_seam_tracker.hpp — ISeamTracker: turns synchronised sensor results into seam
// locations and path points for the Tool Trajectory Buffer (thesis 6.3 fig. 6.3, "Smoothing &
// Orientation Correction"; 6.6).
//
// A tracker knows nothing of any adapter: the host feeds it the SeamObservations the Synchroniser
// places (rlw/sync/synchroniser.hpp) and appends the path points it gives out to IRobot's
// trajectory; the same object runs on the emulated cell and on a real one. It is an interface
// because others implement it (a sensor vendor's tracking, another filter); the conformance
// profile Cell.Tracking certifies any implementation on a cell, with ThesisSeamTracker (the
// thesis' algorithm) as the reference.
//
// Real-time contract: begin() may allocate; addObservation, finish, takePathPoints, counters and
// progress do not allocate, do a bounded amount of work and never throw.
#pragma once

#include <cstddef>
#include <span>
#include <string_view>

#include "rlw/core/result.hpp"
#include "rlw/motion/path_point.hpp"
#include "rlw/sync/synchroniser.hpp"
#include "rlw/tracking/tracker_counters.hpp"
#include "rlw/tracking/tracker_verdict.hpp"
#include "rlw/tracking/tracking_setup.hpp"

namespace rlw {

class ISeamTracker {
 public:
  virtual ~ISeamTracker() = default;

  /// A short name for reports ("thesis").
  virtual std::string_view name() const noexcept = 0;
  /// Starts a seam: forgets everything of the previous one. kInvalidArgument for a setup without a
  /// nominal trajectory or with tools that coincide where the tracker needs a look-ahead.
  virtual Status begin(const TrackingSetup& setup) = 0;
  /// One synchronised result, in the order the Synchroniser placed them. Says what was done with it.
  virtual TrackerVerdict addObservation(const SeamObservation& observation) noexcept = 0;
  /// No more observations will come (the sensor has passed the end, or the host ends the seam):
  /// the locations still held are filtered and given out.
  virtual void finish() noexcept = 0;
  /// Moves up to out.size() path points for the laser tool (T_F_L in the setup's frame), oldest
  /// first, into `out`; returns how many.
  virtual std::size_t takePathPoints(std::span<PathPoint> out) noexcept = 0;
  virtual TrackerCounters counters() const noexcept = 0;
  virtual TrackerProgress progress() const noexcept = 0;
};

}  // namespace rlw

// rlw/tracking/thesis_seam_tracker.hpp — ThesisSeamTracker: the real-time seam tracker of thesis
// 6.6, the reference implementation of ISeamTracker.
//
// For every synchronised observation, in this order (6.6.2–6.6.4):
//   1. the sensor's and the laser's place along the nominal trajectory (their nearest nominal
//      points); once the sensor has passed the nominal trajectory's end, nothing more is added and
//      the tracker finishes (6.6.2, step 2);
//   2. the safety conditions: Onsheet false → dropped (invalid measurements are ignored); older
//      than the previous accepted location (trigger index or t_S), or behind it along the nominal
//      trajectory → dropped; closer than min_spacing_mm (0.2 mm) to it → dropped; farther than
//      max_nominal_deviation_mm (3 mm) from the nominal trajectory → dropped;
//   3. with correct_orientation, the orientation correction of 6.6.3 (orientation_correction.hpp):
//      R^cor = R^uncor R^rel; within l of the nominal trajectory's end the last R^rel is kept, on a
//      nominal trajectory shorter than l none is applied;
//   4. the location enters the Seam Trajectory Buffer (a ring of seam_buffer_capacity).
// Filtering (6.6.4) runs as soon as a location has m/2 successors: its position is the value at
// its own parameter of the least-squares polynomial of order n through the m + 1 locations
// centred on it (eq. 6.43–6.46, geometry/polynomial_fit.hpp, by QR), its orientation the
// normalised average of their quaternions brought into its own hemisphere (eq. 6.47–6.48). The
// parameter is the chord length along the accepted locations, which for equidistant locations
// is the thesis' index p up to a constant factor — the thesis notes that its index is only right
// for equidistant positions (missing results, a changing speed). The first and the last m/2
// locations cannot have a centred window: their positions come from the polynomial through the
// first or last m + 1 locations, their orientations from a window narrowed symmetrically around
// them (the average of an off-centre window is the orientation of another place, which the
// look-ahead turns into a sensor several millimetres off the nominal trajectory). A filtered
// location becomes a path point (T_F_L = the filtered pose, weld_motion, weld_equipment) when it
// is the first, or at least add_distance_mm from the previous path point, or the last at the end;
// and only within max_nominal_deviation_mm of the nominal trajectory (6.6.2).
//
// Bounded work per call: the nearest-point and intersection searches are bounded by their
// queries, one filter step per accepted location (at most m/2 + 1 when finishing or when path
// points are taken after a backlog). No allocation after begin().
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string_view>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "rlw/seam/closest_point.hpp"
#include "rlw/tracking/i_seam_tracker.hpp"
#include "rlw/tracking/orientation_correction.hpp"
#include "rlw/tracking/seam_tracker_config.hpp"

namespace rlw {

class ThesisSeamTracker final : public ISeamTracker {
 public:
  /// kInvalidArgument when the config does not validate.
  static Result<std::unique_ptr<ThesisSeamTracker>> create(const SeamTrackerConfig& config = {});

  std::string_view name() const noexcept override { return "thesis"; }
  Status begin(const TrackingSetup& setup) override;
  TrackerVerdict addObservation(const SeamObservation& observation) noexcept override;
  void finish() noexcept override;
  std::size_t takePathPoints(std::span<PathPoint> out) noexcept override;
  TrackerCounters counters() const noexcept override { return counters_; }
  TrackerProgress progress() const noexcept override { return progress_; }

  const SeamTrackerConfig& config() const noexcept { return config_; }
  /// l of eq. 6.32 for the current setup.
  double lookAheadMm() const noexcept { return corrector_ ? corrector_->lookAheadMm() : 0.0; }

 private:
  explicit ThesisSeamTracker(const SeamTrackerConfig& config);

  /// One accepted seam location in the Seam Trajectory Buffer.
  struct Entry {
    Eigen::Vector3d position = Eigen::Vector3d::Zero();
    Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  ///< corrected
    double chord_mm = 0.0;  ///< cumulative distance along the accepted locations: the filter's parameter
  };
  Entry& entry(std::uint64_t index) noexcept { return ring_[index % ring_.size()]; }
  /// Filters and gives out what can be, at most `max_steps` locations.
  void pump(int max_steps) noexcept;
  bool canFilterNext() const noexcept;
  void filterNext() noexcept;
  void emit(const Eigen::Vector3d& position, const Eigen::Quaterniond& orientation, bool last) noexcept;
  double nominalArcLength(const Eigen::Vector3d& p, ClosestPointHint& hint, SeamProjection* projection) const noexcept;

  SeamTrackerConfig config_;
  bool begun_ = false;
  TrackingSetup setup_;
  Pose T_S_L_;
  std::optional<OrientationCorrector> corrector_;
  Eigen::Quaterniond last_R_rel_ = Eigen::Quaterniond::Identity();

  std::vector<Entry> ring_;
  std::uint64_t accepted_ = 0;       ///< locations accepted so far (the next one's index)
  std::uint64_t filtered_ = 0;       ///< locations filtered so far (the next one to filter)
  bool have_last_ = false;
  std::uint64_t last_trigger_ = 0;
  Nanoseconds last_t_sensor_ = 0;
  Eigen::Vector3d last_position_ = Eigen::Vector3d::Zero();
  double last_nominal_s_ = 0.0;

  std::vector<PathPoint> out_;       ///< a ring of path points not yet taken
  std::vector<double> out_s_;        ///< their places along the nominal trajectory
  std::size_t out_head_ = 0;
  std::size_t out_size_ = 0;
  bool emitted_any_ = false;
  Eigen::Vector3d last_emitted_ = Eigen::Vector3d::Zero();

  // Scratch space of the filter window (sized in begin()).
  std::vector<Eigen::Vector3d> window_points_;
  std::vector<double> window_t_;
  std::vector<Eigen::Quaterniond> window_q_;

  ClosestPointHint sensor_hint_, laser_hint_, location_hint_, filtered_hint_;
  TrackerCounters counters_;
  TrackerProgress progress_;
};

}  // namespace rlw

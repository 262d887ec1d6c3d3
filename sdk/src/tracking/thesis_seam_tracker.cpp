// thesis_seam_tracker.cpp — the real-time seam tracker of thesis 6.6
// (rlw/tracking/thesis_seam_tracker.hpp).
#include "rlw/tracking/thesis_seam_tracker.hpp"

#include <algorithm>
#include <cmath>

#include "rlw/geometry/polynomial_fit.hpp"
#include "rlw/geometry/quaternion.hpp"

namespace rlw {

std::string_view toString(TrackerVerdict verdict) noexcept {
  switch (verdict) {
    case TrackerVerdict::kAccepted: return "accepted";
    case TrackerVerdict::kOffsheet: return "offsheet";
    case TrackerVerdict::kTooClose: return "too_close";
    case TrackerVerdict::kTooFarFromNominal: return "too_far_from_nominal";
    case TrackerVerdict::kOutOfOrder: return "out_of_order";
    case TrackerVerdict::kPastNominalEnd: return "past_nominal_end";
    case TrackerVerdict::kBufferFull: return "buffer_full";
    case TrackerVerdict::kNotTracking: return "not_tracking";
  }
  return "unknown";
}

Status SeamTrackerConfig::validate() const noexcept {
  const auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  if (!std::isfinite(min_spacing_mm) || min_spacing_mm < 0.0) {
    return Error::format(ErrorKind::kInvalidArgument, "min_spacing_mm {} must be finite and >= 0", min_spacing_mm);
  }
  if (!positive(max_nominal_deviation_mm)) {
    return Error::format(ErrorKind::kInvalidArgument, "max_nominal_deviation_mm {} must be positive",
                         max_nominal_deviation_mm);
  }
  if (!std::isfinite(add_distance_mm) || add_distance_mm < 0.0) {
    return Error::format(ErrorKind::kInvalidArgument, "add_distance_mm {} must be finite and >= 0", add_distance_mm);
  }
  if (fit_order < 0 || fit_order > kMaxPolynomialOrder) {
    return Error::format(ErrorKind::kInvalidArgument, "fit_order {}: allowed 0 to {}", fit_order, kMaxPolynomialOrder);
  }
  if (fit_points < 2 || fit_points % 2 != 0 || fit_points < fit_order ||
      static_cast<std::size_t>(fit_points) + 1 > kMaxPolynomialFitPoints) {
    return Error::format(ErrorKind::kInvalidArgument,
                         "fit_points m = {}: an even number from max(2, fit_order) to {} (the filter uses m + 1 "
                         "locations)",
                         fit_points, kMaxPolynomialFitPoints - 1);
  }
  if (!positive(intersection.tolerance_mm) || intersection.max_iterations < 1 || intersection.max_segments < 1) {
    return Error(ErrorKind::kInvalidArgument,
                 "intersection: tolerance_mm must be positive, max_iterations and max_segments at least 1");
  }
  if (seam_buffer_capacity < static_cast<std::size_t>(fit_points) + 2) {
    return Error::format(ErrorKind::kInvalidArgument, "seam_buffer_capacity {} must be at least fit_points + 2 = {}",
                         seam_buffer_capacity, fit_points + 2);
  }
  if (path_point_capacity < 2) {
    return Error::format(ErrorKind::kInvalidArgument, "path_point_capacity {} must be at least 2", path_point_capacity);
  }
  if (const Status valid = weld_motion.validate(); !valid) return valid;
  if (!std::isfinite(weld_equipment.laser_power_w) || weld_equipment.laser_power_w < 0.0) {
    return Error::format(ErrorKind::kInvalidArgument, "weld_equipment.laser_power_w {} must be finite and >= 0",
                         weld_equipment.laser_power_w);
  }
  return {};
}

Result<std::unique_ptr<ThesisSeamTracker>> ThesisSeamTracker::create(const SeamTrackerConfig& config) {
  if (const Status valid = config.validate(); !valid) return valid.error();
  return std::unique_ptr<ThesisSeamTracker>(new ThesisSeamTracker(config));
}

ThesisSeamTracker::ThesisSeamTracker(const SeamTrackerConfig& config) : config_(config) {}

Status ThesisSeamTracker::begin(const TrackingSetup& setup) {
  if (!setup.nominal) return Error(ErrorKind::kInvalidArgument, "the tracking setup has no nominal trajectory");
  const double l = lookAheadDistance(setup.T_N_S, setup.T_N_L);
  if (setup.correct_orientation && !(l > 1e-3)) {
    return Error::format(ErrorKind::kInvalidArgument,
                         "the sensor and laser tools are {:.4f} mm apart: real-time tracking needs a sensor that "
                         "measures ahead of the laser (a look-ahead l > 0, eq. 6.32)",
                         l);
  }
  setup_ = setup;
  T_S_L_ = setup.T_N_S.inverse() * setup.T_N_L;
  corrector_.emplace(setup.nominal, sensorInLaserFrame(setup.T_N_S, setup.T_N_L), config_.intersection);
  last_R_rel_ = Eigen::Quaterniond::Identity();
  ring_.assign(config_.seam_buffer_capacity, Entry{});
  out_.assign(config_.path_point_capacity, PathPoint{});
  out_s_.assign(config_.path_point_capacity, 0.0);
  const auto window = static_cast<std::size_t>(config_.fit_points) + 1;
  window_points_.assign(window, Eigen::Vector3d::Zero());
  window_t_.assign(window, 0.0);
  window_q_.assign(window, Eigen::Quaterniond::Identity());
  accepted_ = filtered_ = 0;
  have_last_ = false;
  last_trigger_ = 0;
  last_t_sensor_ = 0;
  out_head_ = out_size_ = 0;
  emitted_any_ = false;
  sensor_hint_ = laser_hint_ = location_hint_ = filtered_hint_ = {};
  counters_ = {};
  progress_ = {};
  progress_.nominal_length_mm = setup.nominal->length();
  begun_ = true;
  return {};
}

double ThesisSeamTracker::nominalArcLength(const Eigen::Vector3d& p, ClosestPointHint& hint,
                                           SeamProjection* projection) const noexcept {
  const SeamProjection foot = closestPoint(*setup_.nominal, p, hint);
  if (projection != nullptr) *projection = foot;
  return setup_.nominal->arcLength(foot.location);
}

TrackerVerdict ThesisSeamTracker::addObservation(const SeamObservation& observation) noexcept {
  if (!begun_ || progress_.finished) {
    ++counters_.by_verdict[static_cast<std::size_t>(TrackerVerdict::kNotTracking)];
    return TrackerVerdict::kNotTracking;
  }
  ++counters_.observations;
  const auto verdict = [this](TrackerVerdict v) {
    ++counters_.by_verdict[static_cast<std::size_t>(v)];
    return v;
  };
  // 1. Where the sensor and the laser are along the nominal trajectory.
  SeamProjection sensor_foot;
  progress_.sensor_at_mm = nominalArcLength(observation.T_F_S.position(), sensor_hint_, &sensor_foot);
  progress_.laser_at_mm = nominalArcLength((observation.T_F_S * T_S_L_).position(), laser_hint_, nullptr);
  progress_.reach_ahead_mm = progress_.has_path ? progress_.last_point_at_mm - progress_.laser_at_mm : 0.0;
  if (sensor_foot.beyond_end) {  // 6.6.2: past the end point, no more locations are added
    progress_.sensor_past_nominal_end = true;
    finish();
    return verdict(TrackerVerdict::kPastNominalEnd);
  }
  // 2. The safety conditions of 6.6.2.
  if (!observation.features.onsheet) return verdict(TrackerVerdict::kOffsheet);
  if (have_last_ && (observation.trigger_index <= last_trigger_ || observation.t_sensor_ns <= last_t_sensor_)) {
    return verdict(TrackerVerdict::kOutOfOrder);
  }
  const Eigen::Vector3d& p = observation.T_F_G.position();
  if (!p.allFinite()) return verdict(TrackerVerdict::kOffsheet);
  if (have_last_ && (p - last_position_).norm() < config_.min_spacing_mm) return verdict(TrackerVerdict::kTooClose);
  ClosestPointHint hint = location_hint_;
  SeamProjection foot;
  const double s = nominalArcLength(p, hint, &foot);
  if (foot.distance_mm > config_.max_nominal_deviation_mm) return verdict(TrackerVerdict::kTooFarFromNominal);
  if (have_last_ && s < last_nominal_s_ - config_.min_spacing_mm) return verdict(TrackerVerdict::kOutOfOrder);
  if (accepted_ - filtered_ + static_cast<std::uint64_t>(config_.fit_points / 2) + 1 > ring_.size()) {
    return verdict(TrackerVerdict::kBufferFull);  // the oldest entry the filter still needs would be overwritten
  }
  location_hint_ = hint;
  // 3. The orientation correction of 6.6.3.
  Eigen::Quaterniond orientation = observation.T_F_G.orientation();
  if (setup_.correct_orientation) {
    const OrientationCorrectionResult c = corrector_->correct(observation.T_F_G, foot.location);
    switch (c.outcome) {
      case CorrectionOutcome::kCorrected:
        last_R_rel_ = c.R_rel;
        ++counters_.corrections_applied;
        break;
      case CorrectionOutcome::kNominalTooShort:
        last_R_rel_ = Eigen::Quaterniond::Identity();
        ++counters_.corrections_none;
        break;
      case CorrectionOutcome::kPastNominalEnd:
      case CorrectionOutcome::kNotConverged:
        ++(c.outcome == CorrectionOutcome::kPastNominalEnd ? counters_.corrections_kept : counters_.corrections_none);
        break;
    }
    orientation = (orientation * last_R_rel_).normalized();  // eq. 6.39
  }
  // 4. Into the Seam Trajectory Buffer.
  Entry& e = entry(accepted_);
  e.position = p;
  e.orientation = orientation;
  e.chord_mm = accepted_ == 0 ? 0.0 : entry(accepted_ - 1).chord_mm + (p - last_position_).norm();
  ++accepted_;
  have_last_ = true;
  last_trigger_ = observation.trigger_index;
  last_t_sensor_ = observation.t_sensor_ns;
  last_position_ = p;
  last_nominal_s_ = s;
  // One filter step per accepted location keeps the filter m/2 behind; when the first m + 1 are in,
  // the first m/2 + 1 are filtered at once.
  pump(config_.fit_points / 2 + 1);
  return verdict(TrackerVerdict::kAccepted);
}

void ThesisSeamTracker::finish() noexcept {
  if (!begun_ || progress_.finished) return;
  progress_.finished = true;
  pump(config_.fit_points / 2 + 1);
}

std::size_t ThesisSeamTracker::takePathPoints(std::span<PathPoint> out) noexcept {
  if (begun_) pump(config_.fit_points / 2 + 1);
  std::size_t n = 0;
  while (n < out.size() && out_size_ > 0) {
    out[n++] = out_[out_head_];
    out_head_ = (out_head_ + 1) % out_.size();
    --out_size_;
  }
  if (begun_) pump(config_.fit_points / 2 + 1);  // a backlog held up by a full list
  return n;
}

bool ThesisSeamTracker::canFilterNext() const noexcept {
  if (filtered_ >= accepted_) return false;
  if (progress_.finished) return true;
  const auto half = static_cast<std::uint64_t>(config_.fit_points / 2);
  return accepted_ >= filtered_ + half + 1 && accepted_ >= 2 * half + 1;
}

void ThesisSeamTracker::pump(int max_steps) noexcept {
  for (int step = 0; step < max_steps && out_size_ + 1 < out_.size() && canFilterNext(); ++step) filterNext();
}

void ThesisSeamTracker::filterNext() noexcept {
  const std::uint64_t f = filtered_++;
  const auto m = static_cast<std::uint64_t>(config_.fit_points);
  const std::uint64_t count = std::min<std::uint64_t>(m + 1, accepted_);
  // The window of m + 1 locations centred on f, shifted inwards at the two ends.
  std::uint64_t first = f >= m / 2 ? f - m / 2 : 0;
  if (first + count > accepted_) first = accepted_ - count;
  const Entry& centre = entry(f);
  for (std::uint64_t j = 0; j < count; ++j) {
    const Entry& e = entry(first + j);
    window_points_[j] = e.position;
    window_t_[j] = e.chord_mm;
  }
  // The orientations of the window centred on f, narrowed symmetrically near the two ends (an
  // average over a window that cannot be centred would be the orientation of another place); the
  // centre first: averageQuaternions brings every one into its hemisphere (eq. 6.47).
  const std::uint64_t k = std::min<std::uint64_t>({m / 2, f, accepted_ - 1 - f});
  std::size_t qn = 0;
  window_q_[qn++] = centre.orientation;
  for (std::uint64_t j = 1; j <= k; ++j) {
    window_q_[qn++] = entry(f - j).orientation;
    window_q_[qn++] = entry(f + j).orientation;
  }
  const auto n = static_cast<std::size_t>(count);
  const int order = std::min<int>(config_.fit_order, static_cast<int>(count) - 1);
  const Result<PolynomialFitValue> fit =
      fitPolynomial(std::span<const Eigen::Vector3d>(window_points_.data(), n),
                    std::span<const double>(window_t_.data(), n), order, centre.chord_mm);
  const Eigen::Vector3d position = fit.ok() ? fit->value : centre.position;
  const Result<Eigen::Quaterniond> average =
      averageQuaternions(std::span<const Eigen::Quaterniond>(window_q_.data(), qn));  // eq. 6.47–6.48
  const Eigen::Quaterniond orientation = average.ok() ? *average : centre.orientation;
  const bool last = progress_.finished && filtered_ == accepted_;
  const bool far_enough = !emitted_any_ || (position - last_emitted_).norm() >= config_.add_distance_mm;
  if (far_enough || last) emit(position, orientation, last);
}

void ThesisSeamTracker::emit(const Eigen::Vector3d& position, const Eigen::Quaterniond& orientation,
                             bool last) noexcept {
  ClosestPointHint hint = filtered_hint_;
  SeamProjection foot;
  const double s = nominalArcLength(position, hint, &foot);
  if (foot.distance_mm > config_.max_nominal_deviation_mm) {  // 6.6.2: only within 3 mm of the nominal
    ++counters_.path_points_rejected_far;
    return;
  }
  filtered_hint_ = hint;
  PathPoint point{Pose(position, orientation), config_.weld_motion, config_.weld_equipment};
  if (emitted_any_ && last && (position - last_emitted_).norm() < 0.5 * config_.add_distance_mm) {
    // The last location lies close to the previous path point: move that one onto it if it has not
    // been taken yet, rather than add a very short last segment.
    if (out_size_ == 0) return;
    const std::size_t back = (out_head_ + out_size_ - 1) % out_.size();
    out_[back] = point;
    out_s_[back] = s;
  } else {
    const std::size_t slot = (out_head_ + out_size_) % out_.size();
    out_[slot] = point;
    out_s_[slot] = s;
    ++out_size_;
    ++counters_.path_points_emitted;
  }
  emitted_any_ = true;
  last_emitted_ = position;
  progress_.has_path = true;
  progress_.last_point_at_mm = s;
  progress_.reach_ahead_mm = s - progress_.laser_at_mm;
}

}  // namespace rlw

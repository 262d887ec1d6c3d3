// emulated_inspector_port.cpp — the emulated image processing: acquisitions and the frame timer,
// images at the actual pose, profiles, processing, free-running, the truth
// (rlw/emulator/emulated_inspector_port.hpp; thesis 3.5.2, 6.5.1).
#include "rlw/emulator/emulated_inspector_port.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "rlw/emulator/emulated_cell_config.hpp"
#include "rlw/interfaces/trigger_schedule.hpp"
#include "rlw/sensor/laser_line_sensor_model.hpp"
#include "rlw/sensor/sensor_noise.hpp"
#include "rlw/sensor/solid_profile.hpp"
#include "sensor_streams.hpp"

namespace rlw {
namespace {

using emulator_detail::msToNs;
using emulator_detail::roomFor;
using emulator_detail::streamSeed;

// Trigger times are whole nanoseconds (TriggerSchedule rounds them), and so are the delays drawn:
// the frame-rate tolerance allows for that rounding on top of jitterMs().
constexpr Nanoseconds kRoundingSlackNs = 10;

constexpr Nanoseconds kNever = std::numeric_limits<Nanoseconds>::min();

}  // namespace

// The port's queued acquisitions and results; a named namespace, since Impl holds them
// (-Wsubobject-linkage).
namespace emulated_inspector_detail {

// An acquisition started (or about to start), not yet half-way.
struct Started {
  std::uint64_t index = 0;
  Nanoseconds t_trigger_ns = 0;
  Nanoseconds t_start_ns = 0;
  Nanoseconds t_mid_ns = 0;
  Nanoseconds t_end_ns = 0;
};

// A result waiting for its time to be ready, in the order of (t_ready, seq).
struct Ready {
  std::uint64_t seq = 0;
  InspectorResult result;
};

bool earlier(const Ready& a, const Ready& b) noexcept {
  return a.result.t_ready_ns < b.result.t_ready_ns ||
         (a.result.t_ready_ns == b.result.t_ready_ns && a.seq < b.seq);
}

}  // namespace emulated_inspector_detail

class EmulatedInspectorPort::Impl {
  using Started = emulated_inspector_detail::Started;
  using Ready = emulated_inspector_detail::Ready;

 public:
  Impl(const EmulatedCellConfig& config, const ActualRobotModel& actual, Random& timing)
      : config_(config.sensor),
        T_N_S_(config.T_N_S),
        actual_(&actual),
        timing_rng_(&timing),
        noise_rng_(streamSeed(config.seed, emulator_detail::kNoiseStream)),
        profile_rng_(streamSeed(config.seed, emulator_detail::kProfileStream)),
        solids_(config.solids) {
    const EmulatedSensorTiming& t = config_.timing;
    const double clock_rate = 1.0 + t.clock_drift_ppm * 1e-6;  // sensor seconds per controller second
    frame_period_ns_ = 1e9 / config_.free_running_rate_hz / clock_rate;
    acquisition_ns_ = msToNs(t.acquisition_ms);
    half_acquisition_ns_ = msToNs(0.5 * t.acquisition_ms);
    rate_period_ns_ = std::llround(1e9 / t.max_rate_hz);
    rate_tolerance_ns_ = msToNs(t.jitterMs()) + kRoundingSlackNs;

    for (const SeamModel& seam : config.seams) {
      Result<LaserLineSensorModel> model =
          LaserLineSensorModel::create(config_.spec, std::make_shared<const SeamModel>(seam));
      if (model.ok()) models_.push_back(std::move(*model));  // the config was validated
    }
    const double cycle_ms = nsToSeconds(config.motion.cycle_ns) * 1e3;
    started_.reserve(roomFor(kMaxTriggerRateHz, t.start_jitter_max_ms + t.acquisition_ms + cycle_ms));
    ready_.reserve(
        roomFor(kMaxTriggerRateHz, t.start_jitter_max_ms + t.acquisition_ms + t.processing_max_ms + cycle_ms));
    truth_.reserve(config_.truth_capacity);
    if (config_.send_profile)
      profile_points_ = static_cast<std::size_t>(std::max(config_.spec.image_columns_px, 2));
  }

  void trigger(std::uint64_t index, Nanoseconds t_trigger_ns, Nanoseconds t_received_ns) noexcept {
    startAcquisition(index, t_trigger_ns,
                     t_received_ns + msToNs(timing_rng_->uniform(0.0, config_.timing.start_jitter_max_ms)));
  }

  void startFreeRunning(Nanoseconds t_ns) noexcept {
    free_running_ = true;
    frame_origin_ns_ = static_cast<double>(t_ns) + timing_rng_->uniform(0.0, frame_period_ns_);
    frame_n_ = 0;
    own_count_ = 0;
  }
  void stopFreeRunning() noexcept { free_running_ = false; }

  std::size_t takeResults(Nanoseconds t_ns, std::span<InspectorResult> out) noexcept {
    std::size_t n = 0;
    for (; n < out.size() && n < ready_.size() && ready_[n].result.t_ready_ns <= t_ns; ++n) {
      out[n] = std::move(ready_[n].result);
    }
    ready_.erase(ready_.begin(), ready_.begin() + static_cast<std::ptrdiff_t>(n));
    return n;
  }

  void advance(Nanoseconds t0, Nanoseconds t1, const LinkState& at_t0, const LinkState& at_t1) noexcept {
    // The images the camera starts on its own before t1.
    if (free_running_) {
      for (;;) {
        const Nanoseconds start =
            std::llround(frame_origin_ns_ + static_cast<double>(frame_n_) * frame_period_ns_);
        if (start >= t1) break;
        ++frame_n_;
        startAcquisition(own_count_++, start, start, /*own_frame=*/true);
      }
    }
    // The images half-way through by t1.
    std::size_t taken = 0;
    for (; taken < started_.size() && started_[taken].t_mid_ns <= t1; ++taken) {
      acquire(started_[taken], t0, t1, at_t0, at_t1);
    }
    started_.erase(started_.begin(), started_.begin() + static_cast<std::ptrdiff_t>(taken));
  }

  std::size_t images() const noexcept { return images_; }
  std::size_t skipped() const noexcept { return skipped_; }

  std::span<const AcquisitionTruth> acquisitions() noexcept {
    if (truth_head_ != 0) {  // full and wrapped: oldest first again
      std::rotate(truth_.begin(), truth_.begin() + static_cast<std::ptrdiff_t>(truth_head_), truth_.end());
      truth_head_ = 0;
    }
    return truth_;
  }

  void clearAcquisitions() noexcept {
    truth_.clear();
    truth_head_ = 0;
  }

 private:
  // Keeps ready_ ordered by time, then sequence; no allocation within the reserve.
  void insertReady(InspectorResult&& result) {
    Ready r{next_seq_++, std::move(result)};
    const auto at = std::upper_bound(ready_.begin(), ready_.end(), r, emulated_inspector_detail::earlier);
    ready_.insert(at, std::move(r));
  }

  // An acquisition would start at `start`: start it, or answer at once that the camera is busy.
  // The frame-rate limit is for triggers; the camera's own free-running frames come at its own
  // rate on its own (drifting) clock, which the validated config keeps above the acquisition time.
  void startAcquisition(std::uint64_t index, Nanoseconds t_trigger_ns, Nanoseconds start,
                        bool own_frame = false) noexcept {
    const bool busy = start < acquisition_end_ns_ ||
                      (!own_frame && tat_ns_ != kNever && start < tat_ns_ - rate_tolerance_ns_);
    if (busy) {
      ++skipped_;
      InspectorResult skipped;
      skipped.image = index;
      skipped.t_ready_ns = start;
      skipped.skipped = true;  // features default: off-sheet
      insertReady(std::move(skipped));
      return;
    }
    ++images_;
    tat_ns_ = (tat_ns_ == kNever ? start : std::max(start, tat_ns_)) + rate_period_ns_;
    acquisition_end_ns_ = start + acquisition_ns_;
    started_.push_back({index, t_trigger_ns, start, start + half_acquisition_ns_, start + acquisition_ns_});
  }

  // The image of `a`, at t_S = a.t_mid_ns in (t0, t1]; then its processing.
  void acquire(const Started& a, Nanoseconds t0, Nanoseconds t1, const LinkState& at_t0,
               const LinkState& at_t1) noexcept {
    const double period_s = nsToSeconds(t1 - t0);
    const double u =
        std::clamp(static_cast<double>(a.t_mid_ns - t0) / static_cast<double>(t1 - t0), 0.0, 1.0);
    const double u2 = u * u;
    const double u3 = u2 * u;
    // The cubic Hermite of the links' positions and velocities at the two cycle ends.
    const JointVector q = (2 * u3 - 3 * u2 + 1) * at_t0.q_rad +
                          (u3 - 2 * u2 + u) * period_s * at_t0.qd_rad_s + (-2 * u3 + 3 * u2) * at_t1.q_rad +
                          (u3 - u2) * period_s * at_t1.qd_rad_s;
    const Pose T_B_S = actual_->dgm(q) * T_N_S_;

    AcquisitionTruth truth;
    truth.trigger_index = a.index;
    truth.t_trigger_ns = a.t_trigger_ns;
    truth.t_start_ns = a.t_start_ns;
    truth.t_acquisition_ns = a.t_mid_ns;
    truth.T_B_S_actual = T_B_S;
    for (std::size_t i = 0; i < models_.size(); ++i) {
      const SensorFeatures f = models_[i].measureNominal(T_B_S);
      if (f.onsheet) {
        truth.ideal_features = f;
        truth.seam_index = static_cast<int>(i);
        break;
      }
    }
    record(truth);

    InspectorResult result;
    result.image = a.index;
    result.features = config_.ideal ? truth.ideal_features
                                    : applyNoiseAndQuantisation(truth.ideal_features, config_.spec, noise_rng_);
    if (profile_points_ > 0 && !solids_.empty()) solidsProfile(T_B_S, result.profile_mm);
    if (profile_points_ > 0 && result.profile_mm.empty() && truth.seam_index >= 0) {
      profile(models_[static_cast<std::size_t>(truth.seam_index)].lastIntersection(), T_B_S, result.profile_mm);
    }
    // Processing, one image at a time, once the image is read out.
    const EmulatedSensorTiming& t = config_.timing;
    const Nanoseconds processing_start = std::max(a.t_end_ns, processing_free_ns_);
    processing_free_ns_ =
        processing_start + msToNs(timing_rng_->uniform(t.processing_min_ms, t.processing_max_ms));
    result.t_ready_ns = processing_free_ns_;
    insertReady(std::move(result));
  }

  // The laser line on the sheet around the seam point: the sheet's tangent plane there (through
  // the seam point, normal to the seam's surface normal) cut by the diode plane, at
  // profile_points_ evenly spaced s_y across the scan line, within the height range; s_z with the
  // noise and quantisation of s_z unless ideal.
  void profile(const PlaneIntersection& hit, const Pose& T_B_S, std::vector<Eigen::Vector2d>& out) noexcept {
    const Pose T_S_B = T_B_S.inverse();
    const Eigen::Vector3d p = T_S_B.transformPoint(hit.point_mm);
    const Eigen::Vector3d n = T_S_B.transformVector(hit.normal);
    // Diode plane: s_x = s_z tan α. Sheet: n · (s − p) = 0.
    const double denominator = n.x() * std::tan(config_.spec.diode_angle_rad) + n.z();
    if (std::abs(denominator) < 1e-9) return;
    out.reserve(profile_points_);
    const double half_line = 0.5 * config_.spec.scan_line_mm;
    const double half_height = 0.5 * config_.spec.height_range_mm;
    const double m = config_.spec.noise.sz_mm;
    const double q = config_.spec.quantisation.sz_mm;
    for (std::size_t i = 0; i < profile_points_; ++i) {
      const double sy =
          -half_line + 2.0 * half_line * static_cast<double>(i) / static_cast<double>(profile_points_ - 1);
      double sz = (n.dot(p) - n.y() * sy) / denominator;
      if (std::abs(sz) > half_height) continue;
      if (!config_.ideal) {
        sz += profile_rng_.symmetric(m);
        if (q > 0.0) sz = q * std::round(sz / q);
      }
      out.emplace_back(sy, sz);
    }
  }

  // The laser line on the scene's solids (rlw/sensor/solid_profile.hpp), with the s_z noise and
  // quantisation of a seam profile.
  void solidsProfile(const Pose& T_B_S, std::vector<Eigen::Vector2d>& out) noexcept {
    const Pose T_S_B = T_B_S.inverse();
    solids_in_S_.clear();
    for (const ConvexSolid& solid : solids_) solids_in_S_.push_back(solid.transformed(T_S_B));
    solidProfile(solids_in_S_, config_.spec, static_cast<int>(profile_points_), out);
    if (config_.ideal) return;
    const double m = config_.spec.noise.sz_mm;
    const double q = config_.spec.quantisation.sz_mm;
    for (Eigen::Vector2d& p : out) {
      p.y() += profile_rng_.symmetric(m);
      if (q > 0.0) p.y() = q * std::round(p.y() / q);
    }
  }

  void record(const AcquisitionTruth& truth) noexcept {
    if (truth_.size() < config_.truth_capacity) {
      truth_.push_back(truth);  // within the reserve
      return;
    }
    truth_[truth_head_] = truth;
    truth_head_ = (truth_head_ + 1) % truth_.size();
  }

  EmulatedSensorConfig config_;
  Pose T_N_S_;
  const ActualRobotModel* actual_;
  std::vector<LaserLineSensorModel> models_;
  Random* timing_rng_;
  Random noise_rng_;
  Random profile_rng_;
  std::vector<ConvexSolid> solids_;
  std::vector<ConvexSolid> solids_in_S_;

  double frame_period_ns_ = 0.0;  ///< free-running, on the controller's clock
  Nanoseconds acquisition_ns_ = 0;
  Nanoseconds half_acquisition_ns_ = 0;
  Nanoseconds rate_period_ns_ = 0;
  Nanoseconds rate_tolerance_ns_ = 0;
  std::size_t profile_points_ = 0;

  bool free_running_ = false;
  double frame_origin_ns_ = 0.0;
  std::uint64_t frame_n_ = 0;
  std::uint64_t own_count_ = 0;

  Nanoseconds tat_ns_ = kNever;  ///< the frame timer's theoretical next start (kNever: none yet)
  Nanoseconds acquisition_end_ns_ = kNever;
  Nanoseconds processing_free_ns_ = kNever;

  std::vector<Started> started_;  ///< ordered by start (and so by t_S)
  std::vector<Ready> ready_;      ///< ordered by the time they are ready
  std::uint64_t next_seq_ = 0;
  std::size_t images_ = 0;
  std::size_t skipped_ = 0;
  std::vector<AcquisitionTruth> truth_;
  std::size_t truth_head_ = 0;  ///< the oldest, once full
};

EmulatedInspectorPort::EmulatedInspectorPort(const EmulatedCellConfig& config, const ActualRobotModel& actual,
                                             Random& timing)
    : impl_(std::make_unique<Impl>(config, actual, timing)) {}

EmulatedInspectorPort::~EmulatedInspectorPort() = default;

void EmulatedInspectorPort::trigger(std::uint64_t index, Nanoseconds t_trigger_ns, Nanoseconds t_received_ns) noexcept {
  impl_->trigger(index, t_trigger_ns, t_received_ns);
}
void EmulatedInspectorPort::startFreeRunning(Nanoseconds t_ns) noexcept { impl_->startFreeRunning(t_ns); }
void EmulatedInspectorPort::stopFreeRunning() noexcept { impl_->stopFreeRunning(); }
std::size_t EmulatedInspectorPort::takeResults(Nanoseconds t_ns, std::span<InspectorResult> out) noexcept {
  return impl_->takeResults(t_ns, out);
}
void EmulatedInspectorPort::advance(Nanoseconds t0_ns, Nanoseconds t1_ns, const LinkState& at_t0,
                                    const LinkState& at_t1) noexcept {
  impl_->advance(t0_ns, t1_ns, at_t0, at_t1);
}
std::size_t EmulatedInspectorPort::images() const noexcept { return impl_->images(); }
std::size_t EmulatedInspectorPort::skipped() const noexcept { return impl_->skipped(); }
std::span<const AcquisitionTruth> EmulatedInspectorPort::acquisitions() noexcept { return impl_->acquisitions(); }
void EmulatedInspectorPort::clearAcquisitions() noexcept { impl_->clearAcquisitions(); }

}  // namespace rlw

// emulated_sensor.cpp — the emulated laser-line sensor: trigger packets, polling, acquisitions at
// the actual pose, processing, result packets and their faults, free-running, the truth
// (rlw/emulator/emulated_sensor.hpp; thesis 3.5.2, 6.5.1).
#include "rlw/emulator/emulated_sensor.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <utility>
#include <vector>

#include "rlw/core/random.hpp"
#include "rlw/emulator/emulated_cell.hpp"
#include "rlw/sensor/laser_line_sensor_model.hpp"
#include "rlw/sensor/sensor_noise.hpp"
#include "rlw/sensor/solid_profile.hpp"

namespace rlw {
namespace {

// The sensor's random streams, each derived from the cell's seed, so that switching noise, faults
// or profiles on or off leaves the others' numbers (and the timing) as they were.
constexpr std::uint64_t kTimingStream = 1;
constexpr std::uint64_t kNoiseStream = 2;
constexpr std::uint64_t kFaultStream = 3;
constexpr std::uint64_t kProfileStream = 4;

// splitmix64 of the seed and a stream tag: seeds far apart from each other and from the seed itself
// (which the encoders use).
std::uint64_t streamSeed(std::uint64_t seed, std::uint64_t stream) noexcept {
  std::uint64_t z = seed ^ (0x9E3779B97F4A7C15ULL * (stream + 0x5EB50AULL));
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

Nanoseconds msToNs(double ms) noexcept { return std::llround(ms * 1e6); }

// Room for `rate_hz` events over `window_ms`, with a margin; capped (beyond, a queue may grow).
std::size_t roomFor(double rate_hz, double window_ms) noexcept {
  return static_cast<std::size_t>(std::min(std::ceil(rate_hz * window_ms * 1e-3) + 16.0, 100000.0));
}

// Trigger times are whole nanoseconds (TriggerSchedule rounds them), and so are the delays drawn:
// the frame-rate tolerance allows for that rounding on top of jitterMs().
constexpr Nanoseconds kRoundingSlackNs = 10;

constexpr Nanoseconds kNever = std::numeric_limits<Nanoseconds>::min();

const char* modeName(SensorMode mode) noexcept {
  return mode == SensorMode::kTriggered ? "triggered" : "free-running";
}

}  // namespace

// The sensor's queued events; a named namespace, since Impl holds them (-Wsubobject-linkage).
namespace emulated_sensor_detail {

// A trigger packet on its way to the sensor, or arrived and waiting for the next poll.
struct Incoming {
  std::uint64_t index = 0;
  Nanoseconds t_trigger_ns = 0;
  Nanoseconds t_arrival_ns = 0;
  Nanoseconds t_notice_ns = 0;  ///< the poll tick that sees it
};

// An acquisition started (or about to start), not yet half-way.
struct Started {
  std::uint64_t index = 0;
  Nanoseconds t_trigger_ns = 0;
  Nanoseconds t_start_ns = 0;
  Nanoseconds t_mid_ns = 0;
  Nanoseconds t_end_ns = 0;
};

// A result packet: waiting to be sent (t_ns the send time) or on the network (t_ns the arrival).
struct Packet {
  Nanoseconds t_ns = 0;
  std::uint64_t seq = 0;
  SensorResult result;
};

bool earlier(const Packet& a, const Packet& b) noexcept {
  return a.t_ns < b.t_ns || (a.t_ns == b.t_ns && a.seq < b.seq);
}

// Keeps `queue` ordered by time, then sequence; no allocation within the reserve.
void insertOrdered(std::vector<Packet>& queue, Packet&& packet) {
  const auto at = std::upper_bound(queue.begin(), queue.end(), packet, earlier);
  queue.insert(at, std::move(packet));
}

}  // namespace emulated_sensor_detail

class EmulatedSensor::Impl {
  using Incoming = emulated_sensor_detail::Incoming;
  using Started = emulated_sensor_detail::Started;
  using Packet = emulated_sensor_detail::Packet;
 public:
  Impl(const EmulatedCellConfig& config, const ActualRobotModel& actual)
      : config_(config.sensor),
        T_N_S_(config.T_N_S),
        actual_(&actual),
        timing_rng_(streamSeed(config.seed, kTimingStream)),
        noise_rng_(streamSeed(config.seed, kNoiseStream)),
        fault_rng_(streamSeed(config.seed, kFaultStream)),
        profile_rng_(streamSeed(config.seed, kProfileStream)),
        solids_(config.solids) {
    const EmulatedSensorTiming& t = config_.timing;
    const double clock_rate = 1.0 + t.clock_drift_ppm * 1e-6;  // sensor seconds per controller second
    poll_period_ns_ = 1e9 / t.poll_rate_hz / clock_rate;
    poll_phase_ns_ = timing_rng_.uniform(0.0, poll_period_ns_);
    frame_period_ns_ = 1e9 / config_.free_running_rate_hz / clock_rate;
    fixed_ns_ = msToNs(t.fixed_latency_ms);
    acquisition_ns_ = msToNs(t.acquisition_ms);
    half_acquisition_ns_ = msToNs(0.5 * t.acquisition_ms);
    result_latency_ns_ = msToNs(t.result_latency_ms);
    late_extra_ns_ = msToNs(config_.faults.late_extra_ms);
    reorder_hold_ns_ = msToNs(EmulatedSensorFaults::kReorderHoldMs);
    rate_period_ns_ = std::llround(1e9 / t.max_rate_hz);
    rate_tolerance_ns_ = msToNs(t.jitterMs()) + kRoundingSlackNs;

    for (const SeamModel& seam : config.seams) {
      Result<LaserLineSensorModel> model =
          LaserLineSensorModel::create(config_.spec, std::make_shared<const SeamModel>(seam));
      if (model.ok()) models_.push_back(std::move(*model));  // the config was validated
    }

    const double cycle_ms = nsToSeconds(config.motion.cycle_ns) * 1e3;
    const double trigger_rate = EmulatedRobot::kMaxTriggerRateHz;
    incoming_.reserve(roomFor(
        trigger_rate, t.fixed_latency_ms + t.network_latency_max_ms + 1e3 / t.poll_rate_hz + cycle_ms));
    started_.reserve(roomFor(trigger_rate, t.start_jitter_max_ms + t.acquisition_ms + cycle_ms));
    outgoing_.reserve(
        roomFor(trigger_rate, t.start_jitter_max_ms + t.acquisition_ms + t.processing_max_ms + cycle_ms));
    const EmulatedSensorFaults& f = config_.faults;
    network_.reserve(
        roomFor(trigger_rate, t.result_latency_ms + (f.late_fraction > 0.0 ? f.late_extra_ms : 0.0) +
                                  (f.reorder_fraction > 0.0 ? EmulatedSensorFaults::kReorderHoldMs : 0.0) +
                                  cycle_ms));
    results_.resize(config_.result_capacity);
    truth_.reserve(config_.truth_capacity);
    if (config_.send_profile)
      profile_points_ = static_cast<std::size_t>(std::max(config_.spec.image_columns_px, 2));
  }

  const EmulatedSensorConfig& config() const noexcept { return config_; }
  const std::optional<SensorMode>& mode() const noexcept { return mode_; }
  const EmulatedSensorCounters& counters() const noexcept { return counters_; }

  void start(SensorMode mode, Nanoseconds now_ns) noexcept {
    mode_ = mode;
    if (mode == SensorMode::kFreeRunning) {
      frame_origin_ns_ = static_cast<double>(now_ns) + timing_rng_.uniform(0.0, frame_period_ns_);
      frame_n_ = 0;
      own_count_ = 0;
    }
  }
  void stop() noexcept { mode_.reset(); }

  void step(Nanoseconds t0, Nanoseconds t1, const LinkState& at_t0, const LinkState& at_t1,
            std::span<const TriggerEvent> triggers) noexcept {
    // 1. The trigger packets of this cycle leave for the sensor.
    const EmulatedSensorTiming& t = config_.timing;
    for (const TriggerEvent& e : triggers) {
      Incoming in;
      in.index = e.index;
      in.t_trigger_ns = e.t_ns;
      in.t_arrival_ns = e.t_ns + fixed_ns_ +
                        msToNs(timing_rng_.uniform(t.network_latency_min_ms, t.network_latency_max_ms));
      in.t_notice_ns = nextPoll(in.t_arrival_ns);
      const auto at =
          std::upper_bound(incoming_.begin(), incoming_.end(), in, [](const Incoming& a, const Incoming& b) {
            return a.t_notice_ns < b.t_notice_ns ||
                   (a.t_notice_ns == b.t_notice_ns && a.t_arrival_ns < b.t_arrival_ns);
          });
      incoming_.insert(at, in);
    }
    // 2. What the sensor saw and started before t1. A trigger not yet known was sent at t1 or
    //    later, so it is seen after t1: every decision here is final.
    if (mode_ == SensorMode::kFreeRunning) {
      for (;;) {
        const Nanoseconds start =
            std::llround(frame_origin_ns_ + static_cast<double>(frame_n_) * frame_period_ns_);
        if (start >= t1) break;
        ++frame_n_;
        startAcquisition(own_count_++, start, start, /*own_frame=*/true);
      }
    }
    std::size_t seen = 0;
    for (; seen < incoming_.size() && incoming_[seen].t_notice_ns < t1; ++seen) {
      if (mode_ != SensorMode::kTriggered) continue;  // not listening: the packet is dropped
      ++counters_.triggers_received;
      const Incoming& in = incoming_[seen];
      startAcquisition(in.index, in.t_trigger_ns,
                       in.t_notice_ns + msToNs(timing_rng_.uniform(0.0, t.start_jitter_max_ms)));
    }
    incoming_.erase(incoming_.begin(), incoming_.begin() + static_cast<std::ptrdiff_t>(seen));
    // 3. The images half-way through by t1: the arm's links are known up to t1.
    std::size_t taken = 0;
    for (; taken < started_.size() && started_[taken].t_mid_ns <= t1; ++taken) {
      acquire(started_[taken], t0, t1, at_t0, at_t1);
    }
    started_.erase(started_.begin(), started_.begin() + static_cast<std::ptrdiff_t>(taken));
    // 4. The result packets sent by t1, in the order they are sent, meet the network's faults.
    std::size_t sent = 0;
    for (; sent < outgoing_.size() && outgoing_[sent].t_ns <= t1; ++sent) send(std::move(outgoing_[sent]));
    outgoing_.erase(outgoing_.begin(), outgoing_.begin() + static_cast<std::ptrdiff_t>(sent));
    if (held_ && held_deadline_ns_ <= t1) {  // no successor came in time: it arrives alone
      Packet alone = std::move(*held_);
      held_.reset();
      alone.t_ns = held_deadline_ns_;
      alone.seq = next_seq_++;
      insertOrdered(network_, std::move(alone));
    }
    // 5. The controller reads its socket at the end of the cycle: every packet arrived by t1.
    std::size_t arrived = 0;
    for (; arrived < network_.size() && network_[arrived].t_ns <= t1; ++arrived) {
      receive(std::move(network_[arrived].result), t1);
    }
    network_.erase(network_.begin(), network_.begin() + static_cast<std::ptrdiff_t>(arrived));
  }

  std::size_t drain(std::span<SensorResult> out) noexcept {
    const std::size_t n = std::min(out.size(), results_size_);
    for (std::size_t i = 0; i < n; ++i) out[i] = std::move(results_[(results_head_ + i) % results_.size()]);
    results_head_ = (results_head_ + n) % results_.size();
    results_size_ -= n;
    return n;
  }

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
  // The first poll tick at or after `t_ns`, on the sensor's clock.
  Nanoseconds nextPoll(Nanoseconds t_ns) const noexcept {
    double k = std::ceil((static_cast<double>(t_ns) - poll_phase_ns_) / poll_period_ns_);
    Nanoseconds tick = std::llround(poll_phase_ns_ + k * poll_period_ns_);
    while (tick < t_ns) tick = std::llround(poll_phase_ns_ + (++k) * poll_period_ns_);
    return tick;
  }

  // An acquisition would start at `start`: start it, or answer at once that the sensor is busy.
  // The frame-rate limit is for triggers; the sensor's own free-running frames come at its own
  // rate on its own (drifting) clock, which the validated config keeps above the acquisition time.
  void startAcquisition(std::uint64_t index, Nanoseconds t_trigger_ns, Nanoseconds start,
                        bool own_frame = false) noexcept {
    const bool busy = start < acquisition_end_ns_ ||
                      (!own_frame && tat_ns_ != kNever && start < tat_ns_ - rate_tolerance_ns_);
    if (busy) {
      ++counters_.skipped;
      Packet skipped;
      skipped.t_ns = start;
      skipped.seq = next_seq_++;
      skipped.result.trigger_index = index;
      skipped.result.skipped = true;  // features default: off-sheet
      insertOrdered(outgoing_, std::move(skipped));
      return;
    }
    ++counters_.images;
    tat_ns_ = (tat_ns_ == kNever ? start : std::max(start, tat_ns_)) + rate_period_ns_;
    acquisition_end_ns_ = start + acquisition_ns_;
    started_.push_back({index, t_trigger_ns, start, start + half_acquisition_ns_, start + acquisition_ns_});
  }

  // The image of `a`, at t_S = a.t_mid_ns in (t0, t1]; then its processing and result packet.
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

    Packet packet;
    packet.result.trigger_index = a.index;
    packet.result.features = config_.ideal
                                 ? truth.ideal_features
                                 : applyNoiseAndQuantisation(truth.ideal_features, config_.spec, noise_rng_);
    if (profile_points_ > 0 && !solids_.empty()) solidsProfile(T_B_S, packet.result.profile_mm);
    if (profile_points_ > 0 && packet.result.profile_mm.empty() && truth.seam_index >= 0) {
      profile(models_[static_cast<std::size_t>(truth.seam_index)].lastIntersection(), T_B_S,
              packet.result.profile_mm);
    }
    // Processing, one image at a time, once the image is read out.
    const EmulatedSensorTiming& t = config_.timing;
    const Nanoseconds processing_start = std::max(a.t_end_ns, processing_free_ns_);
    processing_free_ns_ =
        processing_start + msToNs(timing_rng_.uniform(t.processing_min_ms, t.processing_max_ms));
    packet.t_ns = processing_free_ns_;
    packet.seq = next_seq_++;
    insertOrdered(outgoing_, std::move(packet));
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

  // A packet leaves the sensor (`packet.t_ns` its send time): lost, late, held back, or on its way.
  void send(Packet&& packet) noexcept {
    const EmulatedSensorFaults& f = config_.faults;
    // Three draws per packet whatever happens, so one fault's setting leaves the others' draws.
    const bool lost = fault_rng_.bernoulli(f.loss_fraction);
    const bool late = fault_rng_.bernoulli(f.late_fraction);
    const bool reorder = fault_rng_.bernoulli(f.reorder_fraction);
    if (lost) {
      ++counters_.lost;
      return;
    }
    packet.t_ns += result_latency_ns_;
    if (late) {
      ++counters_.late;
      packet.t_ns += late_extra_ns_;
    }
    if (held_) {  // the held packet follows this one
      const Nanoseconds after_ns = packet.t_ns;
      packet.seq = next_seq_++;
      insertOrdered(network_, std::move(packet));
      Packet follower = std::move(*held_);
      held_.reset();
      follower.t_ns = std::min(held_deadline_ns_, std::max(follower.t_ns, after_ns));
      follower.seq = next_seq_++;
      insertOrdered(network_, std::move(follower));
      return;
    }
    if (reorder) {
      ++counters_.reordered;
      held_deadline_ns_ = packet.t_ns + reorder_hold_ns_;
      held_ = std::move(packet);
      return;
    }
    packet.seq = next_seq_++;
    insertOrdered(network_, std::move(packet));
  }

  void receive(SensorResult&& result, Nanoseconds t_cycle_ns) noexcept {
    result.t_received_ns = t_cycle_ns;
    if (results_size_ == results_.size()) {
      results_head_ = (results_head_ + 1) % results_.size();
      --results_size_;
      ++counters_.overflowed;
    }
    results_[(results_head_ + results_size_) % results_.size()] = std::move(result);
    ++results_size_;
  }

  EmulatedSensorConfig config_;
  Pose T_N_S_;
  const ActualRobotModel* actual_;
  std::vector<LaserLineSensorModel> models_;
  Random timing_rng_;
  Random noise_rng_;
  Random fault_rng_;
  Random profile_rng_;
  std::vector<ConvexSolid> solids_;
  std::vector<ConvexSolid> solids_in_S_;

  double poll_period_ns_ = 0.0;  ///< on the controller's clock
  double poll_phase_ns_ = 0.0;
  double frame_period_ns_ = 0.0;  ///< free-running, on the controller's clock
  Nanoseconds fixed_ns_ = 0;
  Nanoseconds acquisition_ns_ = 0;
  Nanoseconds half_acquisition_ns_ = 0;
  Nanoseconds result_latency_ns_ = 0;
  Nanoseconds late_extra_ns_ = 0;
  Nanoseconds reorder_hold_ns_ = 0;
  Nanoseconds rate_period_ns_ = 0;
  Nanoseconds rate_tolerance_ns_ = 0;
  std::size_t profile_points_ = 0;

  std::optional<SensorMode> mode_;
  double frame_origin_ns_ = 0.0;
  std::uint64_t frame_n_ = 0;
  std::uint64_t own_count_ = 0;

  Nanoseconds tat_ns_ = kNever;  ///< the frame timer's theoretical next start (kNever: none yet)
  Nanoseconds acquisition_end_ns_ = kNever;
  Nanoseconds processing_free_ns_ = kNever;

  std::vector<Incoming> incoming_;  ///< ordered by the poll that sees them
  std::vector<Started> started_;    ///< ordered by start (and so by t_S)
  std::vector<Packet> outgoing_;    ///< ordered by send time
  std::vector<Packet> network_;     ///< ordered by arrival
  std::optional<Packet> held_;      ///< a reordered packet waiting for its successor
  Nanoseconds held_deadline_ns_ = 0;
  std::uint64_t next_seq_ = 0;

  std::vector<SensorResult> results_;
  std::size_t results_head_ = 0;
  std::size_t results_size_ = 0;
  std::vector<AcquisitionTruth> truth_;
  std::size_t truth_head_ = 0;  ///< the oldest, once full
  EmulatedSensorCounters counters_;
};

EmulatedSensor::EmulatedSensor(EmulatedCell& cell, const EmulatedCellConfig& config,
                               const ActualRobotModel& actual)
    : cell_(&cell), impl_(std::make_unique<Impl>(config, actual)) {}

EmulatedSensor::~EmulatedSensor() = default;

Result<SensorInfo> EmulatedSensor::info() {
  cell_->catchUp();
  SensorInfo info;
  info.adapter_name = "emulator";
  info.adapter_version = RLW_EMULATOR_VERSION;
  info.spec = impl_->config().spec;
  return info;
}

Status EmulatedSensor::start(SensorMode mode) {
  cell_->catchUp();
  if (impl_->mode()) {
    return Error::format(ErrorKind::kRefused, "the sensor is already started in {} mode; stop() it first",
                         modeName(*impl_->mode()));
  }
  impl_->start(mode, cell_->clock_.now());
  return {};
}

Status EmulatedSensor::stop() {
  cell_->catchUp();
  impl_->stop();
  return {};
}

Result<std::size_t> EmulatedSensor::drainResults(std::span<SensorResult> out) {
  cell_->catchUp();
  return impl_->drain(out);
}

EmulatedSensorCounters EmulatedSensor::counters() const {
  cell_->catchUp();
  return impl_->counters();
}

std::optional<SensorMode> EmulatedSensor::mode() const {
  cell_->catchUp();
  return impl_->mode();
}

void EmulatedSensor::step(Nanoseconds t0_ns, Nanoseconds t1_ns, const LinkState& at_t0,
                          const LinkState& at_t1, std::span<const TriggerEvent> triggers) noexcept {
  impl_->step(t0_ns, t1_ns, at_t0, at_t1, triggers);
}

std::span<const AcquisitionTruth> EmulatedSensor::acquisitions() noexcept { return impl_->acquisitions(); }

void EmulatedSensor::clearAcquisitions() noexcept { impl_->clearAcquisitions(); }

}  // namespace rlw

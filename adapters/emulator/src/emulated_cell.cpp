// emulated_cell.cpp — the emulated cell: creation, the cycle of its parts, the clock and the test
// hooks (rlw/emulator/emulated_cell.hpp).
#include "rlw/emulator/emulated_cell.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <thread>
#include <utility>

#include "in_process_trigger_line.hpp"

namespace rlw {
namespace {

// IClock::sleepUntil refuses times further ahead than this (a likely unit mistake).
constexpr Nanoseconds kLongestSleepNs = 3'600'000'000'000;

}  // namespace

Result<std::unique_ptr<EmulatedCell>> EmulatedCell::create(const EmulatedCellConfig& config,
                                                           WallClock& wall) {
  if (Status valid = config.validate(); !valid.ok()) return valid.error();
  const Result<SimulatedClock> clock =
      SimulatedClock::create(config.motion.cycle_ns, config.time_scale, wall);
  if (!clock.ok()) return clock.error();
  std::unique_ptr<EmulatedCell> cell(new EmulatedCell(config, *clock));
  Result<std::unique_ptr<EmulatedRobot>> robot = EmulatedRobot::create(*cell, config);
  if (!robot.ok()) return robot.error();
  cell->robot_ = std::move(*robot);
  return cell;
}

EmulatedCell::EmulatedCell(const EmulatedCellConfig& config, const SimulatedClock& clock)
    : config_(config),
      actual_(ActualRobotModel::generate(config.robot.geometry, config.actual_model, config.actual_model_seed,
                                         config.actual_model_magnitudes)),
      clock_(clock),
      laser_(new EmulatedLaser(*this, config.door_closed, config.weld_record_capacity)),
      sensor_(new EmulatedSensor(*this, config, actual_)),
      door_closed_(config.door_closed) {}

EmulatedCell::~EmulatedCell() = default;

void EmulatedCell::catchUp() noexcept {
  for (std::uint64_t behind = clock_.cyclesBehind(); behind > 0; --behind) step();
}

void EmulatedCell::step() noexcept {
  const Nanoseconds t_start_ns = clock_.now();
  const Nanoseconds t_end_ns = t_start_ns + clock_.cycleNs();
  const EmulatedJointPort& arm = robot_->jointPort();
  const EmulatedSensor::LinkState at_start{arm.linkJoints(), arm.linkVelocities()};
  const Nanoseconds cycle_wall_ns = route_input_ != nullptr && clock_.timeScale() > 0.0 ? clock_.scaledWallNs() : 0;
  robot_->step(t_end_ns);
  clock_.advance();
  // The controller's process outputs are wired to the laser controller.
  laser_->applyEquipment(arm.processOutputs().equipment, arm.processOutputs().arm_moving);
  if (laser_->firing()) {
    const Pose T_B_L = actual_.dgm(arm.linkJoints()) * config_.T_N_L;
    laser_->record(t_end_ns, T_B_L.position(), -T_B_L.transformVector(Eigen::Vector3d::UnitZ()));
  }
  const EmulatedSensor::LinkState at_end{arm.linkJoints(), arm.linkVelocities()};
  if (route_input_ == nullptr) {
    sensor_->step(t_start_ns, t_end_ns, at_start, at_end, robot_->cycleTriggers(), {});
    return;
  }
  receiveRouted(robot_->cycleTriggers().size(), cycle_wall_ns);
  // In lockstep the model times the datagram's way; following the wall clock, the reading does.
  const std::span<const Nanoseconds> arrivals =
      clock_.timeScale() > 0.0 ? std::span<const Nanoseconds>(routed_at_ns_) : std::span<const Nanoseconds>();
  sensor_->step(t_start_ns, t_end_ns, at_start, at_end, routed_, arrivals);
}

void EmulatedCell::routeTriggers(ITriggerOutput& output, ITriggerInput& input) {
  catchUp();
  const std::size_t per_cycle =
      static_cast<std::size_t>(std::ceil(kMaxTriggerRateHz * nsToSeconds(config_.motion.cycle_ns))) + 2;
  // Room for a cycle's triggers and as many stragglers of earlier cycles: no allocation in step().
  routed_.reserve(2 * per_cycle);
  routed_at_ns_.reserve(2 * per_cycle);
  robot_->trigger_line_->routeThrough(&output);
  route_input_ = &input;
}

TriggerRouteCounters EmulatedCell::triggerRouteCounters() {
  catchUp();
  TriggerRouteCounters c = route_counters_;
  c.latency = route_latency_.spread();
  c.cycle_lateness = route_lateness_.spread();
  c.link = route_link_.spread();
  return c;
}

void EmulatedCell::SpreadSums::add(Nanoseconds d_ns) noexcept {
  min_ns = n == 0 ? d_ns : std::min(min_ns, d_ns);
  max_ns = n == 0 ? d_ns : std::max(max_ns, d_ns);
  sum_ns += static_cast<double>(d_ns);
  sum_sq_ns2 += static_cast<double>(d_ns) * static_cast<double>(d_ns);
  ++n;
}

TriggerRouteCounters::Spread EmulatedCell::SpreadSums::spread() const noexcept {
  TriggerRouteCounters::Spread s;
  if (n == 0) return s;
  s.min_ns = min_ns;
  s.max_ns = max_ns;
  s.mean_ns = sum_ns / static_cast<double>(n);
  s.sd_ns = std::sqrt(std::max(0.0, sum_sq_ns2 / static_cast<double>(n) - s.mean_ns * s.mean_ns));
  return s;
}

void EmulatedCell::receiveRouted(std::size_t sent, Nanoseconds cycle_wall_ns) noexcept {
  routed_.clear();
  routed_at_ns_.clear();
  route_counters_.sent += sent;
  const bool timed = clock_.timeScale() > 0.0;
  // The wait is on the real link: the steady clock, whatever wall clock the simulation follows.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::nanoseconds(kRouteWaitNs);
  // Reads what has arrived; waits while fewer triggers have been read than sent, up to the deadline.
  while (routed_.size() < routed_.capacity()) {
    const std::optional<TriggerEvent> trigger = route_input_->receive();
    if (!trigger) {
      if (route_counters_.received >= route_counters_.sent) break;
      if (std::chrono::steady_clock::now() >= deadline) {
        route_counters_.missing += route_counters_.sent - route_counters_.received;
        route_counters_.received = route_counters_.sent;  // a straggler is counted again when it comes
        break;
      }
      std::this_thread::yield();
      continue;
    }
    const Nanoseconds at_ns = timed ? clock_.scaledWallNs() : 0;
    routed_.push_back(*trigger);
    routed_at_ns_.push_back(at_ns);
    ++route_counters_.received;
    if (timed) {
      route_latency_.add(at_ns - trigger->t_ns);
      route_lateness_.add(cycle_wall_ns - trigger->t_ns);
      route_link_.add(at_ns - cycle_wall_ns);
    }
  }
}

Nanoseconds EmulatedCell::now() {
  catchUp();
  return clock_.now();
}

Status EmulatedCell::sleepUntil(Nanoseconds t_ns) {
  catchUp();
  if (t_ns - clock_.now() > kLongestSleepNs) {
    return Error::format(ErrorKind::kInvalidArgument,
                         "sleepUntil {} s is {} s ahead of the controller time; at most an hour is allowed",
                         nsToSeconds(t_ns), nsToSeconds(t_ns - clock_.now()));
  }
  while (clock_.now() < t_ns) {
    clock_.paceNextCycle();
    step();
  }
  return {};
}

void EmulatedCell::pressEmergencyStop() {
  catchUp();
  emergency_stop_ = true;
  robot_->setEmergencyStop(true);
  laser_->setInterlocks(door_closed_, emergency_stop_);
}

void EmulatedCell::releaseEmergencyStop() {
  catchUp();
  emergency_stop_ = false;
  robot_->setEmergencyStop(false);
  laser_->setInterlocks(door_closed_, emergency_stop_);
}

void EmulatedCell::setDoorClosed(bool closed) {
  catchUp();
  door_closed_ = closed;
  laser_->setInterlocks(door_closed_, emergency_stop_);
}

std::span<const WeldSample> EmulatedCell::weldRecord() {
  catchUp();
  return laser_->record_;
}

std::size_t EmulatedCell::weldSamplesDropped() {
  catchUp();
  return laser_->record_dropped_;
}

void EmulatedCell::clearWeldRecord() {
  catchUp();
  laser_->record_.clear();
  laser_->record_dropped_ = 0;
}

Pose EmulatedCell::actualToolPose(const Pose& T_N_T) {
  catchUp();
  return actual_.dgm(robot_->jointPort().linkJoints()) * T_N_T;
}

std::span<const AcquisitionTruth> EmulatedCell::acquisitions() {
  catchUp();
  return sensor_->acquisitions();
}

std::optional<AcquisitionTruth> EmulatedCell::latestAcquisition(std::uint64_t index) {
  const std::span<const AcquisitionTruth> all = acquisitions();
  const auto it = std::find_if(all.rbegin(), all.rend(),
                               [&](const AcquisitionTruth& a) { return a.trigger_index == index; });
  if (it == all.rend()) return std::nullopt;
  return *it;
}

Result<Pose> EmulatedCell::firstSeamMidpoint() const {
  if (config_.seams.empty()) return Error(ErrorKind::kNotFound, "the emulated cell's scene has no seam");
  const SeamModel& seam = config_.seams.front();
  return seam.frame(seam.locationAtArcLength(0.5 * seam.length()));
}

void EmulatedCell::clearAcquisitions() {
  catchUp();
  sensor_->clearAcquisitions();
}

}  // namespace rlw

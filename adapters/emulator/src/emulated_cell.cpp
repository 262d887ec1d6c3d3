// emulated_cell.cpp — the emulated cell: creation, the cycle of its parts, the clock and the test
// hooks (rlw/emulator/emulated_cell.hpp).
#include "rlw/emulator/emulated_cell.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <thread>
#include <utility>

#include <fmt/format.h>

#include "in_process_trigger_line.hpp"

namespace rlw {
namespace {

// IClock::sleepUntil refuses times further ahead than this (a likely unit mistake).
constexpr Nanoseconds kLongestSleepNs = 3'600'000'000'000;

// What a cell made from the config is, for the two halves of a split cell to compare: everything
// the command line of `rlw serve` and a test cell's conditions can change (the rest is the code's).
std::string keyOf(const EmulatedCellConfig& c) {
  const EmulatedSensorTiming& t = c.sensor.timing;
  const EmulatedSensorFaults& f = c.sensor.faults;
  return fmt::format("{} seed {}, model {}/{}, cycle {} ns, {}+{} parts, sensor {} ms{}, faults {}/{}/{}/{}/{}",
                     c.robot.name, c.seed, static_cast<int>(c.actual_model), c.actual_model_seed, c.motion.cycle_ns,
                     c.seams.size(), c.solids.size(), t.fixed_latency_ms, c.sensor.ideal ? " ideal" : "",
                     f.loss_fraction, f.late_fraction, f.reorder_fraction, f.outage_ms, f.outage_period_ms);
}

// The most triggers one cycle can send: the trigger rate's limit, and two more.
std::size_t triggersPerCycle(const EmulatedCellConfig& c) {
  return static_cast<std::size_t>(std::ceil(kMaxTriggerRateHz * nsToSeconds(c.motion.cycle_ns))) + 2;
}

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
      door_closed_(config.door_closed),
      world_key_(keyOf(config)) {}

EmulatedCell::~EmulatedCell() = default;

void EmulatedCell::catchUp() noexcept {
  for (std::uint64_t behind = clock_.cyclesBehind(); behind > 0; --behind) step();
}

void EmulatedCell::flushWorld() {
  if (world_ == nullptr || world_step_.cycles.empty()) return;
  const Status sent = world_->follow(world_step_);
  world_step_.cycles.clear();
  world_step_triggers_ = 0;
  if (!sent.ok()) {
    ++world_failures_;
    world_error_ = sent.error().describe();
  }
}

void EmulatedCell::step() noexcept {
  const Nanoseconds t_start_ns = clock_.now();
  const Nanoseconds t_end_ns = t_start_ns + clock_.cycleNs();
  const EmulatedJointPort& arm = robot_->jointPort();
  const EmulatedSensor::LinkState at_start{arm.linkJoints(), arm.linkVelocities()};
  const Nanoseconds cycle_wall_ns = (route_input_ != nullptr || world_ != nullptr) && routeTimed() ? routeWallNs() : 0;
  robot_->step(t_end_ns);
  clock_.advance();
  // The controller's process outputs are wired to the laser controller.
  laser_->applyEquipment(arm.processOutputs().equipment, arm.processOutputs().arm_moving);
  if (laser_->firing()) {
    const Pose T_B_L = actual_.dgm(arm.linkJoints()) * config_.T_N_L;
    laser_->record(t_end_ns, T_B_L.position(), -T_B_L.transformVector(Eigen::Vector3d::UnitZ()));
  }
  const EmulatedSensor::LinkState at_end{arm.linkJoints(), arm.linkVelocities()};
  if (world_ != nullptr) {
    // The robot's half: the sensor PC's half takes the images of the cycle (reserved: no allocation).
    remote::WorldStep::Cycle& c = world_step_.cycles.emplace_back();
    c.t0_ns = t_start_ns;
    c.t1_ns = t_end_ns;
    c.q0_rad = at_start.q_rad;
    c.qd0_rad_s = at_start.qd_rad_s;
    c.q1_rad = at_end.q_rad;
    c.qd1_rad_s = at_end.qd_rad_s;
    c.triggers_sent = static_cast<std::uint32_t>(robot_->cycleTriggers().size());
    c.wall_ns = cycle_wall_ns;
    world_step_triggers_ += c.triggers_sent;
    // Following the wall clock every cycle; in lockstep before the sensor PC's socket could hold
    // more datagrams than it keeps.
    if (clock_.timeScale() > 0.0 || world_step_.cycles.size() >= kWorldBatchCycles ||
        world_step_triggers_ >= kWorldBatchTriggers) {
      flushWorld();
    }
    return;
  }
  if (route_input_ == nullptr) {
    sensor_->step(t_start_ns, t_end_ns, at_start, at_end, robot_->cycleTriggers(), {});
    return;
  }
  // The wait is on the real link: the steady clock, whatever wall clock the simulation follows.
  receiveRouted(robot_->cycleTriggers().size(), t_end_ns, cycle_wall_ns,
                std::chrono::steady_clock::now() + std::chrono::nanoseconds(kRouteWaitNs));
  // In lockstep the model times the datagram's way; following the wall clock, the reading does.
  const std::span<const Nanoseconds> arrivals =
      clock_.timeScale() > 0.0 ? std::span<const Nanoseconds>(routed_at_ns_) : std::span<const Nanoseconds>();
  sensor_->step(t_start_ns, t_end_ns, at_start, at_end, routed_, arrivals);
}

void EmulatedCell::routeTriggers(ITriggerOutput& output, ITriggerInput& input) {
  catchUp();
  // Room for a cycle's triggers and as many stragglers of earlier cycles: no allocation in step().
  routed_.reserve(2 * triggersPerCycle(config_));
  routed_at_ns_.reserve(2 * triggersPerCycle(config_));
  robot_->trigger_line_->routeThrough(&output);
  route_input_ = &input;
}

void EmulatedCell::sendWorldThrough(ITriggerOutput& output, IWorldLink& world) {
  world_step_.cell_key = world_key_;
  world_step_.time_scale = clock_.timeScale();
  world_step_.wall_start_ns = clock_.wallStartNs();
  world_step_.cycles.reserve(kWorldBatchCycles);
  robot_->trigger_line_->routeThrough(&output);
  world_ = &world;
  // Following the wall clock, the cycles since the cell was made go to the sensor PC's half too.
  catchUp();
  flushWorld();
}

Status EmulatedCell::followWorldFrom(ITriggerInput& input) {
  if (clock_.timeScale() != 0.0) {
    return Error::format(ErrorKind::kRefused,
                         "the sensor PC's half of a split cell keeps the robot's time: make it with time_scale 0, "
                         "not {}",
                         clock_.timeScale());
  }
  routed_.reserve(2 * triggersPerCycle(config_));
  routed_at_ns_.reserve(2 * triggersPerCycle(config_));
  while (input.receive()) {
  }
  route_input_ = &input;
  lookahead_.reset();
  follower_ = true;
  return {};
}

Result<Nanoseconds> EmulatedCell::followWorld(const remote::WorldStep& step) {
  if (!follower_) {
    return Error(ErrorKind::kRefused, "this cell is not the sensor PC's half of a split cell: it steps on its own");
  }
  if (step.cell_key != world_key_) {
    return Error::format(ErrorKind::kInvalidArgument,
                         "another cell: the robot's half is {}, this sensor PC's half {}",
                         step.cell_key, world_key_);
  }
  // Following the wall clock, the robot's time base must be this machine's steady clock (the two
  // halves run on one machine): its start no later than now and no more than 2^50 ns (13 days) ago.
  constexpr Nanoseconds kLongestRunNs = Nanoseconds{1} << 50;
  const Nanoseconds steady_now_ns = clock_.wallNowNs();
  if (step.time_scale > 0.0 &&
      (step.wall_start_ns > steady_now_ns || steady_now_ns - step.wall_start_ns > kLongestRunNs)) {
    return Error::format(ErrorKind::kInvalidArgument,
                         "the robot's half started at {} ns of the steady clock, this machine's is at {} ns: "
                         "in real time both halves run on one machine",
                         step.wall_start_ns, steady_now_ns);
  }
  const Nanoseconds cycle_ns = clock_.cycleNs();
  const std::size_t per_cycle = triggersPerCycle(config_);
  for (std::size_t i = 0; i < step.cycles.size(); ++i) {
    const remote::WorldStep::Cycle& c = step.cycles[i];
    const Nanoseconds t0_ns = clock_.now() + static_cast<Nanoseconds>(i) * cycle_ns;
    if (c.t0_ns != t0_ns || c.t1_ns != t0_ns + cycle_ns) {
      return Error::format(ErrorKind::kInvalidArgument,
                           "world cycle {} runs from {} to {} ns: the sensor PC's half expects {} to {} ns (one "
                           "cycle of {} ns after the other from its time)",
                           i, c.t0_ns, c.t1_ns, t0_ns, t0_ns + cycle_ns, cycle_ns);
    }
    if (c.triggers_sent > per_cycle) {
      return Error::format(ErrorKind::kInvalidArgument, "world cycle {} sent {} triggers: a cycle sends at most {}", i,
                           c.triggers_sent, per_cycle);
    }
  }
  follow_scale_ = step.time_scale;
  follow_wall_start_ns_ = step.wall_start_ns;
  follow_step_end_ns_ = step.cycles.empty() ? clock_.now() : step.cycles.back().t1_ns;
  // One wait for the whole step: the datagrams of its cycles were sent before it, and a step that
  // announces triggers that never come holds the sensor PC up kRouteWaitNs at most, not per cycle.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::nanoseconds(kRouteWaitNs);
  for (const remote::WorldStep::Cycle& c : step.cycles) {
    receiveRouted(c.triggers_sent, c.t1_ns, routeTimed() ? c.wall_ns : 0, deadline);
    const std::span<const Nanoseconds> arrivals =
        routeTimed() ? std::span<const Nanoseconds>(routed_at_ns_) : std::span<const Nanoseconds>();
    sensor_->step(c.t0_ns, c.t1_ns, {c.q0_rad, c.qd0_rad_s}, {c.q1_rad, c.qd1_rad_s}, routed_, arrivals);
    clock_.advance();
  }
  return clock_.now();
}

bool EmulatedCell::routeTimed() const noexcept {
  return follower_ ? follow_scale_ > 0.0 : clock_.timeScale() > 0.0;
}

Nanoseconds EmulatedCell::routeWallNs() noexcept {
  return follower_ ? followScaledNs(clock_.wallNowNs()) : clock_.scaledWallNs();
}

Nanoseconds EmulatedCell::followScaledNs(Nanoseconds steady_ns) const noexcept {
  return static_cast<Nanoseconds>(
      std::llround(static_cast<double>(steady_ns - follow_wall_start_ns_) * follow_scale_));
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

void EmulatedCell::receiveRouted(std::size_t sent, Nanoseconds t_end_ns, Nanoseconds cycle_wall_ns,
                                 std::chrono::steady_clock::time_point deadline) noexcept {
  routed_.clear();
  routed_at_ns_.clear();
  route_counters_.sent += sent;
  awaited_ += sent;
  const bool timed = routeTimed();
  // Reads until the cycle's triggers have been read (what is on the socket beyond them is the later
  // cycles' — the sensor PC's half reads a world step's cycles one after the other), or, waiting,
  // up to the deadline; those not read by then are missing. A straggler — a trigger of a cycle that
  // gave up on it, sent before that cycle's end — goes to the sensor with this cycle's triggers.
  while (routed_.size() < routed_.capacity() && awaited_ > 0) {
    std::optional<TriggerEvent> trigger;
    std::optional<Nanoseconds> arrival;
    if (lookahead_) {
      trigger = lookahead_;
      arrival = lookahead_arrival_ns_;
      lookahead_.reset();
    } else {
      trigger = route_input_->receive();
      if (trigger && follower_) arrival = route_input_->arrivalSteadyNs();
    }
    if (trigger && follower_) {
      // The sensor PC's half holds a whole step's datagrams: one sent after this cycle is a later
      // cycle's, and then this cycle's own were lost (the link keeps their order); one that no
      // cycle of the step sent is not the controller's.
      if (trigger->t_ns < 0 || trigger->t_ns >= follow_step_end_ns_) {
        ++route_counters_.foreign;
        continue;
      }
      if (trigger->t_ns >= t_end_ns) {
        lookahead_ = trigger;
        lookahead_arrival_ns_ = arrival;
        route_counters_.missing += awaited_;
        stragglers_ += awaited_;
        straggler_before_ns_ = t_end_ns;
        awaited_ = 0;
        break;
      }
    }
    if (!trigger) {
      if (std::chrono::steady_clock::now() >= deadline) {
        route_counters_.missing += awaited_;
        stragglers_ += awaited_;
        straggler_before_ns_ = t_end_ns;
        awaited_ = 0;
        break;
      }
      std::this_thread::yield();
      continue;
    }
    // The sensor PC's half times a trigger by its datagram's arrival where the socket knows it (it
    // reads a cycle's datagrams only once the cycle's world step has come).
    const Nanoseconds at_ns = !timed ? 0 : arrival ? followScaledNs(*arrival) : routeWallNs();
    routed_.push_back(*trigger);
    routed_at_ns_.push_back(at_ns);
    ++route_counters_.received;
    if (stragglers_ > 0 && trigger->t_ns < straggler_before_ns_) {
      --stragglers_;
    } else {
      --awaited_;
    }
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
  if (follower_) {
    return Error(ErrorKind::kRefused,
                 "the sensor PC's half of a split cell keeps the robot's time: it steps only through followWorld");
  }
  if (t_ns - clock_.now() > kLongestSleepNs) {
    return Error::format(ErrorKind::kInvalidArgument,
                         "sleepUntil {} s is {} s ahead of the controller time; at most an hour is allowed",
                         nsToSeconds(t_ns), nsToSeconds(t_ns - clock_.now()));
  }
  while (clock_.now() < t_ns) {
    clock_.paceNextCycle();
    step();
  }
  flushWorld();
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

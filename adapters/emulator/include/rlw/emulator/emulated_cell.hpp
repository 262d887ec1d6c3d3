// rlw/emulator/emulated_cell.hpp — EmulatedCell: the deterministic emulated welding cell, the
// reference every adapter is measured against (docs/emulator.md; thesis 2.3, 3.5.4).
//
// It owns the cell's parts and steps them together, one 4 ms controller cycle at a time, on its
// SimulatedClock: the robot (EmulatedRobot: the controller runtime — setpoint generator, streams,
// triggers — over the emulated joint level of joint controller, elastic links and encoders), then
// the laser (EmulatedLaser: the controller's process outputs of the cycle, the interlocks, the weld
// record of the actual focal point), then the sensor (EmulatedSensor: the
// cycle's triggers, the images whose acquisition time t_S fell in the cycle, the result packets that
// arrived by its end). The controller uses the nominal model; the actual model of the config
// (ActualRobotModel) turns the link angles the arm really has into the poses of its tools in the
// scene: T_B_T^a = DGM^a(q_l) · T_N_T. The cell is the IClock of its parts.
//
// A cell may also be one half of a cell split over two processes (sendWorldThrough: the robot's
// half; followWorldFrom: the sensor PC's half, stepped by the robot's half's world; docs/emulator.md,
// "A cell in two processes").
//
// The test hooks (emergency stop, door, weld record, actual tool poses, the truth of every sensor
// image) are on the cell, not on the interfaces: they stand for the world around the controller.
// Every call, hooks included, first catches the simulation up to the wall clock (a no-op at
// time_scale 0). Given the same calls at the same simulated times and the same seed, every number
// is the same, at every time_scale.
#pragma once

#include <chrono>
#include <cstddef>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "rlw/core/result.hpp"
#include "rlw/emulator/acquisition_truth.hpp"
#include "rlw/emulator/emulated_cell_config.hpp"
#include "rlw/emulator/emulated_laser.hpp"
#include "rlw/emulator/emulated_robot.hpp"
#include "rlw/emulator/emulated_sensor.hpp"
#include "rlw/emulator/i_world_link.hpp"
#include "rlw/emulator/simulated_clock.hpp"
#include "rlw/emulator/trigger_route_counters.hpp"
#include "rlw/emulator/wall_clock.hpp"
#include "rlw/emulator/weld_sample.hpp"
#include "rlw/controller/i_trigger_input.hpp"
#include "rlw/controller/i_trigger_output.hpp"
#include "rlw/interfaces/i_clock.hpp"
#include "rlw/kinematics/actual_robot_model.hpp"

namespace rlw {

class EmulatedCell final : public IClock {
 public:
  /// A cell at controller time 0, the arm at rest at config.q_initial_rad without power.
  /// kInvalidArgument when the config does not validate. `wall` is the clock a positive
  /// time_scale follows; it must outlive the cell.
  static Result<std::unique_ptr<EmulatedCell>> create(const EmulatedCellConfig& config,
                                                      WallClock& wall = steadyWallClock());
  ~EmulatedCell() override;
  EmulatedCell(const EmulatedCell&) = delete;
  EmulatedCell& operator=(const EmulatedCell&) = delete;

  EmulatedRobot& robot() noexcept { return *robot_; }
  EmulatedLaser& laser() noexcept { return *laser_; }
  EmulatedSensor& sensor() noexcept { return *sensor_; }
  const EmulatedCellConfig& config() const noexcept { return config_; }
  const ActualRobotModel& actualModel() const noexcept { return actual_; }

  /// The controller time, a whole number of cycles.
  Nanoseconds now() override;
  /// Steps the cell cycle by cycle until the controller time has reached `t_ns` (the first cycle
  /// boundary at or after it), pacing against the wall clock at a positive time_scale.
  /// kInvalidArgument for a time more than an hour ahead.
  Status sleepUntil(Nanoseconds t_ns) override;

  /// How long, of real (steady-clock) time, a cycle waits for the triggers it sent through a route.
  static constexpr Nanoseconds kRouteWaitNs = 200'000'000;
  /// Routes the triggers through a real link, from the next cycle on: every trigger the controller
  /// runtime sends also leaves through `output` (UdpTriggerOutput: a datagram on a socket), and the
  /// sensor PC reads its triggers from `input` (UdpTriggerInput) instead of taking them inside the
  /// cell. Each cycle waits, up to kRouteWaitNs of real (steady-clock) time, until as many triggers as were sent
  /// have been read (TriggerRouteCounters::missing counts the rest). At time_scale 0 the datagram's
  /// way is then still the cell's model (fixed latency, network, the sensor's poll: every figure
  /// is that of the cell without the route, bit for bit); at a positive time_scale a trigger
  /// arrives at the sensor PC when it is read, on the scaled wall clock, plus the fixed latency
  /// (controller output and encoder timing): the network's part is the real link's. Both must
  /// outlive the cell; routing again replaces the route.
  void routeTriggers(ITriggerOutput& output, ITriggerInput& input);
  TriggerRouteCounters triggerRouteCounters();

  // A cell split over two processes (docs/emulator.md, "A cell in two processes"): the robot's half
  // (`rlw serve --robot-only`) and the sensor PC's half (`--sensor-only`), each a cell made alike.
  /// At most this many cycles go in one world step in lockstep, and a step goes as soon as its
  /// cycles have sent this many triggers (fewer datagrams than a socket keeps unread).
  static constexpr std::size_t kWorldBatchCycles = 32;
  static constexpr std::size_t kWorldBatchTriggers = 48;
  /// What the cell is — arm, seeds, cycle, the sensor's timing and faults —: two cells made alike
  /// have the same key, and the sensor PC's half follows only the world of its own key.
  const std::string& worldKey() const noexcept { return world_key_; }
  /// Makes this cell the robot's half, from its first cycle on (at a positive time_scale the cycles
  /// since the cell was made are sent at once): every trigger the controller runtime
  /// sends leaves through `output` (a datagram to the sensor PC's half) and its own sensor is no
  /// longer stepped; the cycles it steps — the arm's true link states at both ends, the triggers
  /// sent — go to the sensor PC's half through `world`: at a positive time_scale every cycle, in
  /// lockstep kWorldBatchCycles at a time and at the end of every sleepUntil, so that the sensor
  /// PC's half has the robot's time whenever the cell answers a call. Both must outlive the cell.
  void sendWorldThrough(ITriggerOutput& output, IWorldLink& world);
  /// World steps that failed (the sensor PC's half gone or refusing them), and the last one's error.
  std::size_t worldLinkFailures() const noexcept { return world_failures_; }
  const std::string& lastWorldLinkError() const noexcept { return world_error_; }
  /// Makes this cell the sensor PC's half: it keeps the robot's time and steps only through
  /// followWorld, its sensor PC reading the triggers from `input` (the route of routeTriggers, at
  /// the robot's time base). Its time_scale must be 0 (kRefused otherwise, nothing changed).
  /// `input` must outlive the cell; datagrams waiting on it are dropped.
  Status followWorldFrom(ITriggerInput& input);
  /// Steps the sensor PC's half through the robot's cycles: for each, the triggers sent in it are
  /// read from the input (waited for up to kRouteWaitNs of real time for the whole step, then
  /// missing), and the sensor
  /// takes its images at the actual pose from the cycle's link states. Returns the controller time
  /// after them. kRefused when the cell is not the sensor PC's half; kInvalidArgument, with nothing
  /// stepped, for another cell's key or cycles that are not one cycle long each, one after the
  /// other from this cell's time, or send more triggers than a cycle can.
  Result<Nanoseconds> followWorld(const remote::WorldStep& step);

  // Test hooks: the world around the controller.
  /// Engages the emergency stop: the robot stops on its emergency ramp, then its power drops; the
  /// laser's interlock opens (light off at once).
  void pressEmergencyStop();
  /// Releases it; power stays off until IRobot::enablePower.
  void releaseEmergencyStop();
  /// Closes or opens the laser station's door (an interlock; opening it stops the light at once).
  void setDoorClosed(bool closed);
  /// The weld record, oldest first (WeldSample); the span stays valid until clearWeldRecord().
  std::span<const WeldSample> weldRecord();
  /// Weld samples not recorded because the record was full (config.weld_record_capacity).
  std::size_t weldSamplesDropped();
  void clearWeldRecord();
  /// T_B_T^a: where a tool T_N_T really is, in B: the actual model's DGM of the link angles the
  /// arm really has (not what the encoders measure), times T_N_T.
  Pose actualToolPose(const Pose& T_N_T);
  /// The truth of the sensor's last config.sensor.truth_capacity images (AcquisitionTruth), oldest
  /// first; the span stays valid until the next call into the cell.
  std::span<const AcquisitionTruth> acquisitions();
  /// The latest image whose result carries `index` (a free-running run after a triggered one
  /// numbers its images from 0 again); nullopt when no kept image has it.
  std::optional<AcquisitionTruth> latestAcquisition(std::uint64_t index);
  void clearAcquisitions();
  /// The seam frame G at half the length of the scene's first seam: where a sensor rests over a
  /// straight seam for the sine experiment (thesis 6.5.2), x along the seam. kNotFound when the
  /// scene has no seam.
  Result<Pose> firstSeamMidpoint() const;

 private:
  friend class EmulatedRobot;
  friend class EmulatedLaser;
  friend class EmulatedSensor;
  EmulatedCell(const EmulatedCellConfig& config, const SimulatedClock& clock);

  /// At a positive time_scale, steps until the simulation has caught up with the wall clock.
  void catchUp() noexcept;
  /// One controller cycle of every part.
  void step() noexcept;
  /// The triggers of a cycle through the route: into routed_ (and their readings, routed_at_ns_);
  /// `t_end_ns`: the cycle's end; `cycle_wall_ns`: the scaled wall clock when the cycle began;
  /// `deadline`: how long to wait for triggers not yet read (the steady clock).
  void receiveRouted(std::size_t sent, Nanoseconds t_end_ns, Nanoseconds cycle_wall_ns,
                     std::chrono::steady_clock::time_point deadline) noexcept;
  /// The scaled wall clock of the route's readings: the cell's, or the robot's half's when following.
  Nanoseconds routeWallNs() noexcept;
  /// A steady-clock time on the robot's half's scaled wall clock (the sensor PC's half).
  Nanoseconds followScaledNs(Nanoseconds steady_ns) const noexcept;
  bool routeTimed() const noexcept;
  /// The robot's half: sends the cycles stepped since the last world step.
  void flushWorld();

  // Sums of a duration over the triggers received (TriggerRouteCounters::Spread).
  struct SpreadSums {
    std::uint64_t n = 0;
    Nanoseconds min_ns = 0;
    Nanoseconds max_ns = 0;
    double sum_ns = 0.0;
    double sum_sq_ns2 = 0.0;
    void add(Nanoseconds d_ns) noexcept;
    TriggerRouteCounters::Spread spread() const noexcept;
  };

  EmulatedCellConfig config_;
  ActualRobotModel actual_;
  SimulatedClock clock_;
  std::unique_ptr<EmulatedRobot> robot_;
  std::unique_ptr<EmulatedLaser> laser_;
  std::unique_ptr<EmulatedSensor> sensor_;
  bool door_closed_;
  bool emergency_stop_ = false;

  ITriggerInput* route_input_ = nullptr;
  std::vector<TriggerEvent> routed_;     ///< a cycle's triggers read from the route (reserved once)
  std::vector<Nanoseconds> routed_at_ns_;  ///< when each was read, on the scaled wall clock
  TriggerRouteCounters route_counters_;
  std::size_t awaited_ = 0;      ///< triggers sent that the route has not read yet
  std::size_t stragglers_ = 0;   ///< triggers counted missing that may still come
  Nanoseconds straggler_before_ns_ = 0;  ///< they were sent before this time
  SpreadSums route_latency_;
  SpreadSums route_lateness_;
  SpreadSums route_link_;

  std::string world_key_;
  IWorldLink* world_ = nullptr;    ///< the robot's half: where its cycles go
  remote::WorldStep world_step_;   ///< the cycles not yet sent (reserved once)
  std::size_t world_step_triggers_ = 0;  ///< the triggers they sent
  std::size_t world_failures_ = 0;
  std::string world_error_;
  bool follower_ = false;          ///< the sensor PC's half
  double follow_scale_ = 0.0;      ///< the robot's half's time base (WorldStep)
  Nanoseconds follow_wall_start_ns_ = 0;
  Nanoseconds follow_step_end_ns_ = 0;   ///< the end of the world step being followed
  std::optional<TriggerEvent> lookahead_;  ///< a later cycle's trigger, read early
  std::optional<Nanoseconds> lookahead_arrival_ns_;
};

}  // namespace rlw

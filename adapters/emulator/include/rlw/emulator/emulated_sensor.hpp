// rlw/emulator/emulated_sensor.hpp — EmulatedSensor: the emulated cell's laser-line seam sensor, an
// ISensor (thesis 2.2.3 the Falldorf sensor, 2.4.4 the Communicator, 3.5.2 the laser-line model,
// 6.5.1 triggering and the time delay ΔT).
//
// It is the sensor PC's runtime (rlw/falldorf/sensor_pc_runtime.hpp, what a Falldorf sensor PC
// runs) over the emulated image processing (EmulatedInspectorPort), with the network between the
// sensor PC and the controller emulated on both ways: the trigger datagrams and the sensor PC's
// polling for them, the result packets and their faults, the controller's reading of its socket.
//
// Every image applies the laser-line model (LaserLineSensorModel) to the scene's seams at the
// sensor's ACTUAL pose at the true acquisition time t_S:
//   T_B_S^a(t_S) = DGM^a(q_l(t_S)) · T_N_S,
// DGM^a the cell's actual model, T_N_S the sensor tool as mounted (EmulatedCellConfig), q_l the
// link angles (the elastic links, not the encoders), interpolated between the two controller cycle
// ends around t_S by the cubic Hermite of their positions and velocities. With several seams the
// result is the first on which the sensor is onsheet. Noise and quantisation (eq. 3.27) come from
// a stream seeded by the cell's seed, unless EmulatedSensorConfig::ideal.
//
// Triggered (SensorMode::kTriggered): the robot's trigger events reach the sensor inside the cell
// (the host's trigger stream is not touched); each trigger the sensor sees while started gives one
// result with that trigger's index, its timing as EmulatedSensorTiming says. A trigger whose
// acquisition would start while the sensor is busy (frame-rate limit, or the previous acquisition
// still running) gives a result with `skipped` set and off-sheet features, sent at once.
// Free-running (kFreeRunning): the sensor acquires on its own clock at free_running_rate_hz from a
// seeded phase, ignores triggers and numbers its results from 0.
//
// Results reach the controller as packets: lost, late or reordered, or held back by an outage of
// the sensor PC, as EmulatedSensorFaults says.
// The controller reads its socket once per cycle, so SensorResult::t_received_ns is the first
// cycle boundary at or after a packet's arrival. drainResults gives the oldest first from a ring of
// result_capacity that drops (and counts) the oldest when full.
//
// start() twice is refused (kRefused). stop() takes effect at the controller time of the call:
// triggers seen later are ignored and free-running stops; an image whose trigger the sensor had
// seen before is finished, and every result already made or in flight still arrives and can be
// drained after the stop. Every call first catches the cell's simulation up to the wall clock.
#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <span>

#include "rlw/emulator/acquisition_truth.hpp"
#include "rlw/emulator/emulated_inspector_port.hpp"
#include "rlw/interfaces/i_sensor.hpp"
#include "rlw/interfaces/trigger_event.hpp"
#include "rlw/kinematics/joint_vector.hpp"

namespace rlw {

class EmulatedCell;
struct EmulatedCellConfig;
class ActualRobotModel;

/// What the sensor has done since the cell was made.
struct EmulatedSensorCounters {
  std::size_t triggers_received = 0;  ///< triggers seen while started in triggered mode
  std::size_t images = 0;             ///< acquisitions started (triggered and free-running)
  std::size_t skipped = 0;            ///< triggers answered with a skipped result (sensor busy)
  std::size_t lost = 0;               ///< result packets lost (EmulatedSensorFaults::loss_fraction)
  std::size_t late = 0;               ///< result packets delayed by late_extra_ms
  std::size_t reordered = 0;          ///< result packets held back to go after their successor (at most kReorderHoldMs)
  std::size_t overflowed = 0;         ///< results dropped because the result ring was full
  /// Results made while the sensor PC did not answer (EmulatedSensorFaults::outage_ms): each also
  /// counted as lost or as late.
  std::size_t withheld = 0;
};

class EmulatedSensor final : public ISensor {
 public:
  ~EmulatedSensor() override;
  EmulatedSensor(const EmulatedSensor&) = delete;
  EmulatedSensor& operator=(const EmulatedSensor&) = delete;

  /// adapter_name "emulator", the emulator's version, the spec of the config.
  Result<SensorInfo> info() override;
  /// kRefused when already started (in either mode); the mode takes effect now.
  Status start(SensorMode mode) override;
  /// Stops acquiring now; stopping a stopped sensor is not an error. See the header comment for
  /// what still arrives.
  Status stop() override;
  /// Moves the oldest received results into `out`; returns how many.
  Result<std::size_t> drainResults(std::span<SensorResult> out) override;

  EmulatedSensorCounters counters() const;
  /// The mode the sensor is started in; nullopt when stopped.
  std::optional<SensorMode> mode() const;

 private:
  friend class EmulatedCell;
  class Impl;
  EmulatedSensor(EmulatedCell& cell, const EmulatedCellConfig& config, const ActualRobotModel& actual);

  // The cell's side, once per cycle.
  /// The link angles and velocities at a cycle end.
  using LinkState = EmulatedInspectorPort::LinkState;
  /// The cycle from t0 to t1: the triggers the robot sent in it, and the links at both ends.
  /// `arrivals`, when not empty, says when each trigger reached the sensor PC's socket (a real
  /// link followed on the wall clock, EmulatedCell::routeTriggers): the network's model is then not
  /// drawn, the fixed latency is still added.
  void step(Nanoseconds t0_ns, Nanoseconds t1_ns, const LinkState& at_t0, const LinkState& at_t1,
            std::span<const TriggerEvent> triggers, std::span<const Nanoseconds> arrivals) noexcept;
  /// The truth of the last truth_capacity images, oldest first.
  std::span<const AcquisitionTruth> acquisitions() noexcept;
  void clearAcquisitions() noexcept;

  EmulatedCell* cell_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rlw

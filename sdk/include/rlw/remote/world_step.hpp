// rlw/remote/world_step.hpp — WorldStep: how the world of an emulated cell split over two
// processes moved (`rlw serve --robot-only` and `--sensor-only`, docs/protocol.md "A split
// emulated cell"): the controller cycles the robot's half has stepped, each with the arm's true
// link angles and velocities at both ends and the number of trigger datagrams it sent in it, which
// the sensor PC's half needs to take its images at the sensor's actual pose (thesis 3.5.2, 6.5.1)
// on the robot's time base. A real cell has no such message: its sensor sees the real arm.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "rlw/core/units.hpp"
#include "rlw/kinematics/joint_vector.hpp"

namespace rlw::remote {

struct WorldStep {
  /// One controller cycle, from t0 to t1 = t0 + the cycle.
  struct Cycle {
    Nanoseconds t0_ns = 0;
    Nanoseconds t1_ns = 0;
    JointVector q0_rad = JointVector::Zero();     ///< the link angles at t0
    JointVector qd0_rad_s = JointVector::Zero();  ///< and their velocities
    JointVector q1_rad = JointVector::Zero();     ///< at t1
    JointVector qd1_rad_s = JointVector::Zero();
    std::uint32_t triggers_sent = 0;  ///< trigger datagrams the controller sent in the cycle
    /// Following the wall clock: the robot's scaled wall clock when it began the cycle, ns (the
    /// triggers' cycle lateness and link are measured from it); 0 in lockstep.
    Nanoseconds wall_ns = 0;
  };

  /// At most this many cycles in one step (the robot's half sends far fewer: docs/protocol.md).
  static constexpr std::size_t kMaxCycles = 1024;

  /// What the robot's half is (EmulatedCell::worldKey): the sensor PC's half refuses a step of
  /// another cell than its own.
  std::string cell_key;
  /// The robot's time base: 0 in lockstep; otherwise the scale of its simulated clock to the
  /// steady clock, and the steady-clock time (ns) at which its controller time was 0 — the two
  /// halves run on one machine, whose steady clock both read.
  double time_scale = 0.0;
  Nanoseconds wall_start_ns = 0;
  /// Consecutive cycles, oldest first.
  std::vector<Cycle> cycles;
};

}  // namespace rlw::remote

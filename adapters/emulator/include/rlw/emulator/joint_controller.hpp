// rlw/emulator/joint_controller.hpp — JointController: the emulated robot's joint motion controller,
// which makes the measured joints q_m follow the joint setpoints q_d of the setpoint generator with
// realistic lag (thesis 2.4.1, figure 2.5: the CS8 takes a desired position and a velocity
// feed-forward every 4 ms and interpolates them to a higher rate; 3.5.4, 6.3, 6.4.4).
//
// Model, per joint, a closed position loop of second order with velocity feed-forward:
//   q̈ = ω² (r − q) + 2ζω (k_ff ṙ − q̇),   ω = 2π · bandwidth_hz,  ζ = damping,
// where r(t) is the reference inside the cycle: the cubic Hermite from the previous setpoint
// (q_d, q̇_d) to the new one, which is the target for the end of the cycle. With k_ff = 1 the
// tracking error e = r − q obeys ë + 2ζω ė + ω² e = r̈: it vanishes at constant joint velocity and is
// about r̈ / ω² while accelerating. The loop is integrated by RK4 with `substeps` steps per cycle.
// Figures measured on the thesis' corner experiment: docs/emulator.md.
//
// The encoders sit on the motors: position() is the motor angle q_m. The links that carry the tools
// follow it elastically (JointElasticityConfig): q̈_l = ω_n² (q_m − q_l) + 2ζ_l ω_n (q̇_m − q̇_l),
// integrated in the same RK4 steps as the servo (one RK4 step of the joint's four states), so the
// motor's numbers are exactly those of a rigid arm. linkPosition() is q_l; with rigid links, q_m.
#pragma once

#include "rlw/core/result.hpp"
#include "rlw/core/units.hpp"
#include "rlw/emulator/joint_elasticity_config.hpp"
#include "rlw/kinematics/joint_vector.hpp"

namespace rlw {

struct JointControllerConfig {
  double bandwidth_hz = 12.0;         ///< natural frequency of the closed loop, f = ω / 2π
  double damping = 0.9;               ///< ζ: well damped (without feed-forward a step overshoots 0.15 %)
  double velocity_feedforward = 1.0;  ///< k_ff in [0, 1]
  int substeps = 4;                   ///< RK4 steps per controller cycle (1 ms at a 4 ms cycle)

  /// kInvalidArgument naming the first parameter out of range.
  Status validate() const noexcept;
};

class JointController {
 public:
  /// At rest at `q_rad`, rigid links. `config` must validate and `cycle_ns` be positive.
  JointController(const JointControllerConfig& config, Nanoseconds cycle_ns,
                  const JointVector& q_rad) noexcept;
  /// At rest at `q_rad`, links elastic as `elasticity` says (which must validate when enabled).
  JointController(const JointControllerConfig& config, const JointElasticityConfig& elasticity,
                  Nanoseconds cycle_ns, const JointVector& q_rad) noexcept;

  /// One controller cycle towards the setpoint (q_d, q̇_d) for the end of the cycle. Powered.
  void follow(const JointVector& q_desired_rad, const JointVector& qd_desired_rad_s) noexcept;
  /// One cycle without power: the brakes hold the motors; the reference restarts from here at
  /// rest. Elastic links swing on about the held motors for the cycle.
  void hold() noexcept;
  /// The brakes engage now, without a cycle passing: the motors stop; the reference restarts here.
  void brake() noexcept;

  /// The motor angles, what the encoders measure (before their noise and quantisation).
  const JointVector& position() const noexcept { return q_; }
  const JointVector& velocity() const noexcept { return qd_; }
  /// The link angles, which carry the tools (the motor angles when the links are rigid).
  const JointVector& linkPosition() const noexcept { return elastic_ ? ql_ : q_; }
  const JointVector& linkVelocity() const noexcept { return elastic_ ? qld_ : qd_; }

 private:
  double omega_;
  double damping_;
  double feedforward_;
  int substeps_;
  double cycle_s_;
  JointVector q_;
  JointVector qd_;
  JointVector r_;  ///< the previous setpoint: the start of the next cycle's reference
  JointVector rd_;
  bool elastic_;
  double link_omega_;
  double link_damping_;
  JointVector ql_;
  JointVector qld_;

  JointVector linkAcceleration(const JointVector& q, const JointVector& qd, const JointVector& ql,
                               const JointVector& qld) const noexcept;
};

}  // namespace rlw

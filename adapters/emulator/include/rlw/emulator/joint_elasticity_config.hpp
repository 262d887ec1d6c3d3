// rlw/emulator/joint_elasticity_config.hpp — JointElasticityConfig: the elasticity between each
// motor (where the encoder sits) and its link (what carries the tools): the "elastic robot
// behaviour" with which thesis 6.5.2 explains why the delay of figure 6.14 departs from the true
// one at high sine frequencies (7.2: elasticity as a robot error the geometric model lacks).
//
// Per joint, the link angle q_l follows the motor angle q_m through a second-order filter
//   q̈_l = ω_n² (q_m − q_l) + 2ζω_n (q̇_m − q̇_l),   ω_n = 2π · natural_frequency_hz, ζ = damping_ratio,
// a spring and a damper between motor and link with nothing pulling back on the motor. Its
// frequency response H(jω) = (1 + 2jζr) / (1 − r² + 2jζr), r = f / f_n, lets a sine of frequency f
// through with the phase delay (atan(2ζr / (1 − r²)) − atan(2ζr)) / 2πf and the gain |H|.
// JointController integrates it in its RK4 sub-steps (docs/emulator.md, "Joint elasticity").
//
// The sign, for the delay estimation of 6.5.2: the tool lags the encoders, so the sensor sees the
// arm as the encoders saw it phaseDelayMs(f) earlier, and the ΔT a sine experiment finds is the
// sensor's true delay PLUS sineDelayShiftMs(f) = −phaseDelayMs(f): it falls with frequency.
#pragma once

#include "rlw/core/result.hpp"

namespace rlw {

struct JointElasticityConfig {
  /// false: rigid links, q_l = q_m exactly.
  bool enabled = true;
  /// f_n of the link filter, in [1, 1000] Hz. 40 Hz makes the emulated sine experiment's
  /// residual what the thesis measured (6.5.2): 19 µm at 1.5 Hz (thesis about 30) and 52 µm at
  /// 5 Hz (thesis about 40), both 2 mm; the link's gain at 5 Hz is then 1.016.
  double natural_frequency_hz = 40.0;
  /// ζ of the link filter, in (0, 10].
  double damping_ratio = 0.1;

  /// kInvalidArgument naming the field out of range and the range allowed.
  Status validate() const noexcept;

  /// The time by which a link sine of `frequency_hz` lags the motor sine, ms (0 when rigid).
  double phaseDelayMs(double frequency_hz) const noexcept;
  /// What the links add to the ΔT a sine experiment of `frequency_hz` finds (the sine measured by
  /// the encoders against the sine the sensor sees): −phaseDelayMs(frequency_hz), ms.
  double sineDelayShiftMs(double frequency_hz) const noexcept { return -phaseDelayMs(frequency_hz); }
  /// |H|: the link sine's amplitude over the motor sine's (1 when rigid).
  double gain(double frequency_hz) const noexcept;
};

}  // namespace rlw

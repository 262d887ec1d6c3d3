// rlw/staubli_cs8/cs8_io_mapping.hpp — Cs8IoMapping: where a CS8 sends the process signals that
// the controller runtime switches with the path points (thesis 2.3, 2.4.6): the laser request,
// "motion active", process gas and crossjet on digital outputs, the laser power as an analog
// voltage; and Cs8Outputs, the values of those outputs for one cycle's ProcessOutputs.
#pragma once

#include <cstdint>

#include "rlw/controller/process_outputs.hpp"
#include "rlw/core/result.hpp"

namespace rlw {

struct Cs8IoMapping {
  /// The numbers a mapping may use: digital 0 … 31, analog 0 … 3, 0 … 10 V. Which of them a
  /// cell has depends on its I/O boards; the binding refuses one that is not fitted.
  static constexpr std::uint32_t kDigitalOutputs = 32;
  static constexpr std::uint32_t kAnalogOutputs = 4;
  static constexpr double kMaxVolts = 10.0;

  std::uint32_t laser_on_output = 0;
  std::uint32_t motion_active_output = 1;
  std::uint32_t process_gas_output = 2;
  std::uint32_t crossjet_output = 3;
  std::uint32_t laser_power_analog_output = 0;
  /// The laser power per volt of the analog output: 400 W/V puts the HL4006D's 4 kW at 10 V.
  double laser_power_w_per_volt = 400.0;

  /// kInvalidArgument naming the field: outputs out of range or shared, a scale not positive.
  Status validate() const noexcept;
};

/// One cycle's values of the mapped outputs.
struct Cs8Outputs {
  std::uint32_t digital = 0;  ///< bit n: digital output n
  std::uint32_t analog_output = 0;
  double analog_volts = 0.0;  ///< the laser power, clamped to [0, kMaxVolts]
  friend bool operator==(const Cs8Outputs&, const Cs8Outputs&) = default;
};

/// The outputs for `outputs` under a validated mapping. The laser request is on only while the
/// equipment asks for it; the power voltage is written whatever the request (the laser controller
/// reads it when the request rises). Does not allocate.
Cs8Outputs cs8Outputs(const ProcessOutputs& outputs, const Cs8IoMapping& mapping) noexcept;

}  // namespace rlw

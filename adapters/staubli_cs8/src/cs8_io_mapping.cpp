// cs8_io_mapping.cpp — the CS8's process outputs: validation of the mapping and one cycle's values
// (rlw/staubli_cs8/cs8_io_mapping.hpp).
#include "rlw/staubli_cs8/cs8_io_mapping.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace rlw {

Status Cs8IoMapping::validate() const noexcept {
  const std::array<std::pair<const char*, std::uint32_t>, 4> digital = {{
      {"laser_on_output", laser_on_output},
      {"motion_active_output", motion_active_output},
      {"process_gas_output", process_gas_output},
      {"crossjet_output", crossjet_output},
  }};
  for (std::size_t i = 0; i < digital.size(); ++i) {
    if (digital[i].second >= kDigitalOutputs) {
      return Error::format(ErrorKind::kInvalidArgument, "io.{} is {}; allowed are digital outputs 0 to {}",
                           digital[i].first, digital[i].second, kDigitalOutputs - 1);
    }
    for (std::size_t j = 0; j < i; ++j) {
      if (digital[j].second == digital[i].second) {
        return Error::format(ErrorKind::kInvalidArgument, "io.{} and io.{} are both digital output {}; each needs its own",
                             digital[j].first, digital[i].first, digital[i].second);
      }
    }
  }
  if (laser_power_analog_output >= kAnalogOutputs) {
    return Error::format(ErrorKind::kInvalidArgument, "io.laser_power_analog_output is {}; allowed are analog outputs 0 to {}",
                         laser_power_analog_output, kAnalogOutputs - 1);
  }
  if (!(laser_power_w_per_volt > 0.0) || !std::isfinite(laser_power_w_per_volt)) {
    return Error::format(ErrorKind::kInvalidArgument, "io.laser_power_w_per_volt is {}; it must be positive and finite",
                         laser_power_w_per_volt);
  }
  return {};
}

Cs8Outputs cs8Outputs(const ProcessOutputs& outputs, const Cs8IoMapping& mapping) noexcept {
  const Equipment& e = outputs.equipment;
  Cs8Outputs o;
  const auto set = [&o](bool on, std::uint32_t output) {
    if (on) o.digital |= std::uint32_t{1} << output;
  };
  set(e.laser_on, mapping.laser_on_output);
  set(outputs.arm_moving, mapping.motion_active_output);
  set(e.process_gas, mapping.process_gas_output);
  set(e.crossjet, mapping.crossjet_output);
  o.analog_output = mapping.laser_power_analog_output;
  const double volts = e.laser_power_w / mapping.laser_power_w_per_volt;
  o.analog_volts = std::isfinite(volts) ? std::clamp(volts, 0.0, Cs8IoMapping::kMaxVolts) : 0.0;
  return o;
}

}  // namespace rlw

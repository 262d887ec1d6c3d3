// rlw/falldorf/sensor_pc_config.hpp — SensorPcConfig: what makes one sensor-PC runtime: the names
// it reports, the sensor's specification, the size of its queue of results (thesis 2.2.3, 2.4.4).
#pragma once

#include <cstddef>
#include <string>

#include "rlw/core/result.hpp"
#include "rlw/sensor/laser_line_sensor_spec.hpp"

namespace rlw {

struct SensorPcConfig {
  static constexpr std::size_t kMaxResultCapacity = 1'000'000;

  /// What SensorInfo names: the adapter and its version.
  std::string adapter_name = "falldorf";
  std::string adapter_version;
  /// The sensor head: scan line, height range, camera, noise and quantisation (the S5A of table 2.2
  /// by default).
  LaserLineSensorSpec spec = LaserLineSensorSpec::falldorfS5A();
  /// Results kept until the host drains them; when full the oldest is dropped and counted.
  std::size_t result_capacity = 4096;

  /// kInvalidArgument naming the first value out of range.
  Status validate() const noexcept;
};

}  // namespace rlw

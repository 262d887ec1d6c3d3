// rlw/staubli_cs8/cs8_controller_config.hpp — Cs8ControllerConfig: the configuration of the RLW
// controller runtime on a Stäubli CS8, read from its file (protobuf JSON,
// proto/rlw/staubli_cs8/cs8_controller.proto): arm model, joint ranges, cycle, I/O mapping,
// trigger destination, listening address and token (docs/adapters.md).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "rlw/controller/controller_config.hpp"
#include "rlw/core/result.hpp"
#include "rlw/staubli_cs8/cs8_io_mapping.hpp"

namespace rlw {

struct Cs8ControllerConfig {
  static constexpr std::uint16_t kDefaultRobotPort = 4000;
  static constexpr double kDefaultCycleMs = 4.0;
  static constexpr std::size_t kMaxFileBytes = 64 * 1024;

  /// The runtime's: adapter "staubli_cs8", the arm with the file's ranges, the cycle, the buffer.
  ControllerConfig controller;
  Cs8IoMapping io;
  /// HOST:PORT of the sensor PC that receives the UDP triggers; empty: none are sent.
  std::string trigger_destination;
  std::string listen_address = "127.0.0.1";
  std::uint16_t robot_port = kDefaultRobotPort;
  /// The file holding the protocol's token (rlw/remote/token.hpp); needed beyond loopback.
  std::string token_file;

  /// From the file's JSON. kParse for JSON that is not a configuration (an unknown field named);
  /// kInvalidArgument naming the first value out of range and what is allowed.
  static Result<Cs8ControllerConfig> fromJson(std::string_view json);
  /// From a file: its read errors (kNotFound, kIo, kInvalidArgument when over kMaxFileBytes), then
  /// fromJson's, prefixed with the file's name.
  static Result<Cs8ControllerConfig> load(const std::string& path);
};

}  // namespace rlw

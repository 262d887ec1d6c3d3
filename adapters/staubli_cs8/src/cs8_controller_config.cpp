// cs8_controller_config.cpp — the CS8 controller's configuration file: JSON to Cs8ControllerConfig
// with every value checked (rlw/staubli_cs8/cs8_controller_config.hpp).
#include "rlw/staubli_cs8/cs8_controller_config.hpp"

#include <google/protobuf/util/json_util.h>

#include <charconv>
#include <cmath>

#include "rlw/core/units.hpp"
#include "rlw/io/text_io.hpp"
#include "rlw/staubli_cs8/cs8_controller.pb.h"

namespace rlw {
namespace {

constexpr double kMinCycleMs = 1.0;
constexpr double kMaxCycleMs = 16.0;
constexpr std::uint32_t kMaxTrajectoryCapacity = 65536;

// "HOST:PORT" with a port in 1 … 65535.
Status checkHostPort(std::string_view field, std::string_view value) {
  const std::size_t colon = value.rfind(':');
  unsigned port = 0;
  const char* end = value.data() + value.size();
  const bool port_ok = colon != std::string_view::npos &&
                       std::from_chars(value.data() + colon + 1, end, port).ptr == end && colon + 1 < value.size() &&
                       port >= 1 && port <= 65535;
  if (colon == 0 || !port_ok) {
    return Error::format(ErrorKind::kInvalidArgument, "{} is '{}'; it must be HOST:PORT with a port from 1 to 65535",
                         field, value);
  }
  return {};
}

bool isLoopback(std::string_view address) {
  return address == "localhost" || address == "::1" || address.starts_with("127.");
}

Result<JointLimits> narrowed(const JointLimits& arm, const staubli_cs8::proto::JointRangesDeg& ranges) {
  if (ranges.min_deg_size() != kJointCount || ranges.max_deg_size() != kJointCount) {
    return Error::format(ErrorKind::kInvalidArgument,
                         "joint_ranges has {} min_deg and {} max_deg values; each needs {}, one per joint",
                         ranges.min_deg_size(), ranges.max_deg_size(), kJointCount);
  }
  JointLimits limits = arm;
  for (int j = 0; j < kJointCount; ++j) {
    const double lo = degToRad(ranges.min_deg(j));
    const double hi = degToRad(ranges.max_deg(j));
    constexpr double kSlackRad = 1e-9;
    if (!(lo < hi) || lo < arm.min_rad[j] - kSlackRad || hi > arm.max_rad[j] + kSlackRad) {
      return Error::format(ErrorKind::kInvalidArgument,
                           "joint_ranges of joint {}: [{}, {}] deg; allowed is a non-empty range within the arm's "
                           "[{:.1f}, {:.1f}] deg",
                           j + 1, ranges.min_deg(j), ranges.max_deg(j), radToDeg(arm.min_rad[j]),
                           radToDeg(arm.max_rad[j]));
    }
    limits.min_rad[j] = lo;
    limits.max_rad[j] = hi;
  }
  return limits;
}

}  // namespace

Result<Cs8ControllerConfig> Cs8ControllerConfig::fromJson(std::string_view json) {
  staubli_cs8::proto::Cs8Controller file;
  google::protobuf::util::JsonParseOptions options;
  options.ignore_unknown_fields = false;
  const auto parsed =
      google::protobuf::util::JsonStringToMessage(google::protobuf::StringPiece(json.data(), json.size()), &file, options);
  if (!parsed.ok()) {
    return Error::format(ErrorKind::kParse, "not a CS8 controller configuration: {}", std::string(parsed.message()));
  }
  Cs8ControllerConfig c;
  ControllerConfig& r = c.controller;
  r.adapter_name = "staubli_cs8";
  r.adapter_version = RLW_STAUBLI_CS8_VERSION;
  Result<RobotSpec> arm = RobotSpec::fromName(file.arm_model());
  if (!arm.ok()) {
    return Error::format(ErrorKind::kInvalidArgument, "arm_model is '{}'; allowed: rx90, rx130", file.arm_model());
  }
  r.robot = std::move(*arm);
  if (file.has_joint_ranges()) {
    Result<JointLimits> limits = narrowed(r.robot.limits, file.joint_ranges());
    if (!limits.ok()) return limits.error();
    r.robot.limits = *limits;
  }
  const double cycle_ms = file.cycle_ms() == 0.0 ? kDefaultCycleMs : file.cycle_ms();
  if (!(cycle_ms >= kMinCycleMs && cycle_ms <= kMaxCycleMs)) {
    return Error::format(ErrorKind::kInvalidArgument, "cycle_ms is {}; allowed {} to {} ms (the LLI's is 4)", cycle_ms,
                         kMinCycleMs, kMaxCycleMs);
  }
  r.motion.cycle_ns = std::llround(cycle_ms * 1e6);
  if (file.trajectory_capacity() != 0) {
    if (file.trajectory_capacity() > kMaxTrajectoryCapacity) {
      return Error::format(ErrorKind::kInvalidArgument, "trajectory_capacity is {}; allowed 1 to {} locations",
                           file.trajectory_capacity(), kMaxTrajectoryCapacity);
    }
    r.motion.trajectory_capacity = file.trajectory_capacity();
  }
  if (file.encoder_resolution_rad() != 0.0) r.encoder_resolution_rad = file.encoder_resolution_rad();
  if (file.has_io()) {
    const staubli_cs8::proto::IoMapping& io = file.io();
    c.io.laser_on_output = io.laser_on_output();
    c.io.motion_active_output = io.motion_active_output();
    c.io.process_gas_output = io.process_gas_output();
    c.io.crossjet_output = io.crossjet_output();
    c.io.laser_power_analog_output = io.laser_power_analog_output();
    c.io.laser_power_w_per_volt = io.laser_power_w_per_volt();
  }
  if (Status s = c.io.validate(); !s.ok()) return s.error();
  if (!file.trigger_destination().empty()) {
    if (Status s = checkHostPort("trigger_destination", file.trigger_destination()); !s.ok()) return s.error();
    c.trigger_destination = file.trigger_destination();
  }
  if (!file.listen_address().empty()) c.listen_address = file.listen_address();
  if (file.robot_port() != 0) {
    if (file.robot_port() > 65535) {
      return Error::format(ErrorKind::kInvalidArgument, "robot_port is {}; allowed 1 to 65535", file.robot_port());
    }
    c.robot_port = static_cast<std::uint16_t>(file.robot_port());
  }
  c.token_file = file.token_file();
  if (c.token_file.empty() && !isLoopback(c.listen_address)) {
    return Error::format(ErrorKind::kInvalidArgument,
                         "listen_address '{}' is beyond loopback: a token_file is needed (the protocol's token)",
                         c.listen_address);
  }
  if (Status s = r.validate(); !s.ok()) return s.error();
  return c;
}

Result<Cs8ControllerConfig> Cs8ControllerConfig::load(const std::string& path) {
  Result<std::string> text = readTextFile(path, kMaxFileBytes, "CS8 controller configuration");
  if (!text.ok()) return text.error();
  Result<Cs8ControllerConfig> config = fromJson(*text);
  if (!config.ok()) return Error::format(config.error().kind(), "{}: {}", path, config.error().message());
  return config;
}

}  // namespace rlw

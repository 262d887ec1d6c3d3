// rlw/conformance/profile.hpp — Profile: a named group of conformance checks, one abstract
// googletest suite (docs/conformance.md: Robot.Motion, Robot.Streaming, Sensor.LaserLine, ...).
// A profile selects its tests by the gtest filter "<adapter>/<suite>.*"; a cell profile, which tests
// a robot with a sensor on it, by "<robot adapter>/<suite>.*/*_with_<sensor adapter>".
#pragma once

#include <span>
#include <string_view>

#include "rlw/core/result.hpp"

namespace rlw::conformance {

struct Profile {
  std::string_view name;         ///< "Robot.Motion"
  std::string_view suite;        ///< the googletest fixture: "RobotMotion"
  std::string_view description;  ///< one line
  /// A cell profile: it needs a sensor adapter besides the robot.
  bool needs_sensor = false;
};

/// The profiles this SDK has, in the order they run.
std::span<const Profile> profiles() noexcept;

/// The profile of that name; kNotFound lists the names allowed.
Result<Profile> findProfile(std::string_view name);

}  // namespace rlw::conformance

// profile.cpp — the conformance profiles (rlw/conformance/profile.hpp).
#include "rlw/conformance/profile.hpp"

#include <string>

namespace rlw::conformance {
namespace {

constexpr Profile kProfiles[] = {
    {"Robot.Motion", "RobotMotion",
     "trajectory motion (thesis 6.3-6.4): continuity, descriptors, locations, stops, power, a silent host",
     false},
    {"Cell.Sync", "CellSync",
     "robot-sensor synchronisation (thesis 6.5): the delay found, the synchronised residual, lost results, "
     "free-running",
     true},
    {"Cell.Calibration", "CellCalibration",
     "tool calibration (thesis ch. 4): the laser tool, the sensor tool and the combined transform converge, "
     "repeat, fit, and against the truth where the cell knows it",
     true},
    {"Cell.Tracking", "CellTracking",
     "real-time seam tracking (thesis 6.6) with a tracker under test: the sensor kept on the seam, the safety rules, "
     "a smooth stop when results stop, the weld's accuracy against the truth",
     true},
};

}  // namespace

std::span<const Profile> profiles() noexcept { return kProfiles; }

Result<Profile> findProfile(std::string_view name) {
  std::string allowed;
  for (const Profile& p : kProfiles) {
    if (p.name == name) return p;
    allowed += (allowed.empty() ? "" : ", ") + std::string(p.name);
  }
  return Error::format(ErrorKind::kNotFound, "unknown profile '{}'; profiles are: {}", name, allowed);
}

}  // namespace rlw::conformance

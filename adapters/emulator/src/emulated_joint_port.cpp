// emulated_joint_port.cpp — the emulated joint level: drives, brakes, encoders, power
// (rlw/emulator/emulated_joint_port.hpp).
#include "rlw/emulator/emulated_joint_port.hpp"

#include <cmath>

#include "rlw/emulator/emulated_cell_config.hpp"

namespace rlw {

EmulatedJointPort::EmulatedJointPort(const EmulatedCellConfig& config)
    : cycle_ns_(config.motion.cycle_ns),
      encoder_resolution_rad_(config.encoder_resolution_rad),
      q_held_rad_(config.q_initial_rad),
      servo_(config.joint_controller, config.elasticity, config.motion.cycle_ns, config.q_initial_rad),
      noise_(config.seed),
      q_setpoint_(config.q_initial_rad),
      q_measured_rad_(config.q_initial_rad) {}

void EmulatedJointPort::writeSetpoint(const JointVector& q_rad, const JointVector& qd_rad_s) noexcept {
  q_setpoint_ = q_rad;
  if (powered_) {
    servo_.follow(q_rad, qd_rad_s);
  } else {
    servo_.hold();
  }
}

JointFeedback EmulatedJointPort::readEncoders() noexcept {
  const double step = encoder_resolution_rad_;
  const JointVector previous = q_measured_rad_;
  for (int j = 0; j < kJointCount; ++j) {
    const double noisy = servo_.position()[j] + noise_.symmetric(step);
    q_measured_rad_[j] = std::round(noisy / step) * step;
  }
  return JointFeedback{q_measured_rad_, (q_measured_rad_ - previous) / nsToSeconds(cycle_ns_)};
}

Status EmulatedJointPort::switchPowerOn() noexcept {
  if (emergency_stop_) {
    return Error(ErrorKind::kRefused, "the drives refuse power: the emergency stop is engaged");
  }
  powered_ = true;
  return {};
}

bool EmulatedJointPort::switchPowerOff() noexcept {
  if (!powered_) return true;
  const double step = encoder_resolution_rad_;
  const bool settled = (q_setpoint_ - servo_.position()).cwiseAbs().maxCoeff() <= step &&
                       servo_.velocity().cwiseAbs().maxCoeff() * nsToSeconds(cycle_ns_) <= step;
  const int max_wait_cycles = static_cast<int>(1'000'000'000 / cycle_ns_);
  if (!settled && ++power_off_wait_cycles_ < max_wait_cycles) return false;
  powered_ = false;
  power_off_wait_cycles_ = 0;
  servo_.brake();
  return true;
}

}  // namespace rlw

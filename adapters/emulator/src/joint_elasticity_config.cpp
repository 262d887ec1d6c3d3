// joint_elasticity_config.cpp — validation and frequency response of the motor-to-link elasticity
// (rlw/emulator/joint_elasticity_config.hpp).
#include "rlw/emulator/joint_elasticity_config.hpp"

#include <cmath>
#include <complex>

#include "rlw/core/units.hpp"

namespace rlw {
namespace {

// H(j·2πf) of q̈_l = ω_n² (q_m − q_l) + 2ζω_n (q̇_m − q̇_l).
std::complex<double> response(const JointElasticityConfig& c, double frequency_hz) noexcept {
  const double r = frequency_hz / c.natural_frequency_hz;
  const std::complex<double> damping(0.0, 2.0 * c.damping_ratio * r);
  return (1.0 + damping) / (1.0 - r * r + damping);
}

}  // namespace

Status JointElasticityConfig::validate() const noexcept {
  if (!(natural_frequency_hz >= 1.0 && natural_frequency_hz <= 1000.0)) {
    return Error::format(ErrorKind::kInvalidArgument,
                         "joint elasticity natural_frequency_hz {} is outside [1, 1000] Hz",
                         natural_frequency_hz);
  }
  if (!(damping_ratio > 0.0 && damping_ratio <= 10.0)) {
    return Error::format(ErrorKind::kInvalidArgument, "joint elasticity damping_ratio {} is outside (0, 10]",
                         damping_ratio);
  }
  return {};
}

double JointElasticityConfig::phaseDelayMs(double frequency_hz) const noexcept {
  if (!enabled || !(frequency_hz > 0.0)) return 0.0;
  // The phase of H is negative: the link lags. The delay is −arg H / ω.
  return -std::arg(response(*this, frequency_hz)) / (2.0 * kPi * frequency_hz) * 1e3;
}

double JointElasticityConfig::gain(double frequency_hz) const noexcept {
  if (!enabled) return 1.0;
  return std::abs(response(*this, frequency_hz));
}

}  // namespace rlw

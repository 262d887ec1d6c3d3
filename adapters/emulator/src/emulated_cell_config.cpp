// emulated_cell_config.cpp — validation of the emulated cell's configuration
// (rlw/emulator/emulated_cell_config.hpp).
#include "rlw/emulator/emulated_cell_config.hpp"

#include <cmath>
#include <utility>

#include "rlw/core/units.hpp"
#include "rlw/emulator/emulated_robot.hpp"
#include "rlw/seam/standard_seam.hpp"

namespace rlw {

std::vector<SeamModel> defaultSeams() {
  Result<SeamModel> line = makeStandardSeam(StandardSeam::kLine, StandardSeamParameters{});
  std::vector<SeamModel> seams;
  if (line.ok()) seams.push_back(std::move(*line));
  return seams;
}

Status EmulatedCellConfig::validate() const noexcept {
  // The controller's part (arm, cycle, encoder step, stream sizes) as its runtime checks it.
  if (Status s = emulatedControllerConfig(*this).validate(); !s.ok()) return s;
  const ActualModelMagnitudes& m = actual_model_magnitudes;
  if (!(m.encoder_offset_mean_abs_rad >= 0.0) || !(m.arm_length_sigma_mm >= 0.0) ||
      !(m.link_angle_sigma_rad >= 0.0) || !std::isfinite(m.encoder_offset_mean_abs_rad) ||
      !std::isfinite(m.arm_length_sigma_mm) || !std::isfinite(m.link_angle_sigma_rad)) {
    return Error(ErrorKind::kInvalidArgument, "actual model magnitudes must be non-negative and finite");
  }
  if (!(time_scale >= 0.0) || !std::isfinite(time_scale)) {
    return Error::format(ErrorKind::kInvalidArgument,
                         "time_scale {} must be 0 (as fast as possible) or a positive finite factor of the "
                         "wall clock",
                         time_scale);
  }
  if (Status s = robot.limits.checkPosition(q_initial_rad); !s.ok()) {
    return Error::format(ErrorKind::kInvalidArgument, "initial joints: {}", s.error().message());
  }
  if (Status s = joint_controller.validate(); !s.ok()) return s;
  if (elasticity.enabled) {
    if (Status s = elasticity.validate(); !s.ok()) return s;
    // The link is integrated in the joint controller's RK4 steps: keep ω_n h small for accuracy.
    constexpr double kMaxOmegaStep = 0.5;
    const double step_s = nsToSeconds(motion.cycle_ns) / joint_controller.substeps;
    const double max_hz = kMaxOmegaStep / (2.0 * kPi * step_s);
    if (elasticity.natural_frequency_hz > max_hz) {
      return Error::format(ErrorKind::kInvalidArgument,
                           "joint elasticity natural_frequency_hz {} is too stiff for the joint controller's "
                           "RK4 step of {} ms: at most {:.1f} Hz; raise joint_controller.substeps",
                           elasticity.natural_frequency_hz, step_s * 1e3, max_hz);
    }
  }
  if (!T_N_S.position().allFinite() || !T_N_S.orientation().coeffs().allFinite() ||
      !T_N_L.position().allFinite() || !T_N_L.orientation().coeffs().allFinite()) {
    return Error(ErrorKind::kInvalidArgument, "the tools T_N_L and T_N_S must be finite poses");
  }
  if (Status s = sensor.validate(); !s.ok()) return s;
  return {};
}

}  // namespace rlw

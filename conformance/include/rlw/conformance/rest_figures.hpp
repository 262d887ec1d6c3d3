// rlw/conformance/rest_figures.hpp — how a trajectory ends: at rest on its last location (thesis
// 6.4.3: "the velocity becomes zero at the endpoint"; the safety property of docs/interfaces.md:
// the robot reaches the end of the buffer and stops smoothly).
#pragma once

#include "rlw/conformance/figure.hpp"
#include "rlw/conformance/motion_record.hpp"

namespace rlw::conformance {

/// How long the record must go on after the robot reports rest: the settling the measured figures
/// allow for.
inline constexpr Nanoseconds kSettleNs = 250'000'000;
/// The measured tool's settled error the joints' elasticity may leave (mm); the threshold adds what
/// six encoder steps move the tool at the arm's reach.
inline constexpr double kSettledMeasuredErrorMm = 0.05;

struct RestFigures {
  Figure position_error;     ///< "final_position_error_um": desired tool position at the end, against 1 µm
  Figure orientation_error;  ///< "final_orientation_error_urad": its orientation, against 1 µrad
  Figure joint_speed;  ///< "final_joint_speed_rad_s": largest |q̇_d| over the last kSettleNs, against 1e-9
  Figure measured_position_error;  ///< "settled_measured_position_error_mm": measured tool at the end,
                                   ///< against kSettledMeasuredErrorMm + 6 encoder steps × reach
};

RestFigures restFigures(const MotionRecord& record);

}  // namespace rlw::conformance

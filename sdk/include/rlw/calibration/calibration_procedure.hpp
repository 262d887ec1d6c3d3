// rlw/calibration/calibration_procedure.hpp — the three tool calibrations of thesis chapter 4 and
// the transform each finds: the laser tool T_N_L (4.2), the sensor tool T_N_S (4.3) and the
// combined laser-sensor transform T_L_S (4.4).
#pragma once

#include <string_view>

#include "rlw/core/result.hpp"

namespace rlw {

enum class CalibrationProcedure { kLaserTool, kSensorTool, kCombined };

/// "laser-tool", "sensor-tool", "combined".
std::string_view toString(CalibrationProcedure procedure) noexcept;
/// The procedure of that name; kInvalidArgument listing the names allowed.
Result<CalibrationProcedure> calibrationProcedureFromName(std::string_view name);
/// The transform the procedure finds: "T_N_L", "T_N_S", "T_L_S".
std::string_view transformName(CalibrationProcedure procedure) noexcept;

}  // namespace rlw

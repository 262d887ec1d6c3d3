// rlw/calibration/calibration_file.hpp — the calibration file: a CalibrationResult with the date it
// was made, so that a cell keeps its tool table (thesis ch. 4; docs/calibration.md). Protobuf
// (sdk/proto/rlw/calibration.proto), written as JSON through protobuf's JSON mapping with the
// proto field names, or as the binary message; never parsed by hand. Poses are
// [x, y, z mm, rx, ry, rz deg] (X-Y-Z Euler), the form of the thesis' tables:
//   {"procedure":"laser-tool","implementation":"thesis","date":"2026-12-14T09:30:00Z",
//    "transform":"T_N_L","nominal_mm_deg":[…],"estimate_mm_deg":[…],"converged":true,
//    "iterations":[{"step":"orientation","iteration":1,"correction_mm":0,"correction_deg":0.52,
//    "residual":0.04,"residual_unit":"px"}, …],"residuals":[{"name":…,"value":…,"threshold":…}],
//    "camera":{…},"focal_offset_mm":0.8}
#pragma once

#include <string>
#include <string_view>

#include "rlw/calibration/calibration_result.hpp"
#include "rlw/core/result.hpp"

namespace rlw {

struct CalibrationRecord {
  CalibrationResult result;
  std::string date;  ///< ISO 8601, UTC: "2026-12-14T09:30:00Z"
};

/// One line of JSON, no trailing newline.
std::string calibrationToJson(const CalibrationRecord& record);
/// kParse for malformed JSON or unknown fields, kInvalidArgument for a value out of its range
/// (an unknown procedure, a pose without six numbers), naming it.
Result<CalibrationRecord> calibrationFromJson(std::string_view json);

/// The binary protobuf message.
std::string calibrationToBinary(const CalibrationRecord& record);
Result<CalibrationRecord> calibrationFromBinary(std::string_view bytes);

/// Reads a JSON calibration file; kIo when it cannot be read.
Result<CalibrationRecord> readCalibrationFile(const std::string& path);
/// Writes it as JSON atomically: to a temporary file beside it, then renamed over it, so that a
/// failed write leaves the old file as it was. kIo naming the path and the reason.
Status writeCalibrationFile(const std::string& path, const CalibrationRecord& record);

}  // namespace rlw

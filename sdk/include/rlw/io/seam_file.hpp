// rlw/io/seam_file.hpp — the seam file: a seam's base points as JSON (thesis 3.5.1), in the
// format `rlw seam points` prints and `rlw sensor measure --seam-file` reads:
//   {"points":[{"position_mm":[x,y,z],"normal":[nx,ny,nz]}, ...]}
// Parsed and printed through protobuf's JSON mapping (sdk/proto/rlw/seam.proto), never by hand.
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "rlw/core/result.hpp"
#include "rlw/seam/seam_base_point.hpp"

namespace rlw {

/// Parses seam-file JSON. Fails with kParse when it is not JSON or not of this format, saying in
/// plain words where (the point and field, what it holds, what is allowed), or kInvalidArgument
/// for a point without exactly three position or normal values, or a coordinate beyond
/// ±kMaxCoordinateMm (rlw/core/input_limits.hpp), naming the point. Messages are printable
/// (rlw/core/printable_text.hpp): what they quote from the file is escaped.
Result<std::vector<SeamBasePoint>> parseSeamPointsJson(std::string_view json);

/// Reads and parses a seam file of at most kMaxSeamFileBytes; kIo when the file cannot be read or
/// is a directory, kInvalidArgument when it is larger; the errors of parseSeamPointsJson,
/// prefixed with the file's name.
Result<std::vector<SeamBasePoint>> readSeamFile(const std::string& path);

/// The JSON text of a seam file (one line, no trailing newline).
std::string seamPointsToJson(std::span<const SeamBasePoint> points);

}  // namespace rlw

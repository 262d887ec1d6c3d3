// rlw/conformance/certificate_json.hpp — the JSON certificate of a conformance run, written through
// protobuf's JSON mapping of conformance/proto/rlw/conformance/certificate.proto
// (docs/conformance.md has an example).
#pragma once

#include <string>

#include "rlw/conformance/conformance_report.hpp"

namespace rlw::conformance {

/// The certificate as one line of JSON with the proto field names; every field printed, a figure's
/// threshold only when it has one.
std::string certificateJson(const ConformanceReport& report);

}  // namespace rlw::conformance

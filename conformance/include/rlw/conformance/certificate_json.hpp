// rlw/conformance/certificate_json.hpp — the JSON certificate of a conformance run, written through
// protobuf's JSON mapping of conformance/proto/rlw/conformance/certificate.proto
// (docs/conformance.md has an example).
#pragma once

#include <string>
#include <string_view>

#include "rlw/conformance/conformance_report.hpp"

namespace rlw::conformance {

/// The certificate's schema: this format's name and version.
inline constexpr std::string_view kCertificateSchema = "rlw.conformance.certificate/3";

/// The certificate as one line of JSON with the proto field names; every field printed, a figure's
/// threshold only when it has one; `schema` and `digest_sha256` set (certificate_verification.hpp).
std::string certificateJson(const ConformanceReport& report);

}  // namespace rlw::conformance

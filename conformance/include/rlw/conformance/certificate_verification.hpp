// rlw/conformance/certificate_verification.hpp — verifyCertificate: whether a JSON certificate is
// the one its run wrote, by its SHA-256 digest (`rlw conformance verify FILE`; docs/conformance.md,
// "The certificate"). The digest detects an edit; it is not a signature: whoever edits a
// certificate can compute a new digest, so a certificate is only as trustworthy as where it came
// from (keep the digest of the one you were given, or get it from the vendor's CI).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "rlw/core/result.hpp"

namespace rlw::conformance {

/// What a verified certificate says, in brief.
struct VerifiedCertificate {
  std::string schema;
  std::string suite_version;
  std::string verdict;        ///< "pass" or "fail"
  std::string digest_sha256;
  std::size_t checks = 0;
  /// A partial certificate's checks (`--check`): it certifies only them; empty for a whole one.
  std::vector<std::string> selected_checks;
};

/// kParse when `json` is not a certificate (not JSON, unknown fields, no schema);
/// kInvalidArgument when it has no digest, or its digest does not match its content (it was edited
/// after it was written; the message gives both digests).
Result<VerifiedCertificate> verifyCertificate(std::string_view json);

}  // namespace rlw::conformance

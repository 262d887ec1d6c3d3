// certificate_digest.hpp — the SHA-256 digest of a certificate's canonical serialisation
// (certificate.proto, digest_sha256; docs/conformance.md, "The certificate"): the message with its
// digest empty and every NaN figure as the quiet NaN, serialised deterministically.
#pragma once

#include <string>

#include "rlw/conformance/certificate.pb.h"

namespace rlw::conformance {

/// Lower-case hex SHA-256 of `certificate`'s canonical form (its own digest_sha256 ignored).
std::string certificateDigest(const proto::Certificate& certificate);

}  // namespace rlw::conformance

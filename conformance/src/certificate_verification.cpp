// certificate_verification.cpp — a certificate checked against its digest
// (rlw/conformance/certificate_verification.hpp).
#include "rlw/conformance/certificate_verification.hpp"

#include <google/protobuf/util/json_util.h>

#include "certificate_digest.hpp"
#include "rlw/conformance/certificate.pb.h"

namespace rlw::conformance {

Result<VerifiedCertificate> verifyCertificate(std::string_view json) {
  proto::Certificate certificate;
  google::protobuf::util::JsonParseOptions options;
  options.ignore_unknown_fields = false;
  const auto parsed = google::protobuf::util::JsonStringToMessage(std::string(json), &certificate, options);
  if (!parsed.ok()) {
    return Error::format(ErrorKind::kParse, "not a conformance certificate: {}", std::string(parsed.message()));
  }
  if (certificate.schema().empty()) {
    return Error(ErrorKind::kParse, "not a conformance certificate: it has no schema (written before schema 1?)");
  }
  if (certificate.digest_sha256().empty()) {
    return Error(ErrorKind::kInvalidArgument, "the certificate has no digest_sha256: it cannot be verified");
  }
  const std::string computed = certificateDigest(certificate);
  if (computed != certificate.digest_sha256()) {
    return Error::format(ErrorKind::kInvalidArgument,
                         "the certificate was edited after it was written: its digest_sha256 is {}, its content's {}",
                         certificate.digest_sha256(), computed);
  }
  VerifiedCertificate out;
  out.schema = certificate.schema();
  out.suite_version = certificate.suite_version();
  out.verdict = certificate.verdict();
  out.digest_sha256 = computed;
  out.checks = static_cast<std::size_t>(certificate.checks_size());
  out.selected_checks.assign(certificate.selected_checks().begin(), certificate.selected_checks().end());
  return out;
}

}  // namespace rlw::conformance

// certificate_json.cpp — the JSON certificate through protobuf's JSON mapping
// (rlw/conformance/certificate_json.hpp).
#include "rlw/conformance/certificate_json.hpp"

#include <google/protobuf/util/json_util.h>

#include "certificate_digest.hpp"
#include "certificate_proto.hpp"

namespace rlw::conformance {

std::string certificateJson(const ConformanceReport& report) {
  google::protobuf::util::JsonPrintOptions options;
  options.preserve_proto_field_names = true;
  options.always_print_primitive_fields = true;
  proto::Certificate certificate = toProto(report);
  certificate.set_schema(std::string(kCertificateSchema));
  certificate.set_digest_sha256(certificateDigest(certificate));
  std::string json;
  const auto status = google::protobuf::util::MessageToJsonString(certificate, &json, options);
  (void)status;  // printing a well-formed message cannot fail
  return json;
}

}  // namespace rlw::conformance

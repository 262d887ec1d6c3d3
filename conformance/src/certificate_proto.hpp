// certificate_proto.hpp — ConformanceReport to and from its protobuf message
// (conformance/proto/rlw/conformance/certificate.proto), one to one.
#pragma once

#include "rlw/conformance/certificate.pb.h"
#include "rlw/conformance/conformance_report.hpp"

namespace rlw::conformance {

proto::Certificate toProto(const ConformanceReport& report);
ConformanceReport fromProto(const proto::Certificate& certificate);

}  // namespace rlw::conformance

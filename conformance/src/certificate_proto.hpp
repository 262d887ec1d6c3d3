// certificate_proto.hpp — ConformanceReport to and from its protobuf messages
// (conformance/proto/rlw/conformance/certificate.proto): the certificate, one to one but for the
// checks' series, and the run report — the certificate and the series beside it — that a run's
// child process sends the runner.
#pragma once

#include "rlw/conformance/certificate.pb.h"
#include "rlw/conformance/conformance_report.hpp"

namespace rlw::conformance {

proto::Certificate toProto(const ConformanceReport& report);
/// The checks have no series.
ConformanceReport fromProto(const proto::Certificate& certificate);

proto::RunReport toRunReport(const ConformanceReport& report);
/// Each series to the check of its id (one that names no check of the certificate, which no run
/// sends, is left out).
ConformanceReport fromRunReport(const proto::RunReport& run);

}  // namespace rlw::conformance

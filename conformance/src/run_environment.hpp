// run_environment.hpp — when and where a conformance run happened, for its certificate: the UTC time
// and the machine (docs/conformance.md, "The certificate").
#pragma once

#include <string>

namespace rlw::conformance {

/// Now, ISO 8601 UTC to the second: "2026-12-16T09:10:42Z".
std::string utcNow();

/// "host (Linux 6.1.0-28-amd64 x86_64)": the host name and uname's system, release and machine;
/// "unknown" for what the system does not say.
std::string machineName();

}  // namespace rlw::conformance

// rlw/conformance/junit_xml.hpp — a conformance run as JUnit XML for CI (docs/conformance.md): one
// testsuite per adapter and suite, one testcase per check with its figures as properties (`name`
// and `threshold_<name>`, as the tests record them for googletest's own XML), failures and skips
// with their messages.
#pragma once

#include <string>

#include "rlw/conformance/conformance_report.hpp"

namespace rlw::conformance {

std::string junitXml(const ConformanceReport& report);

}  // namespace rlw::conformance

// rlw/conformance/html_report.hpp — a conformance run as one self-contained HTML page
// (`rlw conformance ... --html FILE`; docs/conformance.md, "The HTML report"): the build, the
// adapters and sensors, the counts, and per profile a table of every check with its verdict, its
// figures against their thresholds and its messages, then the plots of the checks' series (inline
// SVG through rlw/io/svg_plot.hpp, one per check and plot title). One file, its style inline, no
// script, nothing fetched.
#pragma once

#include <string>

#include "rlw/conformance/conformance_report.hpp"

namespace rlw::conformance {

std::string htmlReport(const ConformanceReport& report);

}  // namespace rlw::conformance

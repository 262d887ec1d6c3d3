// rlw/conformance/report_summary.hpp — the readable summary of a conformance run: per check the
// verdict, and every figure with its threshold (docs/conformance.md: the report says both).
#pragma once

#include <string>

#include "rlw/conformance/conformance_report.hpp"

namespace rlw::conformance {

/// Several lines: the build and the adapters, then per check "PASS|FAIL|NOT VERIFIED <id>" and one indented
/// line per figure and message, then the counts.
std::string reportSummary(const ConformanceReport& report);

/// For a partial run (ConformanceReport::partial), the line that says so — "partial: only the checks
/// SynchronisedResidual of Cell.Sync ran (--check); not a certificate of the whole profiles" —, in
/// the summary and the HTML report; empty otherwise.
std::string partialNote(const ConformanceReport& report);

}  // namespace rlw::conformance

// report_summary.cpp — the readable summary of a conformance run (rlw/conformance/report_summary.hpp).
#include "rlw/conformance/report_summary.hpp"

#include <string>
#include <vector>

#include <fmt/format.h>

namespace rlw::conformance {
namespace {

std::string_view label(Verdict verdict) noexcept {
  switch (verdict) {
    case Verdict::kPass:
      return "PASS";
    case Verdict::kFail:
      return "FAIL";
    case Verdict::kNotVerified:
      return "NOT VERIFIED";
  }
  return "FAIL";
}

std::string summaryList(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

}  // namespace

std::string partialNote(const ConformanceReport& report) {
  if (!report.partial()) return {};
  return fmt::format("partial: only the checks {} of {} ran (--check); not a certificate of the whole profiles",
                     summaryList(report.selected_checks), summaryList(report.profiles));
}

std::string reportSummary(const ConformanceReport& report) {
  std::string out = fmt::format("conformance suite {}, SDK {}, git {}\n", report.suite_version,
                                report.sdk_version, report.git_revision);
  if (report.partial()) out += partialNote(report) + '\n';
  for (const AdapterReport& a : report.adapters) {
    out += fmt::format("adapter {} ({}): {} {}, robot {}\n", a.name, a.robot, a.reported_name, a.version,
                       a.robot_model);
  }
  for (const SensorReport& sensor : report.sensors) {
    out += fmt::format("sensor {}: {} {}\n", sensor.name, sensor.reported_name, sensor.version);
  }
  for (const CheckReport& c : report.checks) {
    out += fmt::format("{} {}\n", label(c.verdict), c.id);
    for (const Figure& f : c.figures) {
      const std::string threshold = f.threshold ? fmt::format("{:.4g}", *f.threshold) : std::string("-");
      out += fmt::format("       {:<38} {:>11.4g} {:<2} {:<10} {}\n", f.name, f.value,
                         f.threshold ? (f.passed() ? "<=" : ">") : "", threshold, f.where);
    }
    for (const std::string& m : c.messages) out += fmt::format("       {}\n", m);
  }
  out += fmt::format("{} checks: {} passed, {} failed, {} not verified: {}{}\n", report.checks.size(),
                     report.count(Verdict::kPass), report.count(Verdict::kFail), report.count(Verdict::kNotVerified),
                     report.passed() ? "PASS" : "FAIL", report.partial() ? " (partial: the checks selected only)" : "");
  return out;
}

}  // namespace rlw::conformance

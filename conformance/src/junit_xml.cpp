// junit_xml.cpp — a conformance run as JUnit XML (rlw/conformance/junit_xml.hpp).
#include "rlw/conformance/junit_xml.hpp"

#include <map>

#include <fmt/format.h>

#include "rlw/io/markup_escape.hpp"

namespace rlw::conformance {
namespace {

std::string property(std::string_view name, double value) {
  return fmt::format("        <property name=\"{}\" value=\"{}\"/>\n", escapeMarkup(name), value);
}

}  // namespace

std::string junitXml(const ConformanceReport& report) {
  // One testsuite per googletest suite ("emulator/RobotMotion"), in the order of the checks.
  std::vector<std::string> order;
  std::map<std::string, std::vector<const CheckReport*>> suites;
  for (const CheckReport& c : report.checks) {
    const std::string suite = c.id.substr(0, c.id.find('.'));
    if (suites[suite].empty()) order.push_back(suite);
    suites[suite].push_back(&c);
  }
  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out += fmt::format(
      "<testsuites name=\"rlw conformance\" tests=\"{}\" failures=\"{}\" skipped=\"{}\" errors=\"0\">\n",
      report.checks.size(), report.count(Verdict::kFail), report.count(Verdict::kNotVerified));
  for (const std::string& suite : order) {
    const std::vector<const CheckReport*>& checks = suites[suite];
    std::size_t failures = 0;
    std::size_t skipped = 0;
    for (const CheckReport* c : checks) {
      failures += c->verdict == Verdict::kFail ? 1 : 0;
      skipped += c->verdict == Verdict::kNotVerified ? 1 : 0;
    }
    out += fmt::format("  <testsuite name=\"{}\" tests=\"{}\" failures=\"{}\" skipped=\"{}\" errors=\"0\">\n",
                       escapeMarkup(suite), checks.size(), failures, skipped);
    for (const CheckReport* c : checks) {
      out += fmt::format("    <testcase name=\"{}\" classname=\"{}\">\n",
                         escapeMarkup(c->id.substr(suite.size() + 1)), escapeMarkup(suite));
      if (!c->figures.empty()) {
        out += "      <properties>\n";
        for (const Figure& f : c->figures) {
          out += property(f.name, f.value);
          if (f.threshold) out += property("threshold_" + f.name, *f.threshold);
        }
        out += "      </properties>\n";
      }
      std::string messages;
      for (const std::string& m : c->messages) messages += (messages.empty() ? "" : "\n") + m;
      if (c->verdict == Verdict::kFail) {
        const std::string first = c->messages.empty() ? std::string("failed") : c->messages.front();
        out += fmt::format("      <failure message=\"{}\">{}</failure>\n", escapeMarkup(first), escapeMarkup(messages));
      } else if (c->verdict == Verdict::kNotVerified) {
        // JUnit has no "not verified": CI tools show <skipped>, whose message says which it is.
        const std::string why = messages.starts_with("not verified") ? messages : "not verified: " + messages;
        out += fmt::format("      <skipped message=\"{}\"/>\n", escapeMarkup(why));
      }
      out += "    </testcase>\n";
    }
    out += "  </testsuite>\n";
  }
  out += "</testsuites>\n";
  return out;
}

}  // namespace rlw::conformance

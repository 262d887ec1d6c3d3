// html_report.cpp — a conformance run as one HTML page (rlw/conformance/html_report.hpp).
#include "rlw/conformance/html_report.hpp"

#include <algorithm>
#include <iterator>
#include <string_view>
#include <vector>

#include <fmt/format.h>

#include "rlw/conformance/report_summary.hpp"
#include "rlw/io/markup_escape.hpp"
#include "rlw/io/svg_plot.hpp"

namespace rlw::conformance {
namespace {

constexpr std::string_view kStyle =
    "body{font-family:sans-serif;margin:2em;color:#222}"
    "table{border-collapse:collapse;margin-bottom:2em;width:100%}"
    "th,td{border:1px solid #ccc;padding:4px 8px;text-align:left;vertical-align:top;font-size:90%}"
    "th{background:#f2f2f2}td.num{text-align:right;font-family:monospace}"
    ".pass{background:#e3f4e3}.fail{background:#f9dede}.not-verified{background:#fdf3d8}"
    ".verdict{font-weight:bold;white-space:nowrap}"
    "figure.plot{display:inline-block;margin:0 1em 1em 0;vertical-align:top}"
    "figure.plot svg{max-width:100%;height:auto}figcaption{font-size:90%;font-family:monospace}";

std::string_view cssClass(Verdict verdict) noexcept {
  switch (verdict) {
    case Verdict::kPass: return "pass";
    case Verdict::kFail: return "fail";
    case Verdict::kNotVerified: return "not-verified";
  }
  return "fail";
}

void figures(std::string& out, const CheckReport& c) {
  if (c.figures.empty()) {
    out += "<td></td>";
    return;
  }
  out += "<td><table><tr><th>figure</th><th>value</th><th>threshold</th><th>where</th></tr>";
  for (const Figure& f : c.figures) {
    // A figure with a threshold is coloured by it; one for information is not.
    fmt::format_to(std::back_inserter(out), "<tr{}><td>{}</td><td class=\"num\">{:.6g}</td><td class=\"num\">{}</td><td>{}</td></tr>",
                   f.threshold ? (f.passed() ? " class=\"pass\"" : " class=\"fail\"") : "", escapeMarkup(f.name), f.value,
                   f.threshold ? fmt::format("{} {:.6g}", f.passed() ? "&le;" : "&gt;", *f.threshold) : "—",
                   escapeMarkup(f.where));
  }
  out += "</table></td>";
}

// The check's series, a plot per plot title in the order they were first recorded: inline SVG, or
// the reason a plot could not be drawn.
void plots(std::string& out, const CheckReport& c) {
  std::vector<std::string> titles;
  for (const Series& s : c.series) {
    if (std::find(titles.begin(), titles.end(), s.plot) == titles.end()) titles.push_back(s.plot);
  }
  for (const std::string& title : titles) {
    PlotSpec plot;
    plot.title = title;
    for (const Series& s : c.series) {
      if (s.plot != title) continue;
      if (plot.series.empty()) {
        plot.x_label = s.x_label;
        plot.y_label = s.y_label;
        plot.log_y = s.log_y;
      }
      plot.series.push_back({s.label, s.x, s.y, s.markers});
    }
    fmt::format_to(std::back_inserter(out), "<figure class=\"plot\"><figcaption>{}</figcaption>", escapeMarkup(c.id));
    if (const Result<std::string> svg = renderSvgElement(plot); svg.ok()) {
      out += *svg;
    } else {
      fmt::format_to(std::back_inserter(out), "<p class=\"fail\">{}: not plotted: {}</p>", escapeMarkup(title),
                     escapeMarkup(svg.error().message()));
    }
    out += "</figure>\n";
  }
}

}  // namespace

std::string htmlReport(const ConformanceReport& report) {
  std::string out = "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">";
  const std::string_view verdict = report.passed() ? "pass" : "fail";
  const std::string_view partial = report.partial() ? " (partial)" : "";
  fmt::format_to(std::back_inserter(out), "<title>RLW conformance: {}{}</title><style>{}</style></head><body>\n",
                 verdict, partial, kStyle);
  fmt::format_to(std::back_inserter(out), "<h1 class=\"{}\">RLW conformance: {}{}</h1>\n", verdict, verdict, partial);
  if (report.partial()) {
    fmt::format_to(std::back_inserter(out), "<p class=\"partial not-verified\">{}</p>\n", escapeMarkup(partialNote(report)));
  }
  fmt::format_to(std::back_inserter(out),
                 "<p>suite {}, SDK {}, git {}; {} on {}</p>\n<p>{} checks: {} passed, {} failed, {} not verified</p>\n",
                 escapeMarkup(report.suite_version), escapeMarkup(report.sdk_version),
                 escapeMarkup(report.git_revision), escapeMarkup(report.date_utc), escapeMarkup(report.machine),
                 report.checks.size(), report.count(Verdict::kPass), report.count(Verdict::kFail),
                 report.count(Verdict::kNotVerified));
  out += "<ul>";
  for (const AdapterReport& a : report.adapters) {
    fmt::format_to(std::back_inserter(out), "<li>adapter {} ({}): {} {}, robot {}</li>", escapeMarkup(a.name),
                   escapeMarkup(a.robot), escapeMarkup(a.reported_name), escapeMarkup(a.version),
                   escapeMarkup(a.robot_model));
  }
  for (const SensorReport& s : report.sensors) {
    fmt::format_to(std::back_inserter(out), "<li>sensor {}: {} {}</li>", escapeMarkup(s.name),
                   escapeMarkup(s.reported_name), escapeMarkup(s.version));
  }
  out += "</ul>\n";
  // One table per profile, in the order the checks ran.
  std::vector<std::string> profiles;
  for (const CheckReport& c : report.checks) {
    if (std::find(profiles.begin(), profiles.end(), c.profile) == profiles.end()) profiles.push_back(c.profile);
  }
  for (const std::string& profile : profiles) {
    fmt::format_to(std::back_inserter(out), "<h2>{}</h2>\n<table class=\"checks\"><tr><th>check</th><th>verdict</th>"
                   "<th>figures</th><th>messages</th></tr>\n", escapeMarkup(profile));
    for (const CheckReport& c : report.checks) {
      if (c.profile != profile) continue;
      fmt::format_to(std::back_inserter(out), "<tr class=\"{}\" id=\"{}\"><td>{}</td><td class=\"verdict\">{}</td>",
                     cssClass(c.verdict), escapeMarkup(c.id), escapeMarkup(c.id), toString(c.verdict));
      figures(out, c);
      out += "<td>";
      for (const std::string& m : c.messages) fmt::format_to(std::back_inserter(out), "<p>{}</p>", escapeMarkup(m));
      out += "</td></tr>\n";
    }
    out += "</table>\n";
    // Below the table, what its checks plotted.
    bool heading = false;
    for (const CheckReport& c : report.checks) {
      if (c.profile != profile || c.series.empty()) continue;
      if (!heading) fmt::format_to(std::back_inserter(out), "<h3>{}: plots</h3>\n", escapeMarkup(profile));
      heading = true;
      plots(out, c);
    }
  }
  out += "</body></html>\n";
  return out;
}

}  // namespace rlw::conformance

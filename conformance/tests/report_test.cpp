// report_test.cpp — the certificate's JSON through protobuf's JSON mapping, the JUnit XML and the
// summary of a report with a pass, a failure and a skip; the runner's refusals; the series a check
// plots, bounded, left out of the certificate and drawn in the HTML report, whose page headless
// Chromium renders (HtmlReportInBrowser).
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <google/protobuf/struct.pb.h>
#include <google/protobuf/util/json_util.h>
#include <gtest/gtest.h>

#include "rlw/conformance/certificate_json.hpp"
#include "rlw/conformance/certificate_verification.hpp"
#include "rlw/conformance/html_report.hpp"
#include "rlw/conformance/junit_xml.hpp"
#include "rlw/conformance/report_summary.hpp"
#include "rlw/conformance/runner.hpp"
#include "rlw/conformance/runner_main.hpp"
#include "rlw/conformance/series.hpp"

namespace rlw::conformance::test {
namespace {

ConformanceReport sampleReport() {
  ConformanceReport r;
  r.suite_version = "0.1.0";
  r.sdk_version = "0.1.0";
  r.git_revision = "unknown";
  r.adapters = {{"acme", "rx90", "acme-cs8", "2.1", "rx90"}};
  r.sensors = {{"falldorf", "falldorf-s5a", "1.2"}};
  r.profiles = {"Robot.Motion"};
  r.checks = {
      {"acme/RobotMotion.PassesThroughEveryLocation/rx90",
       "Robot.Motion",
       "PassesThroughEveryLocation",
       "acme",
       "rx90",
       Verdict::kPass,
       {Figure{"max_location_miss_um", 0.04, 1.0, "corner, location 3 of 6"}},
       {},
       "",
       {}},
      {"acme/RobotMotion.StopDecelerates/rx90",
       "Robot.Motion",
       "StopDecelerates",
       "acme",
       "rx90",
       Verdict::kFail,
       {Figure{"stop_time_s", 0.3, 0.11, "stop-line"}, Figure{"info_only", 7.0, std::nullopt, ""}},
       {"stop_time_s 0.3 exceeds 0.11 (stop-line) & <more>"},
       "",
       {}},
      {"acme/RobotMotion.EmergencyStopDecelerates/rx90",
       "Robot.Motion",
       "EmergencyStopDecelerates",
       "acme",
       "rx90",
       Verdict::kNotVerified,
       {},
       {"no hook"},
       "",
       {}},
  };
  return r;
}

TEST(CertificateJson, EveryFigureWithItsThresholdAndVerdict) {
  const std::string json = certificateJson(sampleReport());
  EXPECT_EQ(json.find('\n'), std::string::npos);
  google::protobuf::Struct s;
  ASSERT_TRUE(google::protobuf::util::JsonStringToMessage(json, &s).ok()) << json;
  const auto& f = s.fields();
  EXPECT_EQ(f.at("verdict").string_value(), "fail");
  EXPECT_EQ(f.at("failed").number_value(), 1.0);
  EXPECT_EQ(f.at("not_verified").number_value(), 1.0);
  EXPECT_EQ(f.at("adapters").list_value().values(0).struct_value().fields().at("version").string_value(),
            "2.1");
  const auto& sensor = f.at("sensors").list_value().values(0).struct_value().fields();
  EXPECT_EQ(sensor.at("name").string_value(), "falldorf");
  EXPECT_EQ(sensor.at("version").string_value(), "1.2");
  const auto& checks = f.at("checks").list_value().values();
  ASSERT_EQ(checks.size(), 3);
  EXPECT_EQ(checks[0].struct_value().fields().at("sensor").string_value(), "");
  const auto& stop = checks[1].struct_value().fields();
  EXPECT_EQ(stop.at("verdict").string_value(), "fail");
  const auto& figures = stop.at("figures").list_value().values();
  EXPECT_EQ(figures[0].struct_value().fields().at("threshold").number_value(), 0.11);
  EXPECT_FALSE(figures[0].struct_value().fields().at("passed").bool_value());
  EXPECT_EQ(figures[1].struct_value().fields().count("threshold"), 0U);  // for information only
}

TEST(CertificateDigest, AWrittenCertificateVerifiesAndAnyEditIsFound) {
  ConformanceReport report = sampleReport();
  // A figure that could not be measured, NaN with its sign bit set: JSON reads back the quiet NaN.
  report.checks[0].figures.push_back({"undefined_figure", -std::numeric_limits<double>::quiet_NaN(), 1.0, ""});
  const std::string json = certificateJson(report);
  const Result<VerifiedCertificate> verified = verifyCertificate(json);
  ASSERT_TRUE(verified.ok()) << verified.error().message();
  EXPECT_EQ(verified->schema, "rlw.conformance.certificate/3");
  EXPECT_TRUE(verified->selected_checks.empty());  // a whole certificate
  EXPECT_EQ(verified->verdict, "fail");
  EXPECT_EQ(verified->checks, 3U);
  EXPECT_EQ(verified->digest_sha256.size(), 64U);
  EXPECT_EQ(verified->digest_sha256.find_first_not_of("0123456789abcdef"), std::string::npos);
  // The digest covers the content: another report has another digest.
  ConformanceReport other = sampleReport();
  other.checks[1].figures[0].value += 1e-12;
  const Result<VerifiedCertificate> other_verified = verifyCertificate(certificateJson(other));
  ASSERT_TRUE(other_verified.ok());
  EXPECT_NE(other_verified->digest_sha256, verified->digest_sha256);
  // Edits: a message, an adapter's version, the digest itself, the digest removed.
  for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{
           {"no hook", "no hooks"}, {"\"version\":\"2.1\"", "\"version\":\"2.2\""},
           {verified->digest_sha256.substr(0, 8), "00000000"}}) {
    std::string edited = json;
    const std::size_t at = edited.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    edited.replace(at, from.size(), to);
    const Result<VerifiedCertificate> e = verifyCertificate(edited);
    ASSERT_FALSE(e.ok()) << from;
    EXPECT_EQ(e.error().kind(), ErrorKind::kInvalidArgument) << from;
  }
  std::string undigested = json;
  undigested.replace(undigested.find(verified->digest_sha256), 64, "");
  EXPECT_EQ(verifyCertificate(undigested).error().kind(), ErrorKind::kInvalidArgument);
  EXPECT_EQ(verifyCertificate("{\"verdict\":\"pass\"}").error().kind(), ErrorKind::kParse);  // no schema
  EXPECT_EQ(verifyCertificate("not json").error().kind(), ErrorKind::kParse);
  EXPECT_EQ(verifyCertificate("{\"schema\":\"x\",\"colour\":1}").error().kind(), ErrorKind::kParse);
}

TEST(JunitXml, OneTestcasePerCheckWithPropertiesFailuresAndSkips) {
  const std::string xml = junitXml(sampleReport());
  EXPECT_NE(xml.find("<testsuites name=\"rlw conformance\" tests=\"3\" failures=\"1\" skipped=\"1\""),
            std::string::npos);
  EXPECT_NE(xml.find("<testcase name=\"StopDecelerates/rx90\" classname=\"acme/RobotMotion\">"),
            std::string::npos);
  EXPECT_NE(xml.find("<property name=\"threshold_stop_time_s\" value=\"0.11\"/>"), std::string::npos);
  EXPECT_NE(xml.find("&amp; &lt;more&gt;"), std::string::npos);
  EXPECT_NE(xml.find("<skipped message=\"not verified: no hook\"/>"), std::string::npos);
}

TEST(HtmlReport, OnePageWithEveryCheckItsVerdictAndFiguresAndNothingFetched) {
  const std::string html = htmlReport(sampleReport());
  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0U);
  EXPECT_NE(html.find("<h1 class=\"fail\">RLW conformance: fail</h1>"), std::string::npos);
  EXPECT_NE(html.find("3 checks: 1 passed, 1 failed, 1 not verified"), std::string::npos);
  // A row per check, its class its verdict.
  EXPECT_NE(html.find("<tr class=\"pass\" id=\"acme/RobotMotion.PassesThroughEveryLocation/rx90\">"), std::string::npos);
  EXPECT_NE(html.find("<tr class=\"fail\" id=\"acme/RobotMotion.StopDecelerates/rx90\">"), std::string::npos);
  EXPECT_NE(html.find("<tr class=\"not-verified\" id=\"acme/RobotMotion.EmergencyStopDecelerates/rx90\">"
                      "<td>acme/RobotMotion.EmergencyStopDecelerates/rx90</td><td class=\"verdict\">not verified</td>"),
            std::string::npos);
  // The failed figure beyond its threshold, the figure for information without one.
  EXPECT_NE(html.find("<td>stop_time_s</td><td class=\"num\">0.3</td><td class=\"num\">&gt; 0.11</td>"),
            std::string::npos)
      << html;
  EXPECT_NE(html.find("<td>info_only</td><td class=\"num\">7</td><td class=\"num\">—</td>"), std::string::npos);
  EXPECT_NE(html.find("&amp; &lt;more&gt;"), std::string::npos);  // messages escaped
  EXPECT_EQ(html.find("<h2>Robot.Motion</h2>"), html.rfind("<h2>Robot.Motion</h2>"));  // one table a profile
  // Self-contained: no script, no link, no source fetched.
  for (const char* fetch : {"<script", "<link", "src=", "href=", "http"}) EXPECT_EQ(html.find(fetch), std::string::npos) << fetch;
}

// x = 0 … n−1 and y = f(x).
template <typename F>
Series seriesOf(std::string plot, std::string label, std::size_t n, F f, bool markers = false) {
  Series s{std::move(plot), std::move(label), "x (unit)", "y (unit)", {}, {}, markers};
  for (std::size_t i = 0; i < n; ++i) {
    s.x.push_back(static_cast<double>(i));
    s.y.push_back(f(static_cast<double>(i)));
  }
  return s;
}

TEST(Series, DownsamplingKeepsThePeaksTheBreaksAndTheBound) {
  // 1000 points of a ramp, with one spike up, one down and a lost sample.
  Series s = seriesOf("p", "l", 1000, [](double x) { return 0.01 * x; });
  s.y[123] = 50.0;
  s.y[777] = -20.0;
  s.y[500] = std::nan("");
  const Series d = downsampled(s);
  ASSERT_LE(d.x.size(), kMaxSeriesPoints);
  ASSERT_EQ(d.x.size(), d.y.size());
  EXPECT_GE(d.x.size(), 2U * (kMaxSeriesPoints / 3));  // a low and a high of every run
  EXPECT_EQ(d.plot, "p");
  EXPECT_EQ(d.label, "l");
  const auto at = [&](double x) { return std::find(d.x.begin(), d.x.end(), x) - d.x.begin(); };
  ASSERT_LT(static_cast<std::size_t>(at(123.0)), d.x.size());
  EXPECT_EQ(d.y[static_cast<std::size_t>(at(123.0))], 50.0);
  EXPECT_EQ(d.y[static_cast<std::size_t>(at(777.0))], -20.0);
  ASSERT_LT(static_cast<std::size_t>(at(500.0)), d.x.size());
  EXPECT_TRUE(std::isnan(d.y[static_cast<std::size_t>(at(500.0))]));
  EXPECT_EQ(std::count_if(d.y.begin(), d.y.end(), [](double y) { return std::isnan(y); }), 1);
  EXPECT_TRUE(std::is_sorted(d.x.begin(), d.x.end()));  // in their order
  EXPECT_EQ(d.x.front(), 0.0);                          // the ramp's lowest, first
  EXPECT_EQ(d.x.back(), 999.0);                         // and highest, last
  // Short enough already, or unplottable: as it was.
  const Series short_one = seriesOf("p", "l", kMaxSeriesPoints, [](double x) { return x; });
  EXPECT_EQ(downsampled(short_one), short_one);
  Series mismatched = seriesOf("p", "l", 1000, [](double x) { return x; });
  mismatched.y.pop_back();
  EXPECT_EQ(downsampled(mismatched), mismatched);
  EXPECT_LE(downsampled(s, 1).x.size(), 3U);
}

// sampleReport with a check of each profile that plots, as the checks do, and one whose series
// cannot be plotted.
ConformanceReport plottedReport() {
  ConformanceReport r = sampleReport();
  r.profiles = {"Robot.Motion", "Cell.Sync", "Cell.Calibration", "Cell.Tracking"};
  const auto check = [](std::string profile, std::string id, std::vector<Series> series) {
    CheckReport c{std::move(id), std::move(profile), "Check", "acme", "rx90", Verdict::kPass, {}, {}, "falldorf", {}};
    for (Series& s : series) c.series.push_back(downsampled(s));
    return c;
  };
  // A trapezoid of 100 mm/s over 1.2 s, 4 ms a sample.
  const auto trapezoid = [](double k) { return std::min({100.0, 1000.0 * 0.004 * k, 1000.0 * (1.2 - 0.004 * k)}); };
  r.checks.push_back(check("Robot.Motion", "acme/RobotMotion.CartesianSpeedWithinDescriptors/rx90",
                           {seriesOf("linear tool speed", "line", 301, trapezoid),
                            seriesOf("linear tool speed", "corner", 250, [](double k) { return 0.4 * k; }),
                            seriesOf("rotational tool speed", "corner", 250, [](double k) { return std::sin(0.02 * k); })}));
  r.checks.push_back(check("Cell.Sync", "acme/CellSync.SynchronisedResidual/rx90_with_falldorf",
                           {seriesOf("synchronised residual", "triggered", 800,
                                     [](double k) { return 10.0 * std::sin(0.37 * k); })}));
  r.checks.push_back(check("Cell.Calibration", "acme/CellCalibration.LaserToolConverges/rx90_with_falldorf",
                           {seriesOf("calibration convergence", "orientation", 4, [](double k) { return 30.0 / (1.0 + k * k); }, true)}));
  r.checks.back().series.back().log_y = true;
  r.checks.push_back(check("Cell.Tracking", "acme/CellTracking.TracksTheLineWithoutRobotErrors/rx90_with_falldorf",
                           {seriesOf("weld errors along the seam", "lateral", 900, [](double k) { return 0.01 * std::cos(0.01 * k); }),
                            seriesOf("weld errors along the seam", "focal", 900, [](double k) { return 0.02 * std::sin(0.01 * k); })}));
  Series broken = seriesOf("nothing to see", "empty", 3, [](double) { return std::nan(""); });
  r.checks.push_back(check("Cell.Tracking", "acme/CellTracking.KeepsTheSensorOnTheSeam/rx90_with_falldorf", {broken}));
  return r;
}

TEST(HtmlReport, ThePlotsOfEveryCheckBelowItsProfilesTableAndNothingFetched) {
  const std::string html = htmlReport(plottedReport());
  // A plot per check and plot title, inline; the one without a finite point says why.
  std::size_t svgs = 0;
  for (std::size_t at = html.find("<svg "); at != std::string::npos; at = html.find("<svg ", at + 1)) ++svgs;
  EXPECT_EQ(svgs, 5U);
  for (const char* title : {"linear tool speed", "rotational tool speed", "synchronised residual",
                            "calibration convergence", "weld errors along the seam"}) {
    EXPECT_NE(html.find(std::string(">") + title + "</text>"), std::string::npos) << title;
  }
  EXPECT_NE(html.find("<p class=\"fail\">nothing to see: not plotted: the plot has no finite point</p>"),
            std::string::npos);
  EXPECT_NE(html.find("<h3>Cell.Sync: plots</h3>"), std::string::npos);
  EXPECT_EQ(html.find("<h3>Robot.Motion: plots</h3>"), html.rfind("<h3>Robot.Motion: plots</h3>"));
  // Below its table: after the last row of its profile.
  EXPECT_LT(html.find("id=\"acme/RobotMotion.CartesianSpeedWithinDescriptors/rx90\""),
            html.find("<h3>Robot.Motion: plots</h3>"));
  EXPECT_LT(html.find("<h3>Robot.Motion: plots</h3>"), html.find("<h2>Cell.Sync</h2>"));
  // The calibration's iterations as points, one a iteration.
  const std::size_t calibration = html.find("calibration convergence</text>");
  std::size_t dots = 0;
  for (std::size_t at = html.find("<circle", calibration); at != std::string::npos && at < html.find("</svg>", calibration);
       at = html.find("<circle", at + 1)) {
    ++dots;
  }
  EXPECT_EQ(dots, 4U);
  for (const char* fetch : {"<script", "<link", "src=", "href=", "http", "<?xml"}) {
    EXPECT_EQ(html.find(fetch), std::string::npos) << fetch;
  }
  EXPECT_LT(html.size(), 64U * 1024U);  // five plots of at most 200 points a series
}

TEST(CertificateJson, TheSeriesTravelBesideTheCertificateNotInIt) {
  ConformanceReport without = plottedReport();
  for (CheckReport& c : without.checks) c.series.clear();
  const std::string with_series = certificateJson(plottedReport());
  EXPECT_EQ(with_series, certificateJson(without));  // the same bytes, so the same digest
  EXPECT_EQ(with_series.find("tool speed"), std::string::npos);
}

// The path of the headless browser (Debian's chromium-headless-shell), or empty.
std::string headlessChromium() {
  const char* path = std::getenv("PATH");
  std::istringstream dirs(path != nullptr ? path : "");
  for (std::string dir; std::getline(dirs, dir, ':');) {
    for (const char* name : {"chromium-headless-shell", "chromium"}) {
      const std::string candidate = dir + "/" + name;
      if (::access(candidate.c_str(), X_OK) == 0) return candidate;
    }
  }
  return {};
}

// Measures, in the page as the browser laid it out, every plot: its size on the page, its paths
// (the series' lines) and those the browser gives a length and an extent, its circles with an
// extent. One line a figure, into the DOM: "<width> <height> <paths> <drawn paths> <dots> <caption>".
constexpr const char* kMeasurePlots = R"(<script>
(function () {
  var lines = [];
  document.querySelectorAll('figure.plot').forEach(function (f) {
    var svg = f.querySelector('svg');
    var caption = f.querySelector('figcaption').textContent;
    if (!svg) { lines.push('0 0 0 0 0 ' + caption); return; }
    var box = svg.getBoundingClientRect();
    var paths = Array.from(svg.querySelectorAll('path'));
    var drawn = paths.filter(function (p) {
      var b = p.getBBox();
      return p.getTotalLength() > 0 && b.width > 0 && b.height > 0;
    }).length;
    var dots = Array.from(svg.querySelectorAll('circle')).filter(function (c) {
      var b = c.getBBox();
      return b.width > 0 && b.height > 0;
    }).length;
    lines.push([Math.round(box.width), Math.round(box.height), paths.length, drawn, dots, caption].join(' '));
  });
  var out = document.createElement('pre');
  out.id = 'rlw-measured';
  out.textContent = lines.join('\n');
  document.body.appendChild(out);
})();
</script>)";

TEST(HtmlReportInBrowser, HeadlessChromiumRendersEveryPlot) {
  const std::string browser = headlessChromium();
  if (browser.empty()) {
    const char* ci = std::getenv("CI");
    const std::string why =
        "headless Chromium is not installed (Debian's chromium-headless-shell; scripts/install-deps.sh "
        "installs it): the HTML report's plots were NOT checked in a browser";
    if (ci != nullptr && *ci != '\0') FAIL() << why << " — and CI must check them";
    std::fprintf(stderr, "\n*** %s ***\n\n", why.c_str());
    GTEST_SKIP() << why;
  }
  const std::string html = htmlReport(plottedReport());
  // The page as written, the measuring script added at its end (the page itself has none).
  ASSERT_EQ(html.find("<script"), std::string::npos);
  std::string measured_page = html;
  measured_page.insert(measured_page.rfind("</body>"), kMeasurePlots);
  const std::string dir = testing::TempDir() + "rlw_html_report_" + std::to_string(::getpid());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string page = dir + "/report.html";
  std::ofstream(page) << measured_page;
  // Root needs --no-sandbox; the profile in the temporary directory; nothing on the network.
  const std::string command = "timeout 120 '" + browser + "' --headless --no-sandbox --disable-gpu --no-first-run " +
                              "--disable-background-networking --disable-extensions --user-data-dir='" + dir +
                              "/profile' --dump-dom 'file://" + page + "' 2>'" + dir + "/stderr'";
  std::string dom;
  FILE* pipe = ::popen(command.c_str(), "r");
  ASSERT_NE(pipe, nullptr) << command;
  char buffer[65536];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;) dom.append(buffer, n);
  const int status = ::pclose(pipe);
  std::ifstream err_file(dir + "/stderr");
  const std::string err((std::istreambuf_iterator<char>(err_file)), std::istreambuf_iterator<char>());
  std::filesystem::remove_all(dir);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << command << "\n" << err;
  // The DOM after the page loaded: the plots as SVG elements with their paths' data.
  const std::size_t begin = dom.find("<pre id=\"rlw-measured\">");
  ASSERT_NE(begin, std::string::npos) << dom.substr(0, 2000) << "\n" << err;
  const std::size_t text = begin + std::string("<pre id=\"rlw-measured\">").size();
  std::istringstream measured(dom.substr(text, dom.find("</pre>", text) - text));
  struct Measured {
    int width, height, paths, drawn, dots;
    std::string caption;
  };
  std::vector<Measured> plots;
  for (std::string line; std::getline(measured, line);) {
    std::istringstream in(line);
    Measured m{};
    in >> m.width >> m.height >> m.paths >> m.drawn >> m.dots >> m.caption;
    plots.push_back(m);
  }
  // Robot.Motion's two plots, Cell.Sync's, Cell.Calibration's, Cell.Tracking's, and the one that
  // could not be drawn.
  ASSERT_EQ(plots.size(), 6U) << dom.substr(begin, 1000);
  const std::vector<std::pair<int, int>> expected = {{2, 0}, {1, 0}, {1, 0}, {0, 4}, {2, 0}, {0, 0}};
  for (std::size_t i = 0; i + 1 < plots.size(); ++i) {
    const Measured& m = plots[i];
    EXPECT_GT(m.width, 300) << m.caption;  // laid out at a readable size
    EXPECT_GT(m.height, 150) << m.caption;
    EXPECT_EQ(m.paths, expected[i].first) << m.caption;
    EXPECT_EQ(m.drawn, expected[i].first) << m.caption;  // every line has a length and an extent
    EXPECT_EQ(m.dots, expected[i].second) << m.caption;
  }
  EXPECT_EQ(plots.back().width, 0) << plots.back().caption;  // no SVG: the reason instead
  EXPECT_EQ(plots[3].caption, "acme/CellCalibration.LaserToolConverges/rx90_with_falldorf");
  // In the DOM the browser built, each line's path data has its points.
  std::size_t lines_with_data = 0;
  for (std::size_t at = dom.find("<path d=\"M"); at != std::string::npos; at = dom.find("<path d=\"M", at + 1)) {
    const std::string d = dom.substr(at, dom.find('"', at + 9) - at);
    if (std::count(d.begin(), d.end(), 'L') >= 3) ++lines_with_data;
  }
  EXPECT_EQ(lines_with_data, 6U);
}

TEST(ReportSummary, AVerdictPerCheckAndEveryFigureAgainstItsThreshold) {
  const std::string text = reportSummary(sampleReport());
  EXPECT_NE(text.find("PASS acme/RobotMotion.PassesThroughEveryLocation/rx90"), std::string::npos) << text;
  EXPECT_NE(text.find("FAIL acme/RobotMotion.StopDecelerates/rx90"), std::string::npos);
  EXPECT_NE(text.find("NOT VERIFIED acme/RobotMotion.EmergencyStopDecelerates/rx90"), std::string::npos);
  EXPECT_NE(text.find("stop_time_s"), std::string::npos);
  EXPECT_NE(text.find("sensor falldorf: falldorf-s5a 1.2\n"), std::string::npos) << text;
  EXPECT_NE(text.find("3 checks: 1 passed, 1 failed, 1 not verified: FAIL"), std::string::npos);
}

TEST(ReportSummary, APartialRunSaysSoInTheSummaryThePageAndTheCertificate) {
  ConformanceReport report = sampleReport();
  report.selected_checks = {"PassesThroughEveryLocation", "StopDecelerates", "EmergencyStopDecelerates"};
  const std::string note =
      "partial: only the checks PassesThroughEveryLocation, StopDecelerates, EmergencyStopDecelerates of "
      "Robot.Motion ran (--check); not a certificate of the whole profiles";
  EXPECT_EQ(partialNote(report), note);
  EXPECT_EQ(partialNote(sampleReport()), "");
  const std::string text = reportSummary(report);
  EXPECT_NE(text.find("\n" + note + "\n"), std::string::npos) << text;
  EXPECT_NE(text.find("3 checks: 1 passed, 1 failed, 1 not verified: FAIL (partial: the checks selected only)\n"),
            std::string::npos)
      << text;
  const std::string html = htmlReport(report);
  EXPECT_NE(html.find("<h1 class=\"fail\">RLW conformance: fail (partial)</h1>"), std::string::npos);
  EXPECT_NE(html.find("<p class=\"partial not-verified\">" + note + "</p>"), std::string::npos);
  // In the certificate, under its digest: removing the selection is an edit.
  const std::string json = certificateJson(report);
  const Result<VerifiedCertificate> verified = verifyCertificate(json);
  ASSERT_TRUE(verified.ok()) << verified.error().message();
  EXPECT_EQ(verified->selected_checks, report.selected_checks);
  std::string whole = json;
  const std::string selection = R"("selected_checks":["PassesThroughEveryLocation","StopDecelerates","EmergencyStopDecelerates"])";
  const std::size_t at = whole.find(selection);
  ASSERT_NE(at, std::string::npos) << json;
  whole.replace(at, selection.size(), R"("selected_checks":[])");
  const Result<VerifiedCertificate> edited = verifyCertificate(whole);
  ASSERT_FALSE(edited.ok());
  EXPECT_EQ(edited.error().kind(), ErrorKind::kInvalidArgument);
}

// A vendor's runner (rlw_add_conformance's main) over the adapters of this binary, emulator (rx90,
// rx130) and faulty: one cheap check of each robot, its certificate, JUnit XML and HTML report written; its usage
// errors. Exit code, standard error.
std::string readWhole(const std::string& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(RunnerMain, RunsTheChecksSelectedAndWritesTheHtmlReport) {
  const std::string dir = ::testing::TempDir();
  const std::string json = dir + "rlw_runner_main.json";
  const std::string html = dir + "rlw_runner_main.html";
  const std::string junit = dir + "rlw_runner_main.xml";
  const char* const argv[] = {"acme_runner", "--check", "MotionWithPowerOffRefused", "--json", json.c_str(),
                              "--junit", junit.c_str(), "--html", html.c_str()};
  ASSERT_EQ(runnerMain(static_cast<int>(std::size(argv)), argv), 0);
  const std::string certificate = readWhole(json);
  const Result<VerifiedCertificate> verified = verifyCertificate(certificate);
  ASSERT_TRUE(verified.ok()) << verified.error().message() << certificate;
  EXPECT_EQ(verified->checks, 3U);  // the emulator's rx90 and rx130, faulty's rx90
  EXPECT_EQ(verified->selected_checks, (std::vector<std::string>{"MotionWithPowerOffRefused"}));
  // The page of `rlw conformance --html` (html_report.hpp): both checks, passed, partial.
  const std::string page = readWhole(html);
  EXPECT_EQ(page.rfind("<!DOCTYPE html>", 0), 0U);
  EXPECT_NE(page.find("<h1 class=\"pass\">RLW conformance: pass (partial)</h1>"), std::string::npos) << page;
  for (const char* id : {"emulator/RobotMotion.MotionWithPowerOffRefused/rx90", "emulator/RobotMotion.MotionWithPowerOffRefused/rx130",
                         "faulty/RobotMotion.MotionWithPowerOffRefused/rx90"}) {
    EXPECT_NE(page.find(std::string("<tr class=\"pass\" id=\"") + id + "\">"), std::string::npos) << id;
  }
  EXPECT_NE(readWhole(junit).find("MotionWithPowerOffRefused"), std::string::npos);
  // Usage errors, exit 2, before anything runs: an unknown check (the message lists the checks),
  // --html without its file, one file for two outputs.
  const char* const unknown[] = {"acme_runner", "--check", "NoSuchCheck"};
  EXPECT_EQ(runnerMain(3, unknown), 2);
  const char* const no_file[] = {"acme_runner", "--html"};
  EXPECT_EQ(runnerMain(2, no_file), 2);
  const char* const same[] = {"acme_runner", "--json", json.c_str(), "--html", json.c_str()};
  EXPECT_EQ(runnerMain(5, same), 2);
  for (const std::string& f : {json, html, junit}) std::remove(f.c_str());
}

TEST(Runner, KnowsTheRegisteredAdaptersAndChecks) {
  // The emulator of the registration file, and the faulty one of broken_robot_test.cpp.
  EXPECT_EQ(registeredAdapters(), (std::vector<std::string>{"emulator", "faulty"}));
  const std::vector<std::string> checks = registeredChecks(profiles().front());
  EXPECT_EQ(checks.size(), 13U);
  EXPECT_EQ(checks.front(), "JointPositionsMatchVelocities");
}

TEST(Runner, RefusesUnknownNamesAndListsTheAllowedOnes) {
  const Result<ConformanceReport> robot = runConformance({{"nosuch"}, {}});
  ASSERT_FALSE(robot.ok());
  EXPECT_EQ(robot.error().kind(), ErrorKind::kNotFound);
  EXPECT_EQ(robot.error().message(),
            "unknown robot adapter 'nosuch'; this build certifies: emulator, faulty");
  const Result<ConformanceReport> profile = runConformance({{"emulator"}, {"Robot.Nothing"}});
  ASSERT_FALSE(profile.ok());
  EXPECT_EQ(profile.error().message(),
            "unknown profile 'Robot.Nothing'; profiles are: Robot.Motion, Cell.Sync, Cell.Calibration, Cell.Tracking");
  EXPECT_EQ(runConformance({}).error().kind(), ErrorKind::kInvalidArgument);
}

}  // namespace
}  // namespace rlw::conformance::test

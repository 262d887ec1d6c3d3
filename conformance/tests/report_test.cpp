// report_test.cpp — the certificate's JSON through protobuf's JSON mapping, the JUnit XML and the
// summary of a report with a pass, a failure and a skip; the runner's refusals.
#include <limits>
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
       ""},
      {"acme/RobotMotion.StopDecelerates/rx90",
       "Robot.Motion",
       "StopDecelerates",
       "acme",
       "rx90",
       Verdict::kFail,
       {Figure{"stop_time_s", 0.3, 0.11, "stop-line"}, Figure{"info_only", 7.0, std::nullopt, ""}},
       {"stop_time_s 0.3 exceeds 0.11 (stop-line) & <more>"},
       ""},
      {"acme/RobotMotion.EmergencyStopDecelerates/rx90",
       "Robot.Motion",
       "EmergencyStopDecelerates",
       "acme",
       "rx90",
       Verdict::kNotVerified,
       {},
       {"no hook"},
       ""},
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
  EXPECT_EQ(verified->schema, "rlw.conformance.certificate/2");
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

TEST(ReportSummary, AVerdictPerCheckAndEveryFigureAgainstItsThreshold) {
  const std::string text = reportSummary(sampleReport());
  EXPECT_NE(text.find("PASS acme/RobotMotion.PassesThroughEveryLocation/rx90"), std::string::npos) << text;
  EXPECT_NE(text.find("FAIL acme/RobotMotion.StopDecelerates/rx90"), std::string::npos);
  EXPECT_NE(text.find("NOT VERIFIED acme/RobotMotion.EmergencyStopDecelerates/rx90"), std::string::npos);
  EXPECT_NE(text.find("stop_time_s"), std::string::npos);
  EXPECT_NE(text.find("sensor falldorf: falldorf-s5a 1.2\n"), std::string::npos) << text;
  EXPECT_NE(text.find("3 checks: 1 passed, 1 failed, 1 not verified: FAIL"), std::string::npos);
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

// conformance_command_test.cpp — `rlw conformance`: the emulator passes every check of every
// profile — Robot.Motion, Cell.Sync, Cell.Calibration and Cell.Tracking with its sensor — with its
// figures; the certificate in a file, the summary on standard error, the JUnit XML and the HTML
// report beside it, all from one run (emulator_certificate.hpp); the certificate verifies and an
// edited one does not; the listing; unknown names and a cell profile without a sensor as usage
// errors.
#include <cstdio>
#include <fstream>
#include <sstream>

#include "emulator_certificate.hpp"

namespace rlw::cli::test {
namespace {

std::string temporaryPath(const std::string& name) { return testing::TempDir() + "rlw_conformance_" + name; }

// Every profile: 26 checks of Robot.Motion (13 for each arm), 7 of Cell.Sync, 5 of Cell.Tracking and
// those of Cell.Calibration.
constexpr std::size_t kRobotMotionChecks = 26;

TEST(Conformance, TheEmulatorPassesEveryCheckWithItsFigures) {
  const EmulatorCertificate& run = emulatorCertificate();
  ASSERT_EQ(run.outcome.code, 0) << run.outcome.err;
  EXPECT_TRUE(run.outcome.out.empty());  // the certificate went to --json
  ASSERT_EQ(lines(run.json).size(), 1U);
  const auto& f = run.certificate.fields();
  EXPECT_EQ(f.at("verdict").string_value(), "pass");
  EXPECT_EQ(f.at("suite_version").string_value(), "0.5.0");
  EXPECT_EQ(f.at("schema").string_value(), "rlw.conformance.certificate/3");
  EXPECT_FALSE(f.at("sdk_version").string_value().empty());
  EXPECT_FALSE(f.at("git_revision").string_value().empty());
  const std::string date = f.at("date_utc").string_value();
  EXPECT_EQ(date.size(), 20U) << date;  // 2026-12-16T09:10:42Z
  EXPECT_EQ(date.back(), 'Z') << date;
  EXPECT_FALSE(f.at("machine").string_value().empty());
  EXPECT_EQ(f.at("digest_sha256").string_value().size(), 64U);
  const auto& profiles = f.at("profiles").list_value().values();
  ASSERT_EQ(profiles.size(), 4);
  EXPECT_EQ(profiles[0].string_value(), "Robot.Motion");
  const auto& adapters = f.at("adapters").list_value().values();
  ASSERT_EQ(adapters.size(), 2);  // the emulated RX90 and RX130
  EXPECT_EQ(adapters[0].struct_value().fields().at("name").string_value(), "emulator");
  EXPECT_FALSE(adapters[0].struct_value().fields().at("version").string_value().empty());
  const auto checks = static_cast<std::size_t>(f.at("checks").list_value().values_size());
  EXPECT_GT(checks, kRobotMotionChecks + 7 + 5);
  EXPECT_EQ(number(f.at("passed")), static_cast<double>(checks));
  for (const auto& c : f.at("checks").list_value().values()) {
    EXPECT_EQ(c.struct_value().fields().at("verdict").string_value(), "pass")
        << c.struct_value().fields().at("id").string_value();
  }
  const std::vector<google::protobuf::Struct> motion = checksOfProfile(run.certificate, "Robot.Motion");
  ASSERT_EQ(motion.size(), kRobotMotionChecks);
  for (const auto& c : motion) {
    const auto& check = c.fields();
    const auto& figures = check.at("figures").list_value().values();
    EXPECT_FALSE(figures.empty()) << check.at("id").string_value();
    for (const auto& figure : figures) {
      const auto& fig = figure.struct_value().fields();
      ASSERT_EQ(fig.count("threshold"), 1U) << fig.at("name").string_value();
      EXPECT_LE(number(fig.at("value")), number(fig.at("threshold"))) << fig.at("name").string_value();
    }
  }
  const std::string& err = run.outcome.err;
  EXPECT_NE(err.find("PASS emulator/RobotMotion.PassesThroughEveryLocation/rx90"), std::string::npos) << err;
  EXPECT_NE(err.find("max_location_miss_um"), std::string::npos);
  const std::string total = std::to_string(checks);
  EXPECT_NE(err.find(total + " checks: " + total + " passed, 0 failed, 0 not verified: PASS"), std::string::npos)
      << err;
  EXPECT_NE(run.junit.find("tests=\"" + total + "\" failures=\"0\""), std::string::npos) << run.junit.substr(0, 300);
  EXPECT_NE(run.junit.find("<property name=\"threshold_max_joint_velocity_jump_rad_s\""), std::string::npos);
}

TEST(Conformance, TheHtmlReportBesideItHasAPassingRowPerCheck) {
  const EmulatorCertificate& run = emulatorCertificate();
  ASSERT_EQ(run.outcome.code, 0) << run.outcome.err;
  std::size_t rows = 0;
  for (std::size_t at = run.html.find("<tr class=\"pass\" id=\"emulator/RobotMotion."); at != std::string::npos;
       at = run.html.find("<tr class=\"pass\" id=\"emulator/RobotMotion.", at + 1)) {
    ++rows;
  }
  EXPECT_EQ(rows, kRobotMotionChecks);
  EXPECT_EQ(run.html.find("class=\"fail\""), std::string::npos);
}

TEST(Conformance, TheCertificateVerifiesAndAnEditedOneDoesNot) {
  const EmulatorCertificate& run = emulatorCertificate();
  ASSERT_EQ(run.outcome.code, 0) << run.outcome.err;
  const std::string path = temporaryPath("certificate.json");
  std::ofstream(path, std::ios::binary) << run.json;  // as written
  const auto& f = run.certificate.fields();
  const auto checks = static_cast<std::size_t>(f.at("checks").list_value().values_size());

  // As written, it verifies; given bare or as --certificate.
  const Outcome verified = runRlw({"conformance", "verify", path});
  ASSERT_EQ(verified.code, 0) << verified.err;
  const auto summary = parseJson(verified.out);
  EXPECT_TRUE(summary.fields().at("verified").bool_value());
  EXPECT_EQ(summary.fields().at("digest_sha256").string_value(), f.at("digest_sha256").string_value());
  EXPECT_EQ(summary.fields().at("checks").number_value(), static_cast<double>(checks));
  EXPECT_FALSE(summary.fields().at("partial").bool_value());  // every check of the profiles
  EXPECT_EQ(summary.fields().at("selected_checks").list_value().values_size(), 0);
  EXPECT_EQ(runRlw({"conformance", "verify", "--certificate", path}).code, 0);

  // One figure's value edited by a single digit: detected, exit 1, both digests named.
  std::string text = run.json;
  const std::size_t at = text.find("\"value\":");
  ASSERT_NE(at, std::string::npos);
  std::size_t digit = text.find_first_of("123456789", at);
  text[digit] = text[digit] == '9' ? '8' : static_cast<char>(text[digit] + 1);
  const std::string edited_path = temporaryPath("edited.json");
  std::ofstream(edited_path, std::ios::binary) << text;
  const Outcome edited = runRlw({"conformance", "verify", edited_path});
  EXPECT_EQ(edited.code, 1);
  EXPECT_TRUE(edited.out.empty());
  EXPECT_NE(edited.err.find("was edited after it was written"), std::string::npos) << edited.err;

  // A verdict turned from fail to pass the same way; and a file that is no certificate.
  std::string flipped = run.json;
  const std::string passed = "\"passed\":" + std::to_string(checks);
  const std::size_t passed_at = flipped.find(passed);
  ASSERT_NE(passed_at, std::string::npos);
  flipped.replace(passed_at, passed.size(), "\"passed\":" + std::to_string(checks - 1));
  std::ofstream(edited_path, std::ios::binary) << flipped;
  EXPECT_EQ(runRlw({"conformance", "verify", edited_path}).code, 1);
  std::ofstream(edited_path, std::ios::binary) << "{\"checks\":[], \"colour\":\"green\"}";
  const Outcome other = runRlw({"conformance", "verify", edited_path});
  EXPECT_EQ(other.code, 1);
  EXPECT_NE(other.err.find("rlw conformance verify: parse: "), std::string::npos) << other.err;
  EXPECT_EQ(runRlw({"conformance", "verify"}).code, 2);
  EXPECT_EQ(runRlw({"conformance", "verify", path, path}).code, 2);
  std::remove(edited_path.c_str());
  std::remove(path.c_str());
}

TEST(Conformance, TheEmulatedCellAndTheThesisTrackerPassEveryCheckOfCellTracking) {
  const EmulatorCertificate& run = emulatorCertificate();
  ASSERT_EQ(run.outcome.code, 0) << run.outcome.err;
  const std::vector<google::protobuf::Struct> checks = checksOfProfile(run.certificate, "Cell.Tracking");
  ASSERT_EQ(checks.size(), 5U);
  bool found_line = false;
  for (const auto& c : checks) {
    const auto& check = c.fields();
    EXPECT_EQ(check.at("verdict").string_value(), "pass") << check.at("id").string_value();
    if (check.at("name").string_value() != "TracksTheLineWithoutRobotErrors") continue;
    for (const auto& figure : check.at("figures").list_value().values()) {
      const auto& fig = figure.struct_value().fields();
      if (fig.at("name").string_value() != "lateral_error_max_mm") continue;
      found_line = true;
      EXPECT_EQ(number(fig.at("threshold")), 0.05);
      EXPECT_LE(number(fig.at("value")), 0.05);
    }
  }
  EXPECT_TRUE(found_line);
  EXPECT_NE(run.outcome.err.find("PASS emulator/CellTracking.KeepsTheSensorOnTheSeam/rx90_thesis_with_emulator"),
            std::string::npos)
      << run.outcome.err;
}

TEST(Conformance, TheEmulatedCellPassesEveryCheckOfCellSync) {
  const EmulatorCertificate& run = emulatorCertificate();
  ASSERT_EQ(run.outcome.code, 0) << run.outcome.err;
  const auto& f = run.certificate.fields();
  EXPECT_EQ(f.at("profiles").list_value().values(1).string_value(), "Cell.Sync");
  ASSERT_EQ(f.at("sensors").list_value().values_size(), 1);
  const auto& sensor = f.at("sensors").list_value().values(0).struct_value().fields();
  EXPECT_EQ(sensor.at("name").string_value(), "emulator");
  EXPECT_EQ(sensor.at("reported_name").string_value(), "emulator");
  EXPECT_FALSE(sensor.at("version").string_value().empty());
  const std::vector<google::protobuf::Struct> checks = checksOfProfile(run.certificate, "Cell.Sync");
  ASSERT_EQ(checks.size(), 7U);
  bool found_delay = false;
  for (const auto& c : checks) {
    const auto& check = c.fields();
    EXPECT_EQ(check.at("verdict").string_value(), "pass") << check.at("id").string_value();
    EXPECT_EQ(check.at("sensor").string_value(), "emulator");
    EXPECT_EQ(check.at("robot").string_value(), "rx90");
    EXPECT_EQ(check.at("id").string_value(),
              "emulator/CellSync." + check.at("name").string_value() + "/rx90_with_emulator");
    for (const auto& figure : check.at("figures").list_value().values()) {
      const auto& fig = figure.struct_value().fields();
      if (fig.at("name").string_value() != "delay_error_ms") continue;
      found_delay = true;
      EXPECT_EQ(number(fig.at("threshold")), 0.1);
      EXPECT_LE(number(fig.at("value")), 0.1);
    }
  }
  EXPECT_TRUE(found_delay);
  EXPECT_NE(run.outcome.err.find("PASS emulator/CellSync.FindsTheDelay/rx90_with_emulator"), std::string::npos)
      << run.outcome.err;
  EXPECT_NE(run.outcome.err.find("residual_max_um"), std::string::npos);
}
TEST(Conformance, AChecksSelectedRunAloneAndTheirCertificateSaysItIsPartial) {
  // A vendor re-running one check: it alone runs, and the certificate, the summary and the page say
  // that they are partial; the certificate still verifies, and says so too.
  const std::string json = temporaryPath("partial.json");
  const std::string html = temporaryPath("partial.html");
  const Outcome o = runRlw({"conformance", "--robot", "emulator", "--check", "MotionWithPowerOffRefused", "--json",
                            json, "--html", html});
  ASSERT_EQ(o.code, 0) << o.err;
  const auto certificate = parseJson(readFile(json));
  const auto& f = certificate.fields();
  ASSERT_EQ(f.at("checks").list_value().values_size(), 2);  // the emulator's rx90 and rx130
  EXPECT_EQ(f.at("checks").list_value().values(0).struct_value().fields().at("id").string_value(),
            "emulator/RobotMotion.MotionWithPowerOffRefused/rx90");
  EXPECT_EQ(f.at("checks").list_value().values(1).struct_value().fields().at("id").string_value(),
            "emulator/RobotMotion.MotionWithPowerOffRefused/rx130");
  ASSERT_EQ(f.at("selected_checks").list_value().values_size(), 1);
  EXPECT_EQ(f.at("selected_checks").list_value().values(0).string_value(), "MotionWithPowerOffRefused");
  EXPECT_EQ(f.at("profiles").list_value().values_size(), 1);
  EXPECT_NE(o.err.find("partial: only the checks MotionWithPowerOffRefused of Robot.Motion ran (--check)"),
            std::string::npos)
      << o.err;
  EXPECT_NE(readFile(html).find("RLW conformance: pass (partial)"), std::string::npos);
  const Outcome verified = runRlw({"conformance", "verify", json});
  ASSERT_EQ(verified.code, 0) << verified.err;
  EXPECT_TRUE(parseJson(verified.out).fields().at("partial").bool_value());
  EXPECT_EQ(parseJson(verified.out).fields().at("selected_checks").list_value().values(0).string_value(),
            "MotionWithPowerOffRefused");
  std::remove(json.c_str());
  std::remove(html.c_str());
}

TEST(Conformance, ListsTheRobotsSensorsProfilesAndChecks) {
  const Outcome o = runRlw({"conformance", "--list"});
  ASSERT_EQ(o.code, 0) << o.err;
  const auto json = parseJson(o.out);
  EXPECT_EQ(json.fields().at("robots").list_value().values(0).string_value(), "emulator");
  EXPECT_EQ(json.fields().at("sensors").list_value().values(0).string_value(), "emulator");
  const auto& profile = json.fields().at("profiles").list_value().values(0).struct_value().fields();
  EXPECT_EQ(profile.at("name").string_value(), "Robot.Motion");
  EXPECT_FALSE(profile.at("needs_sensor").bool_value());
  EXPECT_EQ(profile.at("checks").list_value().values_size(), 13);
  const auto& cell = json.fields().at("profiles").list_value().values(1).struct_value().fields();
  EXPECT_EQ(cell.at("name").string_value(), "Cell.Sync");
  EXPECT_TRUE(cell.at("needs_sensor").bool_value());
  EXPECT_EQ(cell.at("checks").list_value().values_size(), 7);
}

TEST(Conformance, UnknownNamesAreUsageErrorsListingWhatIsAllowed) {
  const Outcome robot = runRlw({"conformance", "--robot", "acme"});
  EXPECT_EQ(robot.code, 2);
  EXPECT_TRUE(robot.out.empty());
  EXPECT_EQ(robot.err,
            "rlw conformance: not_found: --robot: unknown robot adapter 'acme'; this build certifies: emulator, remote, or a server tcp://HOST:PORT\n");
  const Outcome profile = runRlw({"conformance", "--robot", "emulator", "--profile", "Robot.Dance"});
  EXPECT_EQ(profile.code, 2);
  EXPECT_EQ(
      profile.err,
      "rlw conformance: not_found: --profile: unknown profile 'Robot.Dance'; profiles are: Robot.Motion, "
      "Cell.Sync, Cell.Calibration, Cell.Tracking\n");
  const Outcome sensor = runRlw({"conformance", "--robot", "emulator", "--sensor", "falldorf"});
  EXPECT_EQ(sensor.code, 2);
  EXPECT_EQ(
      sensor.err,
      "rlw conformance: not_found: --sensor: unknown sensor adapter 'falldorf'; this build certifies: emulator, remote, or a server tcp://HOST:PORT\n");
  const Outcome cell = runRlw({"conformance", "--robot", "emulator", "--profile", "Cell.Sync"});
  EXPECT_EQ(cell.code, 2);
  EXPECT_TRUE(cell.out.empty());
  EXPECT_EQ(
      cell.err,
      "rlw conformance: invalid_argument: the profile Cell.Sync tests a robot with a sensor on it: choose a "
      "sensor adapter too; this build certifies: emulator, remote\n");
  // A check no profile has, before anything runs; one of a profile not chosen, when it runs.
  const Outcome check = runRlw({"conformance", "--robot", "emulator", "--check", "Dances"});
  EXPECT_EQ(check.code, 2);
  EXPECT_TRUE(check.out.empty());
  EXPECT_EQ(check.err.rfind("rlw conformance: not_found: --check: unknown check 'Dances'; this build's checks: "
                            "JointPositionsMatchVelocities, ",
                            0),
            0U)
      << check.err;
  const Outcome elsewhere =
      runRlw({"conformance", "--robot", "emulator", "--profile", "Robot.Motion", "--check", "FindsTheDelay"});
  EXPECT_EQ(elsewhere.code, 2);
  EXPECT_EQ(elsewhere.err.rfind("rlw conformance: not_found: unknown check 'FindsTheDelay': no profile of this run "
                                "has it; allowed: JointPositionsMatchVelocities, ",
                                0),
            0U)
      << elsewhere.err;
  const Outcome none = runRlw({"conformance"});
  EXPECT_EQ(none.code, 2);
  EXPECT_EQ(none.err,
            "rlw conformance: invalid_argument: choose a robot adapter; this build certifies: emulator, remote\n");
}

}  // namespace
}  // namespace rlw::cli::test

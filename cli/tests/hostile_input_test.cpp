// hostile_input_test.cpp — the cases of issue 9 and others of their kinds, per command, and each
// range at both ends: a value outside its range exits 2 at once naming the range; the ends run;
// standard input and files are read only up to their caps (/dev/zero ends at once); a full disk
// or a full standard output is a failure naming the file; an estimate not sure enough, or a
// result with no data, fails; an error is one printable line. The cases that need the real binary
// (a full standard output, /dev/zero on standard input, the memory a command takes) run it as a
// child process, killed at a bound so that a hang fails its test.
#include <dirent.h>
#include <sys/stat.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <fmt/format.h>

#include "rlw/core/printable_text.hpp"
#include "run_process.hpp"
#include "run_rlw.hpp"

namespace rlw::cli::test {
namespace {

std::vector<std::string> with(std::vector<std::string> words, const std::vector<std::string>& more) {
  words.insert(words.end(), more.begin(), more.end());
  return words;
}

// Exit 2 at once: nothing on standard output, one printable line starting with `prefix`.
void expectUsage(const Outcome& o, const std::string& prefix, const std::string& what) {
  EXPECT_EQ(o.code, 2) << what << ": " << o.err;
  EXPECT_TRUE(o.out.empty()) << what << ": " << o.out;
  EXPECT_EQ(lines(o.err).size(), 1U) << what << ": " << o.err;
  EXPECT_EQ(o.err.rfind(prefix, 0), 0U) << what << ": " << o.err;
}

// Exit 1: the last line of standard error is the one printable error line, starting with `prefix`.
void expectFailure(const Outcome& o, const std::string& prefix, const std::string& what) {
  EXPECT_EQ(o.code, 1) << what << ": " << o.err;
  const std::vector<std::string> err = lines(o.err);
  ASSERT_FALSE(err.empty()) << what;
  EXPECT_EQ(err.back().rfind(prefix, 0), 0U) << what << ": " << err.back();
  EXPECT_TRUE(isPrintableText(err.back())) << what << ": " << err.back();
}

std::string writeTemporary(const std::string& name, const std::string& content) {
  const std::string path = testing::TempDir() + "rlw_hostile_" + name;
  std::ofstream(path, std::ios::binary) << content;
  return path;
}

bool isCharacterDevice(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0 && S_ISCHR(st.st_mode);
}

// ---------------------------------------------------------------- demo

TEST(HostileDemo, AStepOutsideItsRangeIsRefusedAtOnce) {
  // 1e-17 once spun until killed, 1e-5 took 45 s, 1000 gave one sample and null statistics.
  for (const std::string step : {"1e-17", "1e-5", "0.0099", "0", "-1", "10.01", "1000", "nan"}) {
    const Outcome o = runRlw({"demo", "--step-mm", step});
    expectUsage(o, "rlw demo: invalid_argument: --step-mm", step);
  }
  EXPECT_NE(runRlw({"demo", "--step-mm", "1e-17"}).err.find("is outside [0.01, 10] mm: "), std::string::npos);
}

TEST(HostileDemo, TheEndsOfTheStepRun) {
  const Outcome fine = runRlw({"demo", "--step-mm", "0.01"});
  ASSERT_EQ(fine.code, 0) << fine.err;
  const auto f = parseJson(fine.out);
  EXPECT_EQ(field(f, "samples"), 23142.0);  // 231.415 mm every 0.01 mm, both ends
  EXPECT_GT(field(f, "onsheet"), 20000.0);
  const Outcome coarse = runRlw({"demo", "--step-mm", "10"});
  ASSERT_EQ(coarse.code, 0) << coarse.err;
  const auto c = parseJson(coarse.out);
  EXPECT_EQ(field(c, "samples"), 24.0);
  EXPECT_TRUE(c.fields().at("sy_mm").struct_value().fields().at("rms").has_number_value());
}

TEST(HostileDemo, NamesAreCheckedBeforeTheWork) {
  expectUsage(runRlw({"demo", "--seam", "zigzag"}), "rlw demo: not_found: --seam: no standard seam", "seam");
  expectUsage(runRlw({"demo", "--actual-model", ""}), "rlw demo: invalid_argument: option '--actual-model' has an empty value",
              "model");
  expectUsage(runRlw({"demo", "--seed", "-1"}), "rlw demo: invalid_argument: --seed: '-1' is not an integer", "seed");
}

// ---------------------------------------------------------------- seam points

TEST(HostileSeamPoints, ASpacingOutsideItsRangeIsRefusedAtOnce) {
  // 1e-6 once grew to 2.9 GB; 1e-17 silently collapsed the sine to a straight chord.
  for (const std::string spacing : {"1e-17", "1e-6", "0.0099", "10.5", "50", "1000", "inf"}) {
    expectUsage(runRlw({"seam", "points", "--seam", "sine", "--spacing-mm", spacing}),
                "rlw seam points: invalid_argument: --spacing-mm", spacing);
  }
  expectUsage(runRlw({"seam", "points"}), "rlw seam points: invalid_argument: option '--seam' is required", "none");
  expectUsage(runRlw({"seam", "points", "--seam", "nope"}), "rlw seam points: not_found: --seam: ", "nope");
}

TEST(HostileSeamPoints, TheEndsOfTheSpacingKeepTheSineASine) {
  const Outcome fine = runRlw({"seam", "points", "--seam", "sine", "--spacing-mm", "0.01"});
  ASSERT_EQ(fine.code, 0) << fine.err;
  std::size_t count = 0;
  for (std::size_t at = fine.out.find("position_mm"); at != std::string::npos; at = fine.out.find("position_mm", at + 1)) {
    ++count;
  }
  EXPECT_EQ(count, 20001U);  // 200 mm every 0.01 mm
  const Outcome coarse = runRlw({"seam", "points", "--seam", "sine", "--spacing-mm", "10"});
  ASSERT_EQ(coarse.code, 0) << coarse.err;
  const auto json = parseJson(coarse.out);
  const auto& points = json.fields().at("points").list_value().values();
  ASSERT_EQ(points.size(), 21);
  const auto at = [&](int i) {
    const std::vector<double> p = numbers(points[i].struct_value().fields().at("position_mm"));
    return Eigen::Vector3d(p[0], p[1], p[2]);
  };
  const Eigen::Vector3d chord = (at(20) - at(0)).normalized();
  double widest = 0.0;
  for (int i = 0; i < 21; ++i) widest = std::max(widest, ((at(i) - at(0)) - (at(i) - at(0)).dot(chord) * chord).norm());
  EXPECT_GT(widest, 9.5);  // the 10 mm amplitude survives (at 20 mm: 10 sin 72° = 9.51 mm)
}

// ---------------------------------------------------------------- kin fk, kin ik

TEST(HostileKin, JointAnglesBeyondTwoTurnsAreRefused) {
  expectUsage(runRlw({"kin", "fk", "--joints-deg", "1e20,0,0,0,0,0"}),
              "rlw kin fk: invalid_argument: --joints-deg '1e20' (value 1) is outside [-720, 720] deg: ", "1e20");
  expectUsage(runRlw({"kin", "fk", "--joints-deg", "0,0,0,0,0,720.001"}),
              "rlw kin fk: invalid_argument: --joints-deg '720.001' (value 6)", "720.001");
  EXPECT_EQ(runRlw({"kin", "fk", "--joints-deg", "-720,720,0,0,0,720"}).code, 0);
  expectUsage(runRlw({"kin", "ik", "--pose-mm-deg", "400,100,300,0,90,-90", "--reference-deg", "800,0,0,0,0,0"}),
              "rlw kin ik: invalid_argument: --reference-deg '800' (value 1)", "reference");
  // The same range on a line of standard input: that line fails (exit 1), the others print.
  const Outcome batch = runRlw({"kin", "fk"}, "1e20,0,0,0,0,0\n0,0,0,0,0,0\n");
  EXPECT_EQ(batch.code, 1);
  const std::vector<std::string> out = lines(batch.out);
  ASSERT_EQ(out.size(), 2U);
  EXPECT_NE(out[0].find("is outside [-720, 720] deg"), std::string::npos) << out[0];
  EXPECT_NE(out[1].find("\"position_mm\":[0,0,985]"), std::string::npos);
}

TEST(HostileKin, PosesBeyondTheWorkspaceByOrdersOfMagnitudeAreRefused) {
  expectUsage(runRlw({"kin", "ik", "--pose-mm-deg", "1e308,0,0,0,0,0"}),
              "rlw kin ik: invalid_argument: --pose-mm-deg '1e308' (value 1) is outside [-10000, 10000] mm: ", "1e308");
  expectUsage(runRlw({"kin", "ik", "--pose-mm-deg", "0,0,0,0,0,1e9"}),
              "rlw kin ik: invalid_argument: --pose-mm-deg '1e9' (value 6) is outside [-720, 720] deg", "1e9");
  // At the end of the range the command runs: the pose is out of reach, exit 1 (it ran and failed).
  expectFailure(runRlw({"kin", "ik", "--pose-mm-deg", "10000,0,0,0,0,720"}), "rlw kin ik: unreachable: ", "end");
}

TEST(HostileKin, StandardInputIsReadALineOfAtMost4096BytesAtATime) {
  // /dev/zero once read without limit: a line of zeros without a newline ends the batch at 4097 bytes.
  const Outcome zeros = runRlw({"kin", "fk"}, std::string(1 << 20, '\0'));
  EXPECT_EQ(zeros.code, 1);
  ASSERT_EQ(lines(zeros.out).size(), 1U);
  EXPECT_NE(zeros.out.find("a line is longer than 4096 bytes"), std::string::npos);
  EXPECT_EQ(zeros.err,
            "rlw kin fk: line 1: invalid_argument: a line is longer than 4096 bytes, the most a line may be; the "
            "batch stops here\n");
  // A comment of exactly 4096 bytes is a line; one byte more is not.
  const std::string comment = "#" + std::string(4095, 'x');
  const Outcome fits = runRlw({"kin", "fk"}, comment + "\n0,0,0,0,0,0\n");
  EXPECT_EQ(fits.code, 0) << fits.err;
  EXPECT_EQ(lines(fits.out).size(), 1U);
  const Outcome over = runRlw({"kin", "ik"}, comment + "x\n400,100,300,0,90,-90\n");
  EXPECT_EQ(over.code, 1);
  EXPECT_EQ(lines(over.out).size(), 1U);  // the batch stopped at the long line
}

// ---------------------------------------------------------------- sensor measure

TEST(HostileSensorMeasure, TheSeamIsCheckedLikeEveryOtherOption) {
  // --seam nope once exited 1 while seam points exited 2.
  const std::vector<std::string> pose = {"--sensor-pose-mm-deg", "735.355,-314.645,-398,0,0,45"};
  expectUsage(runRlw(with({"sensor", "measure", "--seam", "nope"}, pose)),
              "rlw sensor measure: not_found: --seam: no standard seam is called \"nope\"", "nope");
  expectUsage(runRlw(with({"sensor", "measure", "--seam", ""}, pose)),
              "rlw sensor measure: invalid_argument: option '--seam' has an empty value", "empty seam");
  expectUsage(runRlw(with({"sensor", "measure", "--seam-file", ""}, pose)),
              "rlw sensor measure: invalid_argument: option '--seam-file' has an empty value", "empty file");
  expectUsage(runRlw(with({"sensor", "measure", "--seam", "line", "--seam-file", "x.json"}, pose)),
              "rlw sensor measure: invalid_argument: give exactly one of --seam and --seam-file, not both", "both");
  expectUsage(runRlw(with({"sensor", "measure"}, pose)),
              "rlw sensor measure: invalid_argument: give exactly one of --seam and --seam-file", "neither");
  expectUsage(runRlw({"sensor", "measure", "--seam", "line", "--sensor-pose-mm-deg", "1e308,0,0,0,0,0"}),
              "rlw sensor measure: invalid_argument: --sensor-pose-mm-deg '1e308' (value 1) is outside", "far");
}

TEST(HostileSensorMeasure, ASeamFileIsReadUpToItsCapAndADirectorySaysSo) {
  const std::vector<std::string> pose = {"--sensor-pose-mm-deg", "0,0,0,0,0,0"};
  const Outcome dir = runRlw(with({"sensor", "measure", "--seam-file", "/"}, pose));
  EXPECT_EQ(dir.err, "rlw sensor measure: io: --seam-file '/' is a directory; give a file\n");
  EXPECT_EQ(dir.code, 1);
  // /dev/zero once grew to 941 MB in 20 s.
  const Outcome zero = runRlw(with({"sensor", "measure", "--seam-file", "/dev/zero"}, pose));
  EXPECT_EQ(zero.err,
            "rlw sensor measure: invalid_argument: seam file '/dev/zero' is larger than 16777216 bytes, the most it "
            "may be\n");
  EXPECT_EQ(zero.code, 1);
}

TEST(HostileSensorMeasure, BadSeamFilesFailWithOnePlainPrintableLine) {
  struct Case {
    std::string name;
    std::string content;
    std::string message;  // after "seam file 'PATH': "
  };
  const Case cases[] = {
      {"far.json", R"({"points":[{"position_mm":[1e308,0,0],"normal":[0,0,1]},{"position_mm":[1,0,0],"normal":[0,0,1]}]})",
       "seam point 0: position_mm[0] is 1e+308; give a number in [-10000, 10000] mm"},
      {"list.json", "[1,2]", "the file holds a list, not an object; a seam file is "},
      {"colour.json", R"({"points":[{"position_mm":[1,0,0],"normal":[0,0,1],"colour":1}]})",
       "seam point 0: unknown field \"colour\"; a point has \"position_mm\" and \"normal\""},
      {"three.json", R"({"points":[3]})", "seam point 0 is the number 3; give "},
      {"text.json", R"({"points":[{"position_mm":["a",0,0],"normal":[0,0,1]}]})",
       "seam point 0: position_mm[0] is the text \"a\"; give a number in mm"},
      {"syntax.json", "{\"points\" \n\x1b[31m 3}", "the seam file is not valid JSON (Expected : between key:value pair.)"},
      {"bytes.json", "{\"points\":[{\"position_mm\":[1,0,0],\"n\xff\x01rmal\":[0,0,1]}]}",
       "the seam file is not UTF-8 text: byte 36 is \\xff; JSON is UTF-8"},
      {"control.json", "{\"points\":[{\"position_mm\":[1,0,0],\"n\x01rmal\":[0,0,1]}]}",
       "seam point 0: unknown field \"n\\x01rmal\"; a point has"},
      {"empty.json", "", "the seam file is empty; expected "},
  };
  for (const Case& c : cases) {
    const std::string path = writeTemporary(c.name, c.content);
    const Outcome o = runRlw({"sensor", "measure", "--seam-file", path, "--sensor-pose-mm-deg", "0,0,0,0,0,0"});
    EXPECT_EQ(o.code, 1) << c.name << ": " << o.err;  // bad content and a parse error alike: the file failed
    ASSERT_EQ(lines(o.err).size(), 1U) << c.name << ": " << o.err;
    EXPECT_TRUE(isPrintableText(lines(o.err)[0])) << c.name;
    EXPECT_NE(o.err.find("seam file '" + path + "': " + c.message), std::string::npos) << c.name << ": " << o.err;
    for (const char* parser : {"Root element", "Cannot find field", "TYPE_DOUBLE", "googleapis"}) {
      EXPECT_EQ(o.err.find(parser), std::string::npos) << c.name << ": " << o.err;
    }
    std::remove(path.c_str());
  }
}

// ---------------------------------------------------------------- sim sync

TEST(HostileSimSync, ValuesOutsideTheirRangesAreRefusedAtOnce) {
  const std::pair<std::vector<std::string>, std::string> cases[] = {
      {{"--freq-hz", "1e-9"}, "--freq-hz '1e-9' is outside [0.1, 20] Hz: "},  // once 1 GB in 20 s
      {{"--freq-hz", "1e-10"}, "--freq-hz '1e-10' is outside [0.1, 20] Hz: "},  // once "-9223372036.9 s"
      {{"--freq-hz", "0.099"}, "--freq-hz '0.099' is outside"},
      {{"--freq-hz", "20.5"}, "--freq-hz '20.5' is outside"},
      {{"--amplitude-mm", "1e-6"}, "--amplitude-mm '1e-6' is outside [0.001, 7] mm: "},
      {{"--amplitude-mm", "7.01"}, "--amplitude-mm '7.01' is outside"},
      {{"--delay-ms", "1e9"}, "--delay-ms '1e9' is outside [2.1, 18] ms: "},  // once accepted, then "widen the range"
      {{"--delay-ms", "25"}, "--delay-ms '25' is outside [2.1, 18] ms: "},
      {{"--delay-ms", "2.09"}, "--delay-ms '2.09' is outside"},
      {{"--jitter-ms", "0.009"}, "--jitter-ms '0.009' is outside [0.01, 3] ms: "},
      {{"--jitter-ms", "100"}, "--jitter-ms '100' is outside"},
      {{"--loss", "1"}, "--loss '1' is outside [0, 1): "},
      {{"--seed", "18446744073709551616"}, "--seed: '18446744073709551616' is not an integer"},
      {{"--delay-ms", "2.1", "--jitter-ms", "3"}, "--delay-ms 2.1 and --jitter-ms 3 conflict: "},
  };
  for (const auto& [options, message] : cases) {
    const Outcome o = runRlw(with({"sim", "sync"}, options));
    expectUsage(o, "rlw sim sync: invalid_argument: " + message, testing::PrintToString(options));
  }
}

TEST(HostileSimSync, AnEstimateThatIsNotSureFailsInsteadOfPrintingANumber) {
  // Once: 1e-6 mm reported 19.5 ms, 0.01 mm 7.74 ms, --loss 0.97 14.2 ms, all with exit 0 (true
  // 4.9); --loss 0.999 exited 2 although the help allows [0, 1).
  const std::pair<std::vector<std::string>, std::string> cases[] = {
      {{"--amplitude-mm", "0.001"}, "the signal is below the noise"},
      {{"--amplitude-mm", "0.01"}, "the signal is below the noise"},
      {{"--amplitude-mm", "0.15"}, "ΔT is not determined: its standard error would be "},
      {{"--loss", "0.97"}, "too few results to estimate ΔT: 31 sensor values"},
      {{"--loss", "0.999"}, "the sine experiment recorded 1013 joint samples and 1 sensor results; too few"},
  };
  for (const auto& [options, message] : cases) {
    const Outcome o = runRlw(with({"sim", "sync"}, options));
    expectFailure(o, "rlw sim sync: inconclusive: analysing the sine experiment (1.5 Hz, ", testing::PrintToString(options));
    EXPECT_NE(o.err.find(message), std::string::npos) << o.err;
    EXPECT_TRUE(o.out.empty()) << o.out;
  }
}

TEST(HostileSimSync, TheEndsOfItsRangesRunAndFindTheDelay) {
  const auto sync = [](const std::vector<std::string>& options) {
    const Outcome o = runRlw(with({"sim", "sync"}, options));
    EXPECT_EQ(o.code, 0) << testing::PrintToString(options) << ": " << o.err;
    return o.code == 0 ? parseJson(o.out) : google::protobuf::Struct();
  };
  const auto slow = sync({"--freq-hz", "0.1"});  // 3 periods: 30 s of the cell's time
  EXPECT_EQ(field(slow, "results"), 6000.0);
  EXPECT_NEAR(field(slow, "estimated_delay_ms"), 4.9, 3.0 * field(slow, "delay_standard_error_ms"));
  const auto fast = sync({"--freq-hz", "20", "--amplitude-mm", "0.3"});
  EXPECT_LT(field(fast, "delay_standard_error_ms"), 0.2);
  for (const double delay : {2.1, 18.0}) {
    const auto d = sync({"--delay-ms", fmt::format("{}", delay)});
    EXPECT_EQ(field(d, "true_delay_ms"), delay);
    EXPECT_NEAR(field(d, "estimated_delay_ms"), delay, 0.1);
  }
  const auto calm = sync({"--jitter-ms", "0.01"});
  EXPECT_NEAR(field(calm, "estimated_delay_ms"), 4.9, 0.1);
  const auto wide = sync({"--amplitude-mm", "7"});
  EXPECT_NEAR(field(wide, "estimated_delay_ms"), 4.9, 0.1);
  const auto seed = sync({"--seed", "18446744073709551615"});
  EXPECT_NEAR(field(seed, "estimated_delay_ms"), 4.9, 0.1);
}

// ---------------------------------------------------------------- sim sync-sweep

TEST(HostileSyncSweep, TheFrequencyListIsCheckedAtOnce) {
  expectUsage(runRlw({"sim", "sync-sweep", "--frequencies-hz", "1,1,1,1,1,1,1,1,1,1,1,1,1,1,1,1,1"}),
              "rlw sim sync-sweep: invalid_argument: --frequencies-hz: got 17 numbers", "17");
  expectUsage(runRlw({"sim", "sync-sweep", "--frequencies-hz", "1,1e-9"}),
              "rlw sim sync-sweep: invalid_argument: --frequencies-hz '1e-9' (value 2) is outside [0.1, 20] Hz", "1e-9");
  expectUsage(runRlw({"sim", "sync-sweep", "--frequencies-hz", ""}),
              "rlw sim sync-sweep: invalid_argument: option '--frequencies-hz' has an empty value", "empty");
}

TEST(HostileSyncSweep, AFrequencyThatFailsKeepsTheOthersAndExitsOne) {
  // Once: the sweep gave up after ten lowerings and threw away the frequencies already done.
  const std::string svg = testing::TempDir() + "rlw_hostile_sweep.svg";
  std::remove(svg.c_str());
  // With 70 % of the results lost, 1.5 Hz still gives its delay, 0.1 Hz does not (its standard
  // error 0.227 ms: the interpolation over the gaps).
  const Outcome o = runRlw({"sim", "sync-sweep", "--frequencies-hz", "1.5,0.1", "--loss", "0.7", "--svg", svg});
  EXPECT_EQ(o.code, 1) << o.err;
  ASSERT_EQ(lines(o.out).size(), 1U) << o.out;
  const auto json = parseJson(o.out);
  const auto& points = json.fields().at("points").list_value().values();
  ASSERT_EQ(points.size(), 2);
  const auto& done = points[0].struct_value();
  EXPECT_NEAR(field(done, "estimated_delay_ms"), 4.9, 3.0 * field(done, "delay_standard_error_ms"));
  const auto& failed = points[1].struct_value().fields();
  ASSERT_TRUE(failed.contains("error"));
  EXPECT_EQ(failed.at("error").struct_value().fields().at("kind").string_value(), "inconclusive");
  EXPECT_FALSE(failed.contains("estimated_delay_ms"));
  EXPECT_NE(readFile(svg).find("<svg"), std::string::npos);  // the frequency done is plotted
  EXPECT_EQ(lines(o.err).back(),
            "rlw sim sync-sweep: inconclusive: 1 of the 2 frequencies failed (their points carry the error); the "
            "others are printed and plotted");
  std::remove(svg.c_str());
}

TEST(HostileSyncSweep, LowersTheAmplitudeUntilTheArmCanFollow) {
  const Outcome o = runRlw({"sim", "sync-sweep", "--frequencies-hz", "20"});
  ASSERT_EQ(o.code, 0) << o.err;
  const auto json = parseJson(o.out);
  const auto& point = json.fields().at("points").list_value().values(0).struct_value();
  EXPECT_LT(field(point, "amplitude_mm"), 0.5);  // 2 mm lowered by 20 % steps (eight of them and more)
  EXPECT_GT(field(point, "amplitude_mm"), 0.1);
  EXPECT_LT(field(point, "delay_standard_error_ms"), 0.2);
}

// ---------------------------------------------------------------- sim motion

TEST(HostileSimMotion, OutputsAreCheckedBeforeTheRunAndWrittenWhole) {
  const std::string dir = testing::TempDir() + "rlw_hostile_motion_" + std::to_string(::getpid());
  ::mkdir(dir.c_str(), 0755);
  const std::string csv = dir + "/line.csv";
  expectUsage(runRlw({"sim", "motion", "--scenario", "line", "--csv", csv, "--svg", dir + "/./line.csv"}),
              "rlw sim motion: invalid_argument: --csv and --svg name the same file", "same");
  expectUsage(runRlw({"sim", "motion", "--scenario", "line", "--csv", ""}),
              "rlw sim motion: invalid_argument: option '--csv' has an empty value", "empty");
  expectUsage(runRlw({"sim", "motion", "--scenario", ""}),
              "rlw sim motion: invalid_argument: option '--scenario' has an empty value", "empty scenario");
  const Outcome onto_dir = runRlw({"sim", "motion", "--scenario", "line", "--csv", dir});
  EXPECT_EQ(onto_dir.err, "rlw sim motion: io: --csv '" + dir + "' is a directory; give a file\n");
  const Outcome nowhere = runRlw({"sim", "motion", "--scenario", "line", "--svg", dir + "/no/plot.svg"});
  expectFailure(nowhere, "rlw sim motion: io: --svg '" + dir + "/no/plot.svg': cannot write it: its directory", "dir");
  EXPECT_TRUE(nowhere.out.empty());
  // Written: the file and nothing else beside it (no temporary file left).
  const Outcome ok = runRlw({"sim", "motion", "--scenario", "line", "--csv", csv});
  ASSERT_EQ(ok.code, 0) << ok.err;
  EXPECT_EQ(readFile(csv).rfind("t_s,q1_deg", 0), 0U);
  std::vector<std::string> names;
  if (DIR* d = ::opendir(dir.c_str())) {
    while (const dirent* e = ::readdir(d)) {
      if (std::string(e->d_name) != "." && std::string(e->d_name) != "..") names.emplace_back(e->d_name);
    }
    ::closedir(d);
  }
  EXPECT_EQ(names, std::vector<std::string>{"line.csv"});
  std::remove(csv.c_str());
  ::rmdir(dir.c_str());
}

// ---------------------------------------------------------------- sim teach, sim track, sim weld

TEST(HostileSimTeachTrack, NamesAndSeedsAreCheckedBeforeTheWork) {
  // Every name is checked by the option layer, against the names the SDK parses: exit 2, nothing run.
  const std::pair<std::vector<std::string>, std::string> cases[] = {
      {{"teach", "--algorithm", "polyfit"}, "teach: invalid_argument: option '--seam' is required"},
      {{"teach", "--seam", "line", "--algorithm", "polyfit"},
       "teach: not_found: --seam: unknown seam 'line' for teaching; allowed: corner, sine, curved"},
      {{"teach", "--seam", "sine", "--algorithm", "spline"},
       "teach: not_found: --algorithm: unknown teaching algorithm 'spline'; algorithms are: tractrix, polyfit"},
      {{"teach", "--seam", "sine", "--algorithm", "polyfit", "--robot-errors", "nominal"},
       "teach: not_found: --robot-errors: unknown robot errors 'nominal'; allowed: none, encoder-offsets, "
       "arm-lengths, link-angles"},
      {{"teach", "--seam", "sine", "--algorithm", "polyfit", "--tool-error", ""},
       "teach: invalid_argument: option '--tool-error' has an empty value"},
      {{"teach", "--seam", "sine", "--algorithm", "polyfit", "--seed", "-1"},
       "teach: invalid_argument: --seed: '-1' is not an integer in [0, 18446744073709551615]"},
      {{"teach", "--seam", "sine", "--algorithm", "polyfit", "--seed", "18446744073709551616"},
       "teach: invalid_argument: --seed: '18446744073709551616' is not an integer"},
      {{"teach", "--seam", "sine", "--algorithm", "polyfit", "--csv", "x.csv"}, "teach: invalid_argument: unknown option '--csv'"},
      {{"track", "--seam", "line"}, "track: invalid_argument: option '--mode' is required"},
      {{"track", "--seam", "sine", "--mode", "realtime-track"},
       "track: not_found: --seam: unknown seam 'sine' for tracking; allowed: line, corner, curved-sine"},
      {{"track", "--seam", "line", "--mode", "offline"},
       "track: not_found: --mode: unknown tracking mode 'offline'; modes are: realtime-teach, realtime-track"},
      {{"track", "--seam", "line", "--mode", "realtime-track", "--compensate", "yes"},
       "track: invalid_argument: unexpected argument 'yes'"},
      {{"track", "--seam", "line", "--mode", "realtime-track", "--seed", "1.5"},
       "track: invalid_argument: --seed: '1.5' is not an integer"},
      {{"track", "--seam", "line", "--mode", "realtime-track", "--seam", "corner"},
       "track: invalid_argument: option '--seam' given twice"},
      {{"weld", "--seam", "sine"},
       "weld: not_found: --seam: unknown seam 'sine' for tracking; allowed: line, corner, curved-sine"},
      {{"weld", "--tools", "measured"}, "weld: not_found: --tools: unknown tools 'measured'; allowed: calibrated, nominal"},
      {{"weld", "--robot-errors", ""}, "weld: invalid_argument: option '--robot-errors' has an empty value"},
      {{"weld", "--mode", "offline"},
       "weld: not_found: --mode: unknown tracking mode 'offline'; modes are: realtime-teach, realtime-track"},
      {{"weld", "--seed", "x"}, "weld: invalid_argument: --seed: 'x' is not an integer"},
      {{"weld", "--csv", "w.csv"}, "weld: invalid_argument: unknown option '--csv'"},
  };
  for (const auto& [options, message] : cases) {
    expectUsage(runRlw(with({"sim"}, options)), "rlw sim " + message, testing::PrintToString(options));
  }
}

TEST(HostileSimTrack, OutputsAreCheckedBeforeTheRunAndWrittenWhole) {
  const std::string dir = testing::TempDir() + "rlw_hostile_track_" + std::to_string(::getpid());
  ::mkdir(dir.c_str(), 0755);
  const std::vector<std::string> line = {"sim", "track", "--seam", "line", "--mode", "realtime-track"};
  const std::string csv = dir + "/weld.csv";
  const std::string svg = dir + "/weld.svg";
  expectUsage(runRlw(with(line, {"--csv", csv, "--svg", dir + "/./weld.csv"})),
              "rlw sim track: invalid_argument: --csv and --svg name the same file", "same");
  expectUsage(runRlw(with(line, {"--svg", ""})), "rlw sim track: invalid_argument: option '--svg' has an empty value",
              "empty");
  // A directory, or a directory that does not exist: exit 1 before the run (no progress, no JSON).
  const Outcome onto_dir = runRlw(with(line, {"--csv", dir}));
  EXPECT_EQ(onto_dir.code, 1);
  EXPECT_EQ(onto_dir.err, "rlw sim track: io: --csv '" + dir + "' is a directory; give a file\n");
  const Outcome nowhere = runRlw(with(line, {"--svg", dir + "/no/plot.svg"}));
  EXPECT_EQ(nowhere.err, "rlw sim track: io: --svg '" + dir + "/no/plot.svg': cannot write it: its directory '" + dir +
                             "/no' does not exist\n");
  EXPECT_TRUE(nowhere.out.empty());
  // An old file is replaced whole: the new record, and nothing else beside it (no temporary file).
  { std::ofstream(csv) << "old\n"; }
  const Outcome ok = runRlw(with(line, {"--csv", csv, "--svg", svg}));
  ASSERT_EQ(ok.code, 0) << ok.err;
  const std::string record = readFile(csv);
  EXPECT_EQ(record.rfind("t_s,seam_at_mm,", 0), 0U);
  EXPECT_EQ(record.back(), '\n');
  EXPECT_GT(lines(record).size(), 500U);
  EXPECT_NE(readFile(svg).find("</svg>"), std::string::npos);
  std::vector<std::string> names;
  if (DIR* d = ::opendir(dir.c_str())) {
    while (const dirent* e = ::readdir(d)) {
      if (std::string(e->d_name) != "." && std::string(e->d_name) != "..") names.emplace_back(e->d_name);
    }
    ::closedir(d);
  }
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"weld.csv", "weld.svg"}));
  std::remove(csv.c_str());
  std::remove(svg.c_str());
  ::rmdir(dir.c_str());
}

TEST(HostileSimTeachTrack, EveryCombinationOfTheirNamesEndsWithinItsBound) {
  // No option sets an amount of work: the seams, modes and models bound it. Every case of the
  // figures of docs/tracking.md ends in a run of the cell (or a typed failure, exit 1), never a hang.
  for (const std::string seam : {"line", "corner", "curved-sine"}) {
    for (const std::string mode : {"realtime-teach", "realtime-track"}) {
      const Outcome o = runRlw({"sim", "track", "--seam", seam, "--mode", mode, "--robot-errors", "link-angles",
                                "--compensate"});
      ASSERT_EQ(o.code, 0) << seam << " " << mode << ": " << o.err;
      const auto json = parseJson(o.out);
      EXPECT_GT(json.fields().at("lateral_error_mm").struct_value().fields().at("max").number_value(), 0.0);
      EXPECT_LT(field(json, "duration_s"), 30.0);
    }
  }
  for (const std::string seam : {"corner", "sine", "curved"}) {
    for (const std::string tool : {"sensor-position", "sensor-orientation"}) {
      const Outcome o = runRlw({"sim", "teach", "--seam", seam, "--algorithm", "polyfit", "--tool-error", tool});
      ASSERT_EQ(o.code, 0) << seam << " " << tool << ": " << o.err;
      EXPECT_LT(field(parseJson(o.out), "duration_s"), 120.0);
    }
  }
}

// ---------------------------------------------------------------- conformance

TEST(HostileConformance, ConflictsAndEmptyNamesAreUsageErrors) {
  // --sensor '' once ran as the default; --sensor emulator --profile Robot.Motion dropped the sensor.
  const std::pair<std::vector<std::string>, std::string> cases[] = {
      {{"--robot", "emulator", "--sensor", "", "--profile", "Robot.Motion"}, "option '--sensor' has an empty value"},
      {{"--robot", "emulator", "--sensor", "emulator", "--profile", "Robot.Motion"},
       "--sensor emulator is given but no profile of --profile Robot.Motion uses a sensor"},
      {{"--robot", "emulator", "--junit", "/tmp/rlw_c.xml", "--json", "/tmp/rlw_c.xml"},
       "--junit and --json name the same file"},
      {{"--list", "--robot", "emulator"}, "--list takes no other option; drop --robot"},
      {{"--robot", "emulator,,x"}, "--robot: name 2 of 'emulator,,x' is empty"},
      {{"--robot", "emulator,emulator"}, "--robot: 'emulator' is named twice"},
      {{"--robot", "emulator", "--profile", " "}, "option '--profile' has an empty value"},
  };
  for (const auto& [options, message] : cases) {
    expectUsage(runRlw(with({"conformance"}, options)), "rlw conformance: invalid_argument: " + message,
                testing::PrintToString(options));
  }
}

TEST(HostileConformance, ACertificateThatCannotBeWrittenIsAFailureNamingTheFile) {
  // Once: --json and --junit on /dev/full exited 0 and the certificate was lost without a word.
  for (const char* option : {"--json", "--junit"}) {
    // A served robot where nothing listens: every check fails at once and the certificate is still
    // written (the write is the point; the emulator's suites run once a build, in Conformance.*).
    const Outcome o = runRlw({"conformance", "--robot", "tcp://127.0.0.1:1", "--profile", "Robot.Motion", option, "/dev/full"});
    expectFailure(o, std::string("rlw conformance: io: ") + option + " '/dev/full': cannot write it: No space left on device",
                  option);
    EXPECT_TRUE(isCharacterDevice("/dev/full"));  // written in place: never renamed over
  }
}

// ---------------------------------------------------------------- the real binary

TEST(HostileProcess, AFullStandardOutputIsAFailureForEveryCommand) {
  // Once kin fk, sim sync, sim motion, sim sync-sweep and conformance exited 0 with their output lost.
  const std::vector<std::vector<std::string>> runs = {
      {"kin", "fk", "--joints-deg", "0,0,0,0,0,0"},
      {"kin", "ik", "--pose-mm-deg", "400,100,300,0,90,-90"},
      {"seam", "points", "--seam", "sine"},
      {"sensor", "measure", "--seam", "line", "--sensor-pose-mm-deg", "735.355,-314.645,-398,0,0,45"},
      {"demo", "--step-mm", "10"},
      {"sim", "motion", "--scenario", "line"},
      {"sim", "sync"},
      {"sim", "sync-sweep", "--frequencies-hz", "1.5"},
      {"sim", "calibrate", "--procedure", "sensor-tool"},
      {"sim", "teach", "--seam", "sine", "--algorithm", "polyfit"},
      {"sim", "track", "--seam", "line", "--mode", "realtime-track"},
      {"conformance", "--robot", "tcp://127.0.0.1:1", "--profile", "Robot.Motion"},  // fails fast, still prints
      {"--version"},
  };
  for (const std::vector<std::string>& args : runs) {
    const ProcessOutcome o = runTool(args, "/dev/null", "/dev/full");
    EXPECT_FALSE(o.timed_out) << args[0];
    EXPECT_EQ(o.code, 1) << testing::PrintToString(args) << ": " << o.err;
    const std::vector<std::string> err = lines(o.err);
    ASSERT_FALSE(err.empty()) << args[0];
    EXPECT_NE(err.back().find(": io: cannot write standard output"), std::string::npos) << err.back();
  }
  EXPECT_TRUE(isCharacterDevice("/dev/full"));
}

TEST(HostileProcess, FilesOnAFullDeviceAreFailuresNamingTheFile) {
  const std::vector<std::pair<std::vector<std::string>, std::string>> runs = {
      {{"sim", "motion", "--scenario", "line", "--csv", "/dev/full"}, "--csv '/dev/full'"},
      {{"sim", "motion", "--scenario", "corner", "--svg", "/dev/full"}, "--svg '/dev/full'"},
      {{"sim", "sync-sweep", "--frequencies-hz", "1.5", "--svg", "/dev/full"}, "--svg '/dev/full'"},
      {{"sim", "calibrate", "--procedure", "sensor-tool", "--dump-poses", "/dev/full"}, "--dump-poses '/dev/full'"},
      {{"sim", "track", "--seam", "line", "--mode", "realtime-track", "--csv", "/dev/full"}, "--csv '/dev/full'"},
      {{"sim", "track", "--seam", "corner", "--mode", "realtime-teach", "--svg", "/dev/full"}, "--svg '/dev/full'"},
  };
  for (const auto& [args, file] : runs) {
    const ProcessOutcome o = runTool(args);
    EXPECT_FALSE(o.timed_out);
    EXPECT_EQ(o.code, 1) << o.err;
    EXPECT_NE(o.err.find(file + ": cannot write it: No space left on device"), std::string::npos) << o.err;
  }
  EXPECT_TRUE(isCharacterDevice("/dev/full"));
}

TEST(HostileProcess, DevZeroEndsAtOnceInLittleMemory) {
  constexpr long kMaxKb = 300 * 1024;  // "a few hundred MB", under the sanitizers too
  const std::vector<std::vector<std::string>> readers = {
      {"kin", "fk"}, {"kin", "ik"}, {"sensor", "measure", "--seam", "line"}};
  for (const std::vector<std::string>& args : readers) {
    const ProcessOutcome o = runTool(args, "/dev/zero", "", 60);
    EXPECT_FALSE(o.timed_out) << args[0];
    EXPECT_EQ(o.code, 1) << o.err;
    EXPECT_NE(o.err.find("a line is longer than 4096 bytes"), std::string::npos) << o.err;
    EXPECT_LT(o.max_rss_kb, kMaxKb) << args[0];
  }
  const ProcessOutcome seam = runTool({"sensor", "measure", "--seam-file", "/dev/zero", "--sensor-pose-mm-deg",
                                       "0,0,0,0,0,0"},
                                      "/dev/null", "", 60);
  EXPECT_FALSE(seam.timed_out);
  EXPECT_EQ(seam.code, 1) << seam.err;
  EXPECT_LT(seam.max_rss_kb, kMaxKb);
}

TEST(HostileProcess, TheMostWorkTheOptionsAcceptStaysWithinAFewHundredMegabytes) {
  constexpr long kMaxKb = 300 * 1024;
  const std::vector<std::vector<std::string>> heaviest = {
      {"seam", "points", "--seam", "curved-sine", "--spacing-mm", "0.01"},
      {"demo", "--step-mm", "0.01", "--trace"},
      {"sim", "sync", "--freq-hz", "0.1"},
      {"sim", "calibrate", "--procedure", "combined", "--robot-errors", "encoder-offsets"},
      {"sim", "teach", "--seam", "corner", "--algorithm", "tractrix", "--robot-errors", "link-angles"},
      {"sim", "track", "--seam", "corner", "--mode", "realtime-teach", "--robot-errors", "link-angles", "--compensate",
       "--csv", "/dev/null", "--svg", "/dev/null"},
  };
  for (const std::vector<std::string>& args : heaviest) {
    const ProcessOutcome o = runTool(args, "/dev/null", "/dev/null", 120);
    EXPECT_FALSE(o.timed_out) << testing::PrintToString(args);
    EXPECT_EQ(o.code, 0) << testing::PrintToString(args) << ": " << o.err;
    EXPECT_LT(o.max_rss_kb, kMaxKb) << testing::PrintToString(args) << ": " << o.max_rss_kb << " kB";
  }
}

}  // namespace
}  // namespace rlw::cli::test

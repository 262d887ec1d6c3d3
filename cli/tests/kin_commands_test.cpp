// kin_commands_test.cpp — `rlw kin fk` and `rlw kin ik`: output format, batch mode, errors and
// exit codes.
#include <cmath>

#include <fmt/format.h>

#include "run_rlw.hpp"

namespace rlw::cli::test {
namespace {

TEST(KinFk, PrintsTheFlangePoseAtZero) {
  const Outcome o = runRlw({"kin", "fk", "--robot", "rx90", "--joints-deg", "0,0,0,0,0,0"});
  ASSERT_EQ(o.code, 0) << o.err;
  EXPECT_EQ(o.out,
            "{\"robot\":\"rx90\",\"position_mm\":[0,0,985],\"rxryrz_deg\":[0,0,0],"
            "\"matrix\":[[1,0,0,0],[0,1,0,0],[0,0,1,985],[0,0,0,1]]}\n");
  EXPECT_TRUE(o.err.empty());
}

TEST(KinFk, Rx130AndAKnownPose) {
  // q2 = 90°: the arm stretched horizontally along +x, flange at D3 + RL4 + D6.
  const Outcome o = runRlw({"kin", "fk", "--robot", "rx130", "--joints-deg", "0,90,0,0,0,0"});
  ASSERT_EQ(o.code, 0) << o.err;
  const auto json = parseJson(o.out);
  const std::vector<double> p = numbers(json.fields().at("position_mm"));
  ASSERT_EQ(p.size(), 3U);
  EXPECT_NEAR(p[0], 1360.0, 1e-9);
  EXPECT_NEAR(p[2], 0.0, 1e-9);
  EXPECT_EQ(json.fields().at("robot").string_value(), "rx130");
}

TEST(KinIk, SolutionsReproduceTheForwardPose) {
  const Outcome fk = runRlw({"kin", "fk", "--joints-deg", "10,20,30,40,50,60"});
  ASSERT_EQ(fk.code, 0);
  const auto pose = parseJson(fk.out);
  const std::vector<double> p = numbers(pose.fields().at("position_mm"));
  const std::vector<double> e = numbers(pose.fields().at("rxryrz_deg"));
  const std::string arg = fmt::format("{},{},{},{},{},{}", p[0], p[1], p[2], e[0], e[1], e[2]);
  const Outcome ik = runRlw({"kin", "ik", "--pose-mm-deg", arg, "--all"});
  ASSERT_EQ(ik.code, 0) << ik.err;
  const auto json = parseJson(ik.out);
  const auto& solutions = json.fields().at("solutions").list_value().values();
  ASSERT_EQ(solutions.size(), 8);
  bool found = false;
  for (const auto& s : solutions) {
    const std::vector<double> q = numbers(s.struct_value().fields().at("joints_deg"));
    const std::vector<double> expected = {10, 20, 30, 40, 50, 60};
    double worst = 0;
    for (std::size_t j = 0; j < 6; ++j) worst = std::max(worst, std::abs(q[j] - expected[j]));
    found = found || worst < 1e-6;
    // Every solution goes back to the same pose.
    const Outcome back = runRlw({"kin", "fk", "--joints-deg",
                                 fmt::format("{},{},{},{},{},{}", q[0], q[1], q[2], q[3], q[4], q[5])});
    const std::vector<double> bp = numbers(parseJson(back.out).fields().at("position_mm"));
    for (std::size_t k = 0; k < 3; ++k) EXPECT_NEAR(bp[k], p[k], 1e-6);
  }
  EXPECT_TRUE(found);
  EXPECT_EQ(solutions[0].struct_value().fields().at("config").string_value(), "lefty-above-positive");
}

TEST(KinIk, WithoutAllOnlyTheSolutionsWithinLimits) {
  const Outcome o = runRlw({"kin", "ik", "--pose-mm-deg", "400,100,300,0,90,-90"});
  ASSERT_EQ(o.code, 0) << o.err;
  const auto json = parseJson(o.out);
  const auto& solutions = json.fields().at("solutions").list_value().values();
  ASSERT_GT(solutions.size(), 0);
  ASSERT_LT(solutions.size(), 8);
  for (const auto& s : solutions) EXPECT_TRUE(s.struct_value().fields().at("within_limits").bool_value());
}

TEST(KinIk, UnreachablePoseExitsWithOneAndOneLine) {
  const Outcome o = runRlw({"kin", "ik", "--pose-mm-deg", "1200,0,0,0,0,0"});
  EXPECT_EQ(o.code, 1);
  EXPECT_TRUE(o.out.empty());
  EXPECT_EQ(o.err, "rlw kin ik: unreachable: wrist centre 1203.0 mm from the shoulder, rx90 reaches 0.0 to 900.0 mm\n");
}

TEST(Kin, BatchModeReadsOneVectorPerLine) {
  const Outcome o = runRlw({"kin", "fk"}, "0,0,0,0,0,0\n# a comment\n\n1,2,3\n0,90,0,0,0,0\n");
  EXPECT_EQ(o.code, 1);  // one line failed
  const std::vector<std::string> out = lines(o.out);
  ASSERT_EQ(out.size(), 3U);
  EXPECT_NE(out[0].find("\"position_mm\":[0,0,985]"), std::string::npos);
  const auto error = parseJson(out[1]);
  EXPECT_EQ(error.fields().at("error").struct_value().fields().at("kind").string_value(), "invalid_argument");
  EXPECT_NE(out[2].find("\"robot\":\"rx90\""), std::string::npos);
  EXPECT_EQ(o.err,
            "rlw kin fk: line 4: invalid_argument: --joints-deg: got 3 numbers in '1,2,3'; give exactly 6, "
            "comma-separated\n");
}

TEST(Kin, IkBatchOfManyPoses) {
  std::string input;
  for (int i = 0; i < 200; ++i) input += fmt::format("{},{},{},0,90,-90\n", 400 + i, 100, 300);
  const Outcome o = runRlw({"kin", "ik"}, input);
  EXPECT_EQ(o.code, 0) << o.err;
  EXPECT_EQ(lines(o.out).size(), 200U);
}

TEST(Kin, BadCommandLinesExitWithTwo) {
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"kin", "fk", "--robot", "rx60", "--joints-deg", "0,0,0,0,0,0"},
        std::vector<std::string>{"kin", "fk", "--joints"},
        std::vector<std::string>{"kin", "fk", "--speed", "3"},
        std::vector<std::string>{"kin", "ik", "--pose-mm-deg", "1,2,x,4,5,6"},
        std::vector<std::string>{"kinematics"}}) {
    const Outcome o = runRlw(args);
    EXPECT_EQ(o.code, 2) << args[0];
    EXPECT_TRUE(o.out.empty());
    EXPECT_EQ(std::count(o.err.begin(), o.err.end(), '\n'), 1) << o.err;
  }
  const Outcome o = runRlw({"kin", "fk", "--robot", "rx60", "--joints-deg", "0,0,0,0,0,0"});
  EXPECT_NE(o.err.find("allowed: rx90, rx130"), std::string::npos);
}

TEST(Help, TopLevelAndPerCommand) {
  const Outcome top = runRlw({"--help"});
  EXPECT_EQ(top.code, 0);
  for (const char* word : {"kin fk", "kin ik", "seam points", "sensor measure", "demo"}) {
    EXPECT_NE(top.out.find(word), std::string::npos) << word;
    std::vector<std::string> args;
    std::string w = word;
    const auto space = w.find(' ');
    if (space == std::string::npos) {
      args = {w, "--help"};
    } else {
      args = {w.substr(0, space), w.substr(space + 1), "--help"};
    }
    const Outcome o = runRlw(args);
    EXPECT_EQ(o.code, 0) << word;
    EXPECT_EQ(o.out.rfind("usage: rlw", 0), 0U) << word;
  }
  EXPECT_EQ(runRlw({}).code, 2);
}

}  // namespace
}  // namespace rlw::cli::test

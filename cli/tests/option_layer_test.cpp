// option_layer_test.cpp — the rules every `rlw` command shares (arguments.hpp, command.hpp): typed
// options checked before any work (ranges at both ends, empty values, conflicts, the same file
// twice), the help generated from them, one-line printable errors, the exit-code rule, a failed
// standard output, --version and the command groups; and that every command's options follow
// them and docs/cli.md lists every range.
#include <array>
#include <cstdint>
#include <fstream>
#include <sstream>
#include <streambuf>

#include "rlw/core/printable_text.hpp"
#include "run_rlw.hpp"

namespace rlw::cli::test {
namespace {

constexpr OptionSpec kTestOptions[] = {
    OptionSpec::number("step-mm", "a step")
        .within(Range::closed(0.01, 10.0), "mm", "the sensor's resolution and the shape")
        .byDefault("1"),
    OptionSpec::number("loss", "a fraction").within(Range::fromBelow(0.0, 1.0), "", "a fraction"),
    OptionSpec::number("freq-hz", "a frequency").within(Range::aboveUpTo(0.0, 20.0), "Hz", "physics"),
    OptionSpec::numbers("list-hz", "frequencies", 1, 3).within(Range::closed(0.1, 20.0), "Hz", "physics"),
    OptionSpec::pose("pose-mm-deg", "a pose"),
    OptionSpec::joints("joints-deg", "joints"),
    OptionSpec::seed("a seed"),
    OptionSpec::text("name", "a name"),
    OptionSpec::names("robots", "robot names", 3),
    OptionSpec::inputFile("in", "a file to read"),
    OptionSpec::outputFile("csv", "a file to write"),
    OptionSpec::outputFile("svg", "another file to write"),
    OptionSpec::flag("list", "list only").withNothingElse(),
    OptionSpec::flag("a", "a flag"),
    OptionSpec::flag("b", "b flag"),
};
constexpr OptionRule kTestRules[] = {{OptionRule::Kind::kAtMostOne, "a", "b"}};

Result<Arguments> parse(const std::vector<std::string>& words) {
  std::vector<std::string_view> views(words.begin(), words.end());
  return Arguments::parse(views, kTestOptions, kTestRules);
}

std::string refusal(const std::vector<std::string>& words) {
  const Result<Arguments> a = parse(words);
  EXPECT_FALSE(a.ok()) << testing::PrintToString(words);
  return a.ok() ? std::string() : std::string(a.error().message());
}

TEST(OptionLayer, ANumberIsCheckedAgainstItsRangeAtBothEnds) {
  EXPECT_EQ(parse({"--step-mm", "0.01"})->number("step-mm"), 0.01);
  EXPECT_EQ(parse({"--step-mm", "10"})->number("step-mm"), 10.0);
  EXPECT_EQ(refusal({"--step-mm", "1e-17"}),
            "--step-mm '1e-17' is outside [0.01, 10] mm: the sensor's resolution and the shape");
  EXPECT_EQ(refusal({"--step-mm", "10.000001"}),
            "--step-mm '10.000001' is outside [0.01, 10] mm: the sensor's resolution and the shape");
  EXPECT_TRUE(parse({"--loss", "0"}).ok());
  EXPECT_EQ(refusal({"--loss", "1"}), "--loss '1' is outside [0, 1): a fraction");
  EXPECT_EQ(refusal({"--freq-hz", "0"}), "--freq-hz '0' is outside (0, 20] Hz: physics");
  EXPECT_TRUE(parse({"--freq-hz", "20"}).ok());
  for (const std::string bad : {"nan", "inf", "-inf", "1e400", "1,5", "0x10", "+1", "1 2", "fast"}) {
    EXPECT_NE(refusal({"--step-mm", bad}).find("is not a finite number"), std::string::npos) << bad;
  }
}

TEST(OptionLayer, ListsPosesAndJointsCheckEveryValue) {
  EXPECT_EQ(parse({"--list-hz", "0.1,20"})->numbers("list-hz"), (std::vector<double>{0.1, 20.0}));
  EXPECT_EQ(refusal({"--list-hz", "1,2,3,4"}), "--list-hz: got 4 numbers in '1,2,3,4'; give 1 to 3, comma-separated");
  EXPECT_EQ(refusal({"--list-hz", "1,0.05"}), "--list-hz '0.05' (value 2) is outside [0.1, 20] Hz: physics");
  EXPECT_NE(refusal({"--list-hz", "1,,2"}).find("'' is not a finite number"), std::string::npos);
  EXPECT_TRUE(parse({"--pose-mm-deg", "10000,-10000,0,720,-720,0"}).ok());
  EXPECT_EQ(refusal({"--pose-mm-deg", "1e308,0,0,0,0,0"}).rfind("--pose-mm-deg '1e308' (value 1) is outside [-10000, "
                                                                "10000] mm: ",
                                                                0),
            0U);
  EXPECT_EQ(refusal({"--pose-mm-deg", "0,0,0,0,720.5,0"}).rfind("--pose-mm-deg '720.5' (value 5) is outside [-720, "
                                                                "720] deg: two turns",
                                                                0),
            0U);
  EXPECT_TRUE(parse({"--joints-deg", "-720,720,0,0,0,0"}).ok());
  EXPECT_NE(refusal({"--joints-deg", "1e20,0,0,0,0,0"}).find("is outside [-720, 720] deg"), std::string::npos);
  EXPECT_NE(refusal({"--joints-deg", "0,0,0"}).find("got 3 numbers"), std::string::npos);
}

TEST(OptionLayer, IntegersCoverTheWholeSixtyFourBitsAndNoMore) {
  EXPECT_EQ(parse({"--seed", "0"})->integer("seed"), 0U);
  EXPECT_EQ(parse({"--seed", "18446744073709551615"})->integer("seed"), UINT64_MAX);
  EXPECT_EQ(parse({})->integer("seed"), 1U);  // its default
  for (const std::string bad : {"18446744073709551616", "-1", "1.5", "x", "1e3"}) {
    EXPECT_EQ(refusal({"--seed", bad}), "--seed: '" + bad + "' is not an integer in [0, 18446744073709551615]");
  }
}

TEST(OptionLayer, EmptyMissingRepeatedAndUnknownAreRefused) {
  EXPECT_EQ(refusal({"--name", ""}), "option '--name' has an empty value; give a name");
  EXPECT_EQ(refusal({"--csv", "  "}), "option '--csv' has an empty value; give a file to write");
  EXPECT_EQ(refusal({"--name"}), "option '--name' needs a value: a name");
  EXPECT_EQ(refusal({"--name", "--a"}), "option '--name' needs a value: a name");
  EXPECT_EQ(refusal({"--a", "--a"}), "option '--a' given twice");
  EXPECT_EQ(refusal({"--step-mm=1"}), "write '--step-mm=1' as '--step-mm 1' (a space, not '=')");
  EXPECT_NE(refusal({"--colour", "red"}).rfind("unknown option '--colour'; options are --step-mm, --loss", 0),
            std::string::npos);
  EXPECT_EQ(refusal({"stray"}).rfind("unexpected argument 'stray'; options are ", 0), 0U);
  EXPECT_EQ(refusal({"--robots", "a,,b"}), "--robots: name 2 of 'a,,b' is empty; give robot names");
  EXPECT_EQ(refusal({"--robots", "a,a"}), "--robots: 'a' is named twice");
  EXPECT_EQ(refusal({"--robots", "a,b,c,d"}), "--robots: 4 names; give at most 3");
}

TEST(OptionLayer, ConflictsAndTheSameFileTwiceAreRefused) {
  EXPECT_EQ(refusal({"--a", "--b"}), "--a and --b conflict; give one");
  EXPECT_EQ(refusal({"--list", "--a"}), "--list takes no other option; drop --a");
  EXPECT_TRUE(parse({"--list"}).ok());
  EXPECT_EQ(refusal({"--csv", "/tmp/rlw_x.out", "--svg", "/tmp/./rlw_x.out"}),
            "--csv and --svg name the same file '/tmp/rlw_x.out'; give each its own");
  EXPECT_EQ(refusal({"--in", "/tmp/rlw_y", "--csv", "/tmp/rlw_y"}),
            "--in and --csv name the same file '/tmp/rlw_y'; give each its own");
  EXPECT_TRUE(parse({"--csv", "/dev/null", "--svg", "/dev/null"}).ok());  // a special file may be
}

TEST(OptionLayer, DefaultsAreFilledInButNotGiven) {
  const Result<Arguments> a = parse({});
  ASSERT_TRUE(a.ok());
  EXPECT_FALSE(a->has("step-mm"));
  EXPECT_EQ(a->number("step-mm"), 1.0);
  EXPECT_EQ(a->value("step-mm"), "1");
  EXPECT_FALSE(a->optionalNumber("loss").has_value());
  EXPECT_TRUE(std::isnan(a->number("loss")));
}

TEST(OptionLayer, FilesAreCheckedBeforeTheWork) {
  const Result<Arguments> dir = parse({"--csv", "/tmp"});
  ASSERT_TRUE(dir.ok());
  EXPECT_EQ(dir->checkFiles().error().message(), "--csv '/tmp' is a directory; give a file");
  const Result<Arguments> missing = parse({"--in", "/nonexistent.json"});
  EXPECT_EQ(missing->checkFiles().error().message(),
            "--in '/nonexistent.json': cannot open it: No such file or directory");
  EXPECT_EQ(missing->checkFiles().error().kind(), ErrorKind::kIo);
}

TEST(OptionLayer, TheHelpShowsEveryRangeUnitDefaultAndWhy) {
  const std::string help = usage("rlw test [options]", "A test.", kTestOptions);
  // The help at column 29, the range, default and why under it.
  const std::string expected = "  --step-mm X" + std::string(29 - 13, ' ') + "a step\n" + std::string(29, ' ') +
                               "[0.01, 10] mm, default 1: the sensor's resolution and the shape\n";
  EXPECT_NE(help.find(expected), std::string::npos) << help;
  EXPECT_NE(help.find("x,y,z in [-10000, 10000] mm, rx,ry,rz (X-Y-Z Euler) in [-720, 720] deg"), std::string::npos);
  EXPECT_NE(help.find("an integer in [0, 18446744073709551615], default 1"), std::string::npos);
  EXPECT_NE(help.find("takes no other option"), std::string::npos);
  EXPECT_NE(help.find("-h, --help"), std::string::npos);
}

// Every command follows the layer: typed options, ranges with unit and reason, valid defaults.
TEST(EveryCommand, DeclaresTypedOptionsWithRangesAndValidDefaults) {
  for (const Command* c : commands()) {
    for (const OptionSpec& o : c->options) {
      EXPECT_NE(o.type, OptionType::kUntyped) << c->words << " --" << o.name << " is untyped";
      EXPECT_FALSE(o.help.empty()) << c->words << " --" << o.name;
      if (o.type == OptionType::kNumber || o.type == OptionType::kNumbers) {
        EXPECT_LT(o.range.max, 1e300) << c->words << " --" << o.name << " has no range";
        EXPECT_GT(o.range.min, -1e300) << c->words << " --" << o.name << " has no range";
        EXPECT_FALSE(o.why.empty()) << c->words << " --" << o.name << " does not say why its range";
      }
      if (!o.fallback.empty()) {
        // The default goes through the same parser and range as a given value.
        const Result<std::vector<double>> v = parseValue(o, o.fallback);
        EXPECT_TRUE(v.ok()) << c->words << " --" << o.name << " default " << o.fallback << ": "
                            << (v.ok() ? "" : v.error().describe());
        if (o.check != nullptr) {
          EXPECT_TRUE(o.check(o.fallback).ok()) << c->words << " --" << o.name;
        }
      }
    }
  }
}

TEST(EveryCommand, AnswersDashHAndDashDashHelpWithItsUsage) {
  for (const Command* c : commands()) {
    for (const char* h : {"-h", "--help"}) {
      std::vector<std::string> args;
      std::istringstream words{std::string(c->words)};
      for (std::string w; words >> w;) args.push_back(w);
      args.emplace_back(h);
      const Outcome o = runRlw(args);
      EXPECT_EQ(o.code, 0) << c->words << " " << h << ": " << o.err;
      EXPECT_EQ(o.out.rfind("usage: rlw " + std::string(c->words), 0), 0U) << c->words << ": " << o.out;
      EXPECT_TRUE(o.err.empty());
    }
  }
}

TEST(EveryCommand, HasItsRangesInTheTableOfDocsCli) {
  std::ifstream in(std::string(RLW_SOURCE_DIR) + "/docs/cli.md");
  std::stringstream s;
  s << in.rdbuf();
  const std::string doc = s.str();
  ASSERT_FALSE(doc.empty());
  for (const Command* c : commands()) {
    for (const OptionSpec& o : c->options) {
      const std::string range = o.describeRange();
      if (o.type != OptionType::kNumber && o.type != OptionType::kNumbers) continue;
      const std::string row = "| `" + std::string(c->words) + "` | `--" + std::string(o.name) + "` | " + range + " |";
      EXPECT_NE(doc.find(row), std::string::npos) << "docs/cli.md lacks the row\n" << row;
    }
  }
}

TEST(Tool, VersionIsJson) {
  const Outcome o = runRlw({"--version"});
  ASSERT_EQ(o.code, 0) << o.err;
  const auto json = parseJson(o.out);
  EXPECT_FALSE(json.fields().at("rlw").string_value().empty());
  EXPECT_FALSE(json.fields().at("git_revision").string_value().empty());
  EXPECT_EQ(runRlw({"--version", "x"}).code, 2);
}

TEST(Tool, AGroupListsItsSubcommands) {
  const Outcome kin = runRlw({"kin"});
  EXPECT_EQ(kin.code, 2);
  EXPECT_EQ(kin.err, "rlw kin: invalid_argument: give a subcommand: fk, ik (`rlw kin --help` describes them)\n");
  const Outcome help = runRlw({"kin", "-h"});
  EXPECT_EQ(help.code, 0);
  EXPECT_NE(help.out.find("  fk           flange pose"), std::string::npos) << help.out;
  EXPECT_NE(help.out.find("  ik           joint solutions"), std::string::npos);
  EXPECT_EQ(runRlw({"sim"}).err,
            "rlw sim: invalid_argument: give a subcommand: motion, sync, sync-sweep, calibrate, teach, track, weld (`rlw sim "
            "--help` describes them)\n");
  EXPECT_EQ(runRlw({"kin", "fx"}).err, "rlw kin: invalid_argument: unknown subcommand 'fx'; kin has fk, ik\n");
  const Outcome none = runRlw({});
  EXPECT_EQ(none.code, 2);
  EXPECT_EQ(std::count(none.err.begin(), none.err.end(), '\n'), 1) << none.err;
}

TEST(Tool, ErrorsAreOnePrintableLineWhateverTheyQuote) {
  const Outcome o = runRlw({"kin", "fk", "--robot", "\x1b[2J\nrx\xff"});
  EXPECT_EQ(o.code, 2);
  EXPECT_EQ(std::count(o.err.begin(), o.err.end(), '\n'), 1) << o.err;
  EXPECT_TRUE(isPrintableText(o.err.substr(0, o.err.size() - 1))) << o.err;
  EXPECT_NE(o.err.find("\\x1b[2J\\nrx\\xff"), std::string::npos) << o.err;
  const Outcome unknown = runRlw({"\x07zap"});
  EXPECT_EQ(unknown.err.rfind("rlw: unknown command '\\x07zap'", 0), 0U) << unknown.err;
}

TEST(Tool, ABatchLineOfBadBytesGivesValidJson) {
  const Outcome o = runRlw({"kin", "fk"}, "\xff\xfe\n\x01,2\n");
  EXPECT_EQ(o.code, 1);
  const std::vector<std::string> out = lines(o.out);
  ASSERT_EQ(out.size(), 2U);
  for (const std::string& line : out) {
    EXPECT_TRUE(isPrintableText(line)) << line;
    const auto json = parseJson(line);  // valid JSON (protobuf refuses invalid UTF-8)
    EXPECT_EQ(json.fields().at("error").struct_value().fields().at("kind").string_value(), "invalid_argument");
  }
  EXPECT_NE(out[0].find("\\\\xff\\\\xfe"), std::string::npos) << out[0];
  EXPECT_EQ(lines(o.err).size(), 2U);
}

// A standard output that fails on the first write, like a full disk.
class FullBuffer : public std::streambuf {
 protected:
  int_type overflow(int_type) override { return traits_type::eof(); }
  std::streamsize xsputn(const char*, std::streamsize) override { return 0; }
};

Outcome runWithFullOutput(const std::vector<std::string>& args, const std::string& input = "") {
  FullBuffer full;
  return runRlw(args, input, &full);
}

TEST(Tool, AFailedStandardOutputExitsOneAndSaysSo) {
  const std::vector<std::vector<std::string>> commands_run = {
      {"kin", "fk", "--joints-deg", "0,0,0,0,0,0"},
      {"kin", "ik", "--pose-mm-deg", "400,100,300,0,90,-90"},
      {"seam", "points", "--seam", "corner"},
      {"demo", "--step-mm", "10"},
      {"conformance", "--list"},
      {"--version"},
      {"kin", "fk", "--help"},
  };
  for (const std::vector<std::string>& args : commands_run) {
    const Outcome o = runWithFullOutput(args);
    EXPECT_EQ(o.code, 1) << args[0] << ": " << o.err;
    EXPECT_NE(o.err.find(": io: cannot write standard output"), std::string::npos) << o.err;
    EXPECT_EQ(lines(o.err).size(), 1U) << o.err;
  }
  // A batch stops at the first failed line: it does not read the rest.
  std::string many;
  for (int i = 0; i < 1000; ++i) many += "0,0,0,0,0,0\n";
  const Outcome batch = runWithFullOutput({"kin", "fk"}, many);
  EXPECT_EQ(batch.code, 1);
  EXPECT_EQ(lines(batch.err).size(), 1U) << batch.err;
}

}  // namespace
}  // namespace rlw::cli::test

// run.cpp — the `rlw` tool: finds the command, parses and checks its options, runs it, checks its
// standard output. All output is JSON on standard output; errors are one line on standard error
// (command.hpp).
#include <cerrno>
#include <cstring>
#include <ostream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "command.hpp"
#include "json_writer.hpp"
#include "rlw/conformance/build_info.hpp"
#include "rlw/core/printable_text.hpp"
#include "rlw/io/text_io.hpp"

namespace rlw::cli {

std::span<const Command* const> commands() {
  static const Command* const kAll[] = {&kKinFkCommand, &kKinIkCommand, &kSeamPointsCommand,
                                        &kSensorMeasureCommand, &kDemoCommand,
                                        &kConformanceCommand, &kConformanceVerifyCommand, &kSimMotionCommand,
                                        &kSimSyncCommand, &kSimSyncSweepCommand, &kSimCalibrateCommand,
                                        &kSimTeachCommand, &kSimTrackCommand, &kSimWeldCommand, &kServeCommand,
                                        &kSoakCommand};
  return kAll;
}

int reportError(Io& io, std::string_view words, const Error& error) {
  io.err << "rlw" << (words.empty() ? "" : " ") << words << ": " << printableText(error.describe()) << '\n';
  return kExitFailed;
}

int reportUsageError(Io& io, std::string_view words, const Error& error) {
  reportError(io, words, error);
  return kExitUsage;
}

bool printLine(Io& io, std::string_view line) {
  io.out << line << '\n';
  return io.out.good();
}

Status writeOutputFile(const Arguments& args, std::string_view option, std::string_view content) {
  const auto path = args.value(option);
  if (!path) return Error::format(ErrorKind::kInternal, "--{} was not given", option);
  return writeTextFile(*path, content, fmt::format("--{}", option));
}

namespace {

std::vector<std::string_view> wordsOf(std::string_view words) {
  std::vector<std::string_view> out;
  for (std::size_t start = 0; start < words.size();) {
    const std::size_t space = words.find(' ', start);
    const std::size_t end = space == std::string_view::npos ? words.size() : space;
    out.push_back(words.substr(start, end - start));
    start = end + 1;
  }
  return out;
}

std::string overview() {
  std::string out =
      "usage: rlw <command> [options]\n\n"
      "RLW — sensor-guided robotic laser welding SDK (after de Graaf, 2007).\n"
      "Output is JSON on standard output; errors are one line on standard error.\n"
      "Exit codes: 0 success, 1 the command ran and failed, 2 the command line is wrong.\n\ncommands:\n";
  for (const Command* c : commands()) out += fmt::format("  {:<16} {}\n", c->words, c->summary);
  out += "\n`rlw <command> --help` (or -h) describes a command and its options; `rlw --version` prints the\n"
         "versions as JSON.\n";
  return out;
}

std::string knownCommands() {
  std::string known;
  for (const Command* c : commands()) known += (known.empty() ? "" : ", ") + std::string(c->words);
  return known;
}

// The commands of a group ("kin": "kin fk", "kin ik"), by their second word.
std::vector<const Command*> group(std::string_view first) {
  std::vector<const Command*> out;
  for (const Command* c : commands()) {
    const std::vector<std::string_view> w = wordsOf(c->words);
    if (w.size() >= 2 && w[0] == first) out.push_back(c);
  }
  return out;
}

std::string subcommandList(const std::vector<const Command*>& members) {
  std::string out;
  for (const Command* c : members) out += (out.empty() ? "" : ", ") + std::string(wordsOf(c->words)[1]);
  return out;
}

int runGroup(std::string_view first, const std::vector<const Command*>& members,
             std::span<const std::string_view> rest, Io& io) {
  if (!rest.empty() && (rest[0] == "--help" || rest[0] == "-h")) {
    std::string out = fmt::format("usage: rlw {} <subcommand> [options]\n\nsubcommands:\n", first);
    for (const Command* c : members) out += fmt::format("  {:<12} {}\n", wordsOf(c->words)[1], c->summary);
    out += fmt::format("\n`rlw {} <subcommand> --help` describes one.\n", first);
    io.out << out;
    return kExitOk;
  }
  const Error error = rest.empty()
                          ? Error::format(ErrorKind::kInvalidArgument, "give a subcommand: {} (`rlw {} --help` describes them)",
                                          subcommandList(members), first)
                          : Error::format(ErrorKind::kInvalidArgument, "unknown subcommand '{}'; {} has {}",
                                          printableText(rest[0]), first, subcommandList(members));
  return reportUsageError(io, first, error);
}

std::string versionJson() {
  JsonWriter w;
  w.beginObject();
  w.key("rlw").value(conformance::sdkVersion());
  w.key("sdk_version").value(conformance::sdkVersion());
  w.key("conformance_suite_version").value(conformance::kSuiteVersion);
  w.key("git_revision").value(conformance::gitRevision());
  w.endObject();
  return w.str();
}

// Flushes standard output and says so when it failed: nothing the command printed is lost
// without a word.
int checkedOutput(Io& io, std::string_view words, int code) {
  errno = 0;
  io.out.flush();
  if (io.out.good()) return code;
  const int error_number = errno;
  reportError(io, words,
              error_number != 0
                  ? Error::format(ErrorKind::kIo, "cannot write standard output: {}", std::strerror(error_number))
                  : Error(ErrorKind::kIo, "cannot write standard output"));
  return code == kExitOk ? kExitFailed : code;
}

}  // namespace

int run(int argc, const char* const* argv, Io& io) {
  std::vector<std::string_view> args(argv + 1, argv + argc);
  if (args.empty()) {
    return reportUsageError(
        io, "", Error::format(ErrorKind::kInvalidArgument, "give a command: {} (`rlw --help` describes them)",
                              knownCommands()));
  }
  if (args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    io.out << overview();
    return checkedOutput(io, "--help", kExitOk);
  }
  if (args[0] == "--version") {
    if (args.size() > 1) {
      return reportUsageError(io, "--version", Error(ErrorKind::kInvalidArgument, "--version takes no other argument"));
    }
    printLine(io, versionJson());
    return checkedOutput(io, "--version", kExitOk);
  }
  // The longest command whose words match the leading arguments.
  const Command* found = nullptr;
  std::size_t used = 0;
  for (const Command* command : commands()) {
    const std::vector<std::string_view> words = wordsOf(command->words);
    if (words.size() <= args.size() && std::equal(words.begin(), words.end(), args.begin()) && words.size() > used) {
      found = command;
      used = words.size();
    }
  }
  if (found == nullptr) {
    if (const std::vector<const Command*> members = group(args[0]); !members.empty()) {
      const int code = runGroup(args[0], members, std::span<const std::string_view>(args).subspan(1), io);
      return checkedOutput(io, args[0], code);
    }
    io.err << fmt::format("rlw: unknown command '{}'; commands are: {}\n", printableText(args[0]), knownCommands());
    return kExitUsage;
  }
  const std::span<const std::string_view> rest(args.data() + used, args.size() - used);
  const Result<Arguments> parsed = Arguments::parse(rest, found->options, found->rules);
  if (!parsed.ok()) return reportUsageError(io, found->words, parsed.error());
  if (parsed->has("help")) {
    io.out << usage(found->synopsis, found->description, found->options);
    return checkedOutput(io, found->words, kExitOk);
  }
  if (const Status files = parsed->checkFiles(); !files) return reportError(io, found->words, files.error());
  return checkedOutput(io, found->words, found->run(*parsed, io));
}

}  // namespace rlw::cli

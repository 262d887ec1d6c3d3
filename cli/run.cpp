// run.cpp — the `rlw` tool: finds the subcommand, parses its options, runs it.
// All output is JSON on standard output; errors are one line on standard error (command.hpp).
#include <ostream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "command.hpp"

namespace rlw::cli {

std::span<const Command* const> commands() {
  static const Command* const kAll[] = {&kKinFkCommand, &kKinIkCommand, &kSeamPointsCommand,
                                        &kSensorMeasureCommand, &kDemoCommand,
                                        &kConformanceCommand, &kSimMotionCommand,
                                        &kSimSyncCommand, &kSimSyncSweepCommand,
                                        &kSimTeachCommand, &kSimTrackCommand};
  return kAll;
}

int reportError(Io& io, std::string_view words, const Error& error, bool usage_error) {
  io.err << "rlw " << words << ": " << error.describe() << '\n';
  if (usage_error) return kExitUsage;
  return error.kind() == ErrorKind::kInvalidArgument ? kExitUsage : kExitFailed;
}

namespace {

std::string overview() {
  std::string out =
      "usage: rlw <command> [options]\n\n"
      "RLW — sensor-guided robotic laser welding SDK (after de Graaf, 2007).\n"
      "Output is JSON on standard output; errors are one line on standard error.\n"
      "Exit codes: 0 success, 1 the command failed, 2 the command line is wrong.\n\ncommands:\n";
  for (const Command* c : commands()) out += fmt::format("  {:<16} {}\n", c->words, c->summary);
  out += "\n`rlw <command> --help` describes a command and its options.\n";
  return out;
}

}  // namespace

int run(int argc, const char* const* argv, Io& io) {
  std::vector<std::string_view> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    (args.empty() ? io.err : io.out) << overview();
    return args.empty() ? kExitUsage : kExitOk;
  }
  // The longest command whose words match the leading arguments.
  const Command* found = nullptr;
  std::size_t used = 0;
  for (const Command* command : commands()) {
    const Command& c = *command;
    std::vector<std::string_view> words;
    for (std::size_t start = 0; start < c.words.size();) {
      const std::size_t space = c.words.find(' ', start);
      const std::size_t end = space == std::string_view::npos ? c.words.size() : space;
      words.push_back(c.words.substr(start, end - start));
      start = end + 1;
    }
    if (words.size() <= args.size() && std::equal(words.begin(), words.end(), args.begin()) &&
        words.size() > used) {
      found = &c;
      used = words.size();
    }
  }
  if (found == nullptr) {
    std::string known;
    for (const Command* c : commands()) known += (known.empty() ? "" : ", ") + std::string(c->words);
    io.err << fmt::format("rlw: unknown command '{}'; commands are: {}\n", args[0], known);
    return kExitUsage;
  }
  const std::span<const std::string_view> rest(args.data() + used, args.size() - used);
  const Result<Arguments> parsed = Arguments::parse(rest, found->options);
  if (!parsed.ok()) return reportError(io, found->words, parsed.error(), true);
  if (parsed->has("help")) {
    io.out << usage(found->synopsis, found->description, found->options);
    return kExitOk;
  }
  return found->run(*parsed, io);
}

}  // namespace rlw::cli

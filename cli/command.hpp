// command.hpp — the shape of an `rlw` subcommand and the helpers they share: the input/output
// streams, one-line errors, and the exit codes.
//
// Exit codes: 0 success; 1 the command ran but failed (an unreachable pose, a file that cannot be
// read, ...); 2 the command line itself is wrong.
#pragma once

#include <iosfwd>
#include <span>
#include <string_view>

#include "arguments.hpp"
#include "rlw/core/error.hpp"

namespace rlw::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitFailed = 1;
inline constexpr int kExitUsage = 2;

struct Io {
  std::istream& in;
  std::ostream& out;
  std::ostream& err;
};

struct Command {
  std::string_view words;        ///< "kin fk"
  std::string_view summary;      ///< one line for `rlw --help`
  std::string_view synopsis;     ///< the usage line
  std::string_view description;  ///< a paragraph for `rlw <command> --help`
  std::span<const OptionSpec> options;
  int (*run)(const Arguments& args, Io& io);
};

/// Writes "rlw <words>: <kind>: <message>" as one line to io.err and returns the exit code that
/// fits the error (kExitUsage for kInvalidArgument, kNotFound and kParse of the command line,
/// kExitFailed otherwise).
int reportError(Io& io, std::string_view words, const Error& error, bool usage_error = false);

/// Runs the `rlw` tool on argv (argv[0] is the program name) and returns its exit code.
int run(int argc, const char* const* argv, Io& io);

/// All subcommands, in the order `rlw --help` lists them.
std::span<const Command* const> commands();

// The subcommands, one per file.
extern const Command kKinFkCommand;
extern const Command kKinIkCommand;
extern const Command kSeamPointsCommand;
extern const Command kSensorMeasureCommand;
extern const Command kDemoCommand;
extern const Command kConformanceCommand;
extern const Command kSimMotionCommand;
extern const Command kSimSyncCommand;
extern const Command kSimSyncSweepCommand;
extern const Command kSimTeachCommand;
extern const Command kSimTrackCommand;

}  // namespace rlw::cli

// command.hpp — the shape of an `rlw` command and the rules every command shares: the input and
// output streams, one-line errors, checked output, and the exit codes (docs/cli.md, "Writing a
// command").
//
// Exit codes: 0 success; 1 the command ran and failed (an unreachable pose, a file that cannot be
// read or is not valid, a write that failed, an estimate not sure enough); 2 the command line is
// wrong (an unknown option, a value outside its range, options that conflict, an empty value, the
// same file for two outputs). Arguments::parse finds every exit-2 error before the command runs;
// once it runs, every error is exit 1 unless the command itself finds the command line wrong
// (reportUsageError).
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
  std::span<const OptionRule> rules = {};  ///< how its options relate (exactly one of, ...)
};

/// Writes "rlw <words>: <kind>: <message>" as one line to io.err — control characters and invalid
/// UTF-8 of the message escaped (rlw/core/printable_text.hpp) — and returns kExitFailed: the
/// command ran and failed.
int reportError(Io& io, std::string_view words, const Error& error);

/// The same line, for a command line the command itself finds wrong (a value that conflicts with
/// another's, found only when they are combined); returns kExitUsage.
int reportUsageError(Io& io, std::string_view words, const Error& error);

/// Prints one line of output (JSON) and a newline on io.out. false when io.out has failed (a full
/// disk, a closed pipe): the command should stop; run() reports the failure and exits 1.
bool printLine(Io& io, std::string_view line);

/// Writes `content` to the file the output option `option` (a kOutputFile) names, whole or not at
/// all (rlw::writeTextFile: a temporary file beside it, renamed when complete). kIo naming the
/// option, the file and the reason.
Status writeOutputFile(const Arguments& args, std::string_view option, std::string_view content);

/// Runs the `rlw` tool on argv (argv[0] is the program name) and returns its exit code. After the
/// command, standard output is flushed and checked: a failed write exits 1, naming it.
int run(int argc, const char* const* argv, Io& io);

/// All commands, in the order `rlw --help` lists them.
std::span<const Command* const> commands();

// The commands, one per file.
extern const Command kKinFkCommand;
extern const Command kKinIkCommand;
extern const Command kSeamPointsCommand;
extern const Command kSensorMeasureCommand;
extern const Command kDemoCommand;
extern const Command kConformanceCommand;
extern const Command kConformanceVerifyCommand;
extern const Command kSimMotionCommand;
extern const Command kSimSyncCommand;
extern const Command kSimSyncSweepCommand;
extern const Command kSimTeachCommand;
extern const Command kSimTrackCommand;
extern const Command kSimWeldCommand;
extern const Command kServeCommand;
extern const Command kSoakCommand;
extern const Command kSimCalibrateCommand;

}  // namespace rlw::cli

// batch.hpp — the batch mode of the `rlw` commands: when the value option is left out, one input
// per line is read from standard input and one JSON object per line is printed, so that thousands
// of cases run in one process. A line is at most kMaxInputLineBytes long (a longer one ends the
// batch: /dev/zero cannot fill the memory). A line that fails prints
// {"error":{"kind":...,"message":...}} in its place (keeping lines aligned), a one-line error on
// standard error with its line number, and the exit code becomes 1. A failed write to standard
// output ends the batch.
#pragma once

#include <functional>
#include <string>
#include <string_view>

#include "command.hpp"
#include "rlw/core/result.hpp"

namespace rlw::cli {

/// The JSON of one error, as printed in batch mode (the message made printable).
std::string errorJson(const Error& error);

/// Runs `one` on every non-empty line of io.in that does not start with '#'.
int runBatch(Io& io, std::string_view words, const std::function<Result<std::string>(std::string_view line)>& one);

/// Prints the JSON of a single value given on the command line, or reports its error.
int runSingle(Io& io, std::string_view words, const Result<std::string>& json);

}  // namespace rlw::cli

// rlw/io/text_io.hpp — text in and out at the SDK's edges, bounded and checked: a file is read only
// up to a stated size and a line only up to a stated length (so /dev/zero or a runaway pipe cannot
// exhaust the memory), and a file is written so that a reader finds the old content or the new,
// never a part: to a temporary file beside the target, every write, the flush and the close
// checked, then renamed over it. Every `rlw` command, the conformance certificate and (later) the
// servers read and write through these (docs/cli.md, "Writing a command").
#pragma once

#include <cstddef>
#include <iosfwd>
#include <string>
#include <string_view>

#include "rlw/core/result.hpp"

namespace rlw {

/// The whole file at `path`, at most `max_bytes` of it. `what` names the file in messages ("seam
/// file"). kIo when it cannot be opened or read (the reason from the system: "No such file or
/// directory"), or is a directory; kInvalidArgument when it holds more than max_bytes. Reads
/// special files (a pipe, /dev/stdin, /dev/zero) the same way, never beyond max_bytes + 1.
Result<std::string> readTextFile(const std::string& path, std::size_t max_bytes, std::string_view what);

/// The next line of `in` into `line`, without its '\n' (a '\r' before it stays). true: a line;
/// false: the end of the input, nothing read. kInvalidArgument when the line is longer than
/// max_bytes (at most max_bytes + 1 bytes are read; the stream is then in a failed state and the
/// caller should stop), kIo when the stream reports an error.
Result<bool> readBoundedLine(std::istream& in, std::string& line, std::size_t max_bytes);

/// Writes `content` to `path`, replacing it whole or not at all: a temporary file beside it (the
/// same directory, created afresh, the permissions of the file it replaces or of a new one), every
/// write checked, flushed to the disk (fsync) and closed, then renamed over `path` (a symbolic link
/// is followed: its target is replaced). A special file — a terminal, a pipe, /dev/null, /dev/full
/// — is written in place, every write and the close checked. kIo naming `what` and `path` and the
/// system's reason ("No space left on device") when anything fails, and the temporary file is
/// removed; kIo when `path` is a directory.
Status writeTextFile(const std::string& path, std::string_view content, std::string_view what);

/// Whether `path` can be written, checked before any work is done: not a directory, and in a
/// directory that exists and may be written. kIo naming `what` and the reason otherwise.
Status checkWritable(const std::string& path, std::string_view what);

/// Whether `path` can be read: it exists, is not a directory, and may be read. kIo naming `what`
/// and the reason otherwise.
Status checkReadable(const std::string& path, std::string_view what);

/// Whether `path` exists and is neither a regular file nor a directory: a terminal, a pipe, a
/// device such as /dev/null or /dev/full.
bool isSpecialFile(const std::string& path);

/// Whether two paths name the same file: the same file system object when both exist, else the
/// same absolute path after removing "." and ".." lexically.
bool sameFile(const std::string& a, const std::string& b);

}  // namespace rlw

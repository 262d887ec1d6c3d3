// rlw/core/error.hpp — the one error type of the SDK: a kind and a message a person can act on.
//
// Errors are values (GUIDE, "Conventions"). The message is stored inline in a fixed buffer, so
// creating, copying and returning an Error never touches the heap: errors may be produced inside
// the 4 ms cycle. Messages longer than the buffer are truncated, never lost silently: they end
// in "...".
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <string_view>

#include <fmt/format.h>

namespace rlw {

/// What went wrong, as a category a program can branch on.
enum class ErrorKind {
  kInvalidArgument,  ///< an argument is malformed or out of its documented range
  kUnreachable,      ///< a pose lies outside the robot's workspace
  kJointLimit,       ///< joint positions, velocities or accelerations beyond the robot's limits
  kSingular,         ///< the requested operation is undefined at a kinematic singularity
  kRefused,          ///< the device is in a state that does not allow the command (e.g. power off)
  kUnsupported,      ///< the adapter does not offer this (optional) capability
  kTimeout,          ///< no answer in time
  kDisconnected,     ///< the connection to a device is gone
  kNotFound,         ///< a named item (seam, robot, profile, file) does not exist
  kIo,               ///< reading or writing a file or stream failed
  kParse,            ///< input text could not be parsed
  kInconclusive,     ///< the data do not determine the result with the confidence required (a
                     ///< signal below the noise, too few values): no number is better than a wrong one
  kInternal,         ///< a broken invariant inside RLW: please report it
};

/// Stable lower-case name of an error kind ("invalid_argument", "unreachable", ...).
std::string_view toString(ErrorKind kind) noexcept;

/// An error: a kind and a human-readable message. Never allocates.
class Error {
 public:
  static constexpr std::size_t kCapacity = 247;  ///< longest message kept, in bytes

  Error(ErrorKind kind, std::string_view message) noexcept;

  /// Builds the message with fmt, without allocating: `Error::format(kind, "{} mm", x)`. The
  /// format string is checked at compile time and the output is truncated into the fixed buffer,
  /// so nothing here can throw.
  template <typename... Args>
  // NOLINTNEXTLINE(bugprone-exception-escape)
  static Error format(ErrorKind kind, fmt::format_string<Args...> fmt_string, Args&&... args) noexcept {
    Error error(kind, std::string_view{});
    const auto result =
        fmt::format_to_n(error.text_.data(), kCapacity, fmt_string, std::forward<Args>(args)...);
    error.finish(result.size);
    return error;
  }

  ErrorKind kind() const noexcept { return kind_; }
  std::string_view message() const noexcept { return {text_.data(), size_}; }
  /// "kind: message", for logs and the command line. Allocates (not for the 4 ms cycle).
  std::string describe() const;

 private:
  void finish(std::size_t wanted) noexcept;

  ErrorKind kind_;
  unsigned char size_ = 0;
  std::array<char, kCapacity + 1> text_{};
};

}  // namespace rlw

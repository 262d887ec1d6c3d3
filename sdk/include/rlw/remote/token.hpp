// rlw/remote/token.hpp — the shared secret a server that listens beyond loopback requires of its
// clients (docs/protocol.md, "Security"): read from a token file, compared in constant time.
#pragma once

#include <string>
#include <string_view>

#include "rlw/core/result.hpp"

namespace rlw::remote {

/// At least this many bytes: a guessable token protects nothing.
inline constexpr std::size_t kMinTokenBytes = 16;

/// The token in a file: its content without a final line break. kIo when it cannot be read;
/// kInvalidArgument when shorter than kMinTokenBytes or when it holds a line break inside.
Result<std::string> readTokenFile(const std::string& path);

/// Whether `given` equals `expected`, in a time that depends on expected.size() only.
bool tokensEqual(std::string_view given, std::string_view expected) noexcept;

}  // namespace rlw::remote

// rlw/core/printable_text.hpp — text made safe to print as part of one line: what a message quotes
// from a file, a command line or a client (a file's bytes, an option's value) may hold newlines,
// terminal escapes or bytes that are not UTF-8. Every error the SDK's edges print (the `rlw` tool's
// standard error and JSON, later the servers' replies) goes through printableText first, so that an
// error is one line of valid UTF-8 whatever it quotes.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace rlw {

/// `text` with every byte that is not printable UTF-8 made visible: newline, carriage return and
/// tab as the two characters \n, \r, \t; the other control characters (U+0000–U+001F, U+007F and
/// the C1 controls U+0080–U+009F) and every byte that is not part of a valid UTF-8 sequence
/// (overlong forms, surrogates, beyond U+10FFFF, a truncated sequence) as \xNN, one per byte.
/// Valid printable UTF-8 ("ΔT", "±", "µm") is kept as it is.
std::string printableText(std::string_view text);

/// The offset of the first byte that is not part of a valid UTF-8 sequence (control characters
/// are valid UTF-8), or std::string_view::npos when `text` is valid UTF-8 throughout.
std::size_t firstInvalidUtf8(std::string_view text) noexcept;

/// Whether printableText(text) would return `text` unchanged.
bool isPrintableText(std::string_view text) noexcept;

}  // namespace rlw

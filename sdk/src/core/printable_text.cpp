// printable_text.cpp — escaping control characters and invalid UTF-8 (rlw/core/printable_text.hpp).
#include "rlw/core/printable_text.hpp"

#include <cstdint>

#include <fmt/format.h>

namespace rlw {
namespace {

constexpr bool isContinuation(unsigned char c) noexcept { return (c & 0xC0U) == 0x80U; }

// The length of the valid UTF-8 sequence at text[i] (control characters included), or 0 when
// the byte there does not start one.
std::size_t utf8Sequence(std::string_view text, std::size_t i) noexcept {
  const auto at = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char c = at(i);
  if (c < 0x80U) return 1;
  std::size_t length = 0;
  unsigned char low = 0x80U;  // the range of the second byte (RFC 3629, table 3-7 of Unicode)
  unsigned char high = 0xBFU;
  if (c >= 0xC2U && c <= 0xDFU) {
    length = 2;
  } else if (c == 0xE0U) {
    length = 3;
    low = 0xA0U;
  } else if ((c >= 0xE1U && c <= 0xECU) || c == 0xEEU || c == 0xEFU) {
    length = 3;
  } else if (c == 0xEDU) {
    length = 3;
    high = 0x9FU;  // no surrogates
  } else if (c == 0xF0U) {
    length = 4;
    low = 0x90U;
  } else if (c >= 0xF1U && c <= 0xF3U) {
    length = 4;
  } else if (c == 0xF4U) {
    length = 4;
    high = 0x8FU;  // up to U+10FFFF
  } else {
    return 0;
  }
  if (i + length > text.size()) return 0;
  if (at(i + 1) < low || at(i + 1) > high) return 0;
  for (std::size_t k = 2; k < length; ++k) {
    if (!isContinuation(at(i + k))) return 0;
  }
  return length;
}

// The length of the valid, printable UTF-8 sequence at text[i], or 0 when the byte there must be
// escaped (a control character, or not the start of a valid sequence).
std::size_t printableSequence(std::string_view text, std::size_t i) noexcept {
  const auto c = static_cast<unsigned char>(text[i]);
  if (c < 0x20U || c == 0x7FU) return 0;
  const std::size_t n = utf8Sequence(text, i);
  // The C1 controls U+0080–U+009F are C2 80 – C2 9F.
  if (n == 2 && c == 0xC2U && static_cast<unsigned char>(text[i + 1]) <= 0x9FU) return 0;
  return n;
}

}  // namespace

std::size_t firstInvalidUtf8(std::string_view text) noexcept {
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t n = utf8Sequence(text, i);
    if (n == 0) return i;
    i += n;
  }
  return std::string_view::npos;
}

bool isPrintableText(std::string_view text) noexcept {
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t n = printableSequence(text, i);
    if (n == 0) return false;
    i += n;
  }
  return true;
}

std::string printableText(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t n = printableSequence(text, i);
    if (n > 0) {
      out.append(text.substr(i, n));
      i += n;
      continue;
    }
    const auto c = static_cast<unsigned char>(text[i]);
    switch (c) {
      case '\n': out += "\\n"; break;
      case '\r': out += "\\r"; break;
      case '\t': out += "\\t"; break;
      default: fmt::format_to(std::back_inserter(out), "\\x{:02x}", static_cast<unsigned>(c));
    }
    ++i;
  }
  return out;
}

}  // namespace rlw

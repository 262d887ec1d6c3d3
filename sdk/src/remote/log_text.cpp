// log_text.cpp — escaping client text for the log (log_text.hpp).
#include "log_text.hpp"

#include <fmt/format.h>

namespace rlw::remote::detail {

std::string escapedForLog(std::string_view text) {
  constexpr std::size_t kMaxChars = 64;
  std::string out;
  for (std::size_t i = 0; i < text.size() && i < kMaxChars; ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c == '\'' || c == '\\') {
      out += '\\';
      out += static_cast<char>(c);
    } else if (c < 0x20 || c == 0x7f) {
      out += fmt::format("\\x{:02x}", c);
    } else {
      out += static_cast<char>(c);
    }
  }
  if (text.size() > kMaxChars) out += "...";
  return out;
}

}  // namespace rlw::remote::detail

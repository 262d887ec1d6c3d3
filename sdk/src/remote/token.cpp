// token.cpp — the token file and the constant-time comparison (rlw/remote/token.hpp).
#include "rlw/remote/token.hpp"

#include "rlw/core/input_limits.hpp"
#include "rlw/io/text_io.hpp"

namespace rlw::remote {

Result<std::string> readTokenFile(const std::string& path) {
  // A token is one line: the file is read no further than the longest line an input may have.
  Result<std::string> read = readTextFile(path, kMaxInputLineBytes, "token file");
  if (!read.ok()) return read.error();
  std::string token = std::move(*read);
  while (!token.empty() && (token.back() == '\n' || token.back() == '\r')) token.pop_back();
  if (token.find_first_of("\r\n") != std::string::npos) {
    return Error::format(ErrorKind::kInvalidArgument, "the token file '{}' holds more than one line", path);
  }
  if (token.size() < kMinTokenBytes) {
    return Error::format(ErrorKind::kInvalidArgument, "the token in '{}' has {} bytes: at least {} are needed", path,
                         token.size(), kMinTokenBytes);
  }
  return token;
}

bool tokensEqual(std::string_view given, std::string_view expected) noexcept {
  // Every byte of the expected token is compared, whatever the given one holds, and the result is
  // folded without a branch: the time depends on expected.size() only.
  unsigned difference = given.size() == expected.size() ? 0U : 1U;
  for (std::size_t i = 0; i < expected.size(); ++i) {
    const unsigned char g = i < given.size() ? static_cast<unsigned char>(given[i]) : 0U;
    difference |= static_cast<unsigned>(g ^ static_cast<unsigned char>(expected[i]));
  }
  volatile unsigned folded = difference;  // keeps the loop from being cut short by the optimiser
  return folded == 0U;
}

}  // namespace rlw::remote

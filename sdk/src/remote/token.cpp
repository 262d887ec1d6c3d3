// token.cpp — the token file and the constant-time comparison (rlw/remote/token.hpp).
#include "rlw/remote/token.hpp"

#include <fstream>
#include <iterator>

namespace rlw::remote {

Result<std::string> readTokenFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error::format(ErrorKind::kIo, "cannot read the token file '{}'", path);
  std::string token((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) return Error::format(ErrorKind::kIo, "cannot read the token file '{}'", path);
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

// error.cpp — names of the error kinds and message truncation (rlw/core/error.hpp).
#include "rlw/core/error.hpp"

#include <algorithm>
#include <cstring>

namespace rlw {

std::string_view toString(ErrorKind kind) noexcept {
  switch (kind) {
    case ErrorKind::kInvalidArgument: return "invalid_argument";
    case ErrorKind::kUnreachable: return "unreachable";
    case ErrorKind::kJointLimit: return "joint_limit";
    case ErrorKind::kSingular: return "singular";
    case ErrorKind::kRefused: return "refused";
    case ErrorKind::kUnsupported: return "unsupported";
    case ErrorKind::kTimeout: return "timeout";
    case ErrorKind::kDisconnected: return "disconnected";
    case ErrorKind::kNotFound: return "not_found";
    case ErrorKind::kIo: return "io";
    case ErrorKind::kParse: return "parse";
    case ErrorKind::kInconclusive: return "inconclusive";
    case ErrorKind::kInternal: return "internal";
  }
  return "unknown";
}

Error::Error(ErrorKind kind, std::string_view message) noexcept : kind_(kind) {
  const std::size_t n = std::min(message.size(), kCapacity);
  if (n > 0) std::memcpy(text_.data(), message.data(), n);
  finish(message.size());
}

void Error::finish(std::size_t wanted) noexcept {
  std::size_t n = std::min(wanted, kCapacity);
  if (wanted > kCapacity) {
    // Mark the truncation so that a reader knows the message was cut.
    text_[kCapacity - 3] = '.';
    text_[kCapacity - 2] = '.';
    text_[kCapacity - 1] = '.';
  }
  text_[n] = '\0';
  size_ = static_cast<unsigned char>(n);
}

std::string Error::describe() const {
  std::string out(toString(kind_));
  out += ": ";
  out += message();
  return out;
}

}  // namespace rlw

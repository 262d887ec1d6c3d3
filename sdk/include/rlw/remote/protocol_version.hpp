// rlw/remote/protocol_version.hpp — the version of the RLW wire protocol this build speaks
// (sdk/proto/rlw/protocol/v1/, docs/protocol.md). A client and a server of different major
// versions refuse each other, naming both versions; a higher minor version only adds calls.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace rlw::remote {

struct ProtocolVersion {
  std::uint32_t major = 0;
  std::uint32_t minor = 0;
  std::string toString() const { return std::to_string(major) + "." + std::to_string(minor); }
};

inline constexpr ProtocolVersion kProtocolVersion{1, 2};

/// The largest frame either side accepts unless configured otherwise: 1 MiB.
inline constexpr std::size_t kDefaultMaxFrameBytes = std::size_t{1} << 20;

}  // namespace rlw::remote

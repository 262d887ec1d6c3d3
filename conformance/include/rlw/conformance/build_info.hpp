// rlw/conformance/build_info.hpp — what a certificate says about the build that ran the suite: the
// suite's version, the SDK's (the CMake project version) and the source revision
// (docs/conformance.md).
#pragma once

#include <string_view>

namespace rlw::conformance {

/// The version of the suites and their thresholds; it changes whenever a check or a threshold does.
inline constexpr std::string_view kSuiteVersion = "0.5.0";

/// The SDK's version, from the CMake project.
std::string_view sdkVersion() noexcept;
/// `git rev-parse HEAD` of the source tree at build time, with "-dirty" for uncommitted changes;
/// "unknown" outside a git checkout.
std::string_view gitRevision() noexcept;

}  // namespace rlw::conformance

// rlw_fmt_extern.hpp — included ahead of every translation unit of RLW's own targets
// (cmake/RlwCompileOptions.cmake, `-include`): fmt's formatting engine is compiled once, in
// cmake/rlw_fmt_extern.cpp (part of rlw::sdk), not once per translation unit (docs/performance.md,
// "CI time").
//
// Error::format (rlw/core/error.hpp) formats with fmt::format_to_n, whose body calls
// fmt::detail::vformat_to<char>: a function template defined in <fmt/format.h>, so every
// translation unit that formats an error instantiated and optimised the whole engine (the argument
// visitor, the integer and floating-point writers, Dragonbox and Dragon4) — 7-10 s of a 30-40 s
// unity chunk of the sanitizer build, in 31 of its 57 chunks. fmt 9 declares only its locale
// helpers extern. libfmt exports this specialisation too, but gcc and clang mangle its signature
// differently (the std::is_same in it), so the clang build could not link to libfmt's: RLW
// instantiates it once itself.
#pragma once

#include <fmt/core.h>

FMT_BEGIN_NAMESPACE
namespace detail {
extern template void vformat_to(buffer<char>& buf, string_view fmt, basic_format_args<FMT_BUFFER_CONTEXT(char)> args,
                                locale_ref loc);
}  // namespace detail
FMT_END_NAMESPACE

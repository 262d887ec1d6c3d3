// rlw_fmt_extern.cpp — the one instantiation of fmt's formatting engine, fmt::detail::vformat_to<char>,
// that RLW's translation units call instead of instantiating it each (cmake/rlw_fmt_extern.hpp);
// part of rlw::sdk, which every RLW target links.
#include <fmt/format.h>

FMT_BEGIN_NAMESPACE
namespace detail {
template void vformat_to(buffer<char>& buf, string_view fmt, basic_format_args<FMT_BUFFER_CONTEXT(char)> args,
                         locale_ref loc);
}  // namespace detail
FMT_END_NAMESPACE

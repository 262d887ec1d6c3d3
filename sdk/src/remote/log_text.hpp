// log_text.hpp — text from a client (its name) made safe for a one-line log: control characters
// and quotes escaped, at most 64 characters kept (docs/protocol.md, "Security").
#pragma once

#include <string>
#include <string_view>

namespace rlw::remote::detail {

std::string escapedForLog(std::string_view text);

}  // namespace rlw::remote::detail

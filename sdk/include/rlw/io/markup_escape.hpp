// rlw/io/markup_escape.hpp — text for XML, HTML and SVG (the conformance JUnit XML and HTML report,
// the SVG plots): the five markup characters as entities, a newline as &#10;, and the other control
// characters, which XML 1.0 does not allow, left out.
#pragma once

#include <string>
#include <string_view>

namespace rlw {

std::string escapeMarkup(std::string_view text);

}  // namespace rlw

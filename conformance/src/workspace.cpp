// workspace.cpp — the work frame's box, described (rlw/conformance/workspace.hpp).
#include "rlw/conformance/workspace.hpp"

#include <fmt/format.h>

namespace rlw::conformance {

std::string Workspace::describe() const {
  return fmt::format("[{:g}, {:g}] × [{:g}, {:g}] × [{:g}, {:g}] mm", min_mm.x(), max_mm.x(), min_mm.y(), max_mm.y(),
                     min_mm.z(), max_mm.z());
}

}  // namespace rlw::conformance
